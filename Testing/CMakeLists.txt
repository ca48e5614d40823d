add_subdirectory(Core)
add_subdirectory(Plugin)
add_subdirectory(Python)
add_subdirectory(GUI)
