add_subdirectory(Core)
add_subdirectory(Plugin)
add_subdirectory(Python)
