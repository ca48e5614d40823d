add_subdirectory(Core)
add_subdirectory(Fuzz)
# The rest needs ParaView (CLOTH_CORE_ONLY leaves it out).
if (NOT CLOTH_CORE_ONLY)
  add_subdirectory(Plugin)
  add_subdirectory(Python)
  add_subdirectory(GUI)
endif ()
