# ClothCore: the simulator, plain C++17 + Eigen + threads (Common/Parallel.h).
# No VTK or ParaView here.
#
# Each folder is one concept and one object library (its CMakeLists.txt): its
# include path is its own folder plus those of the folders it DEPENDS on, so a
# header that reaches up the layering does not compile. From the bottom:
#   Common -> State -> Parameters -> Materials
#                                 -> Contact -> Forces -> Distributed
#                                            -> Scenes
#                                 -> Solvers
#   Forces + Solvers + Scenes + Distributed -> Integration; Integration + Materials -> Instruments;
#   Integration -> Checkpoint
# ClothCore is the one shared library made of all of them (README, "Architecture").

# cloth_core_part(<Folder> SOURCES <files> [DEPENDS <targets>]): Core/<Folder>
# as the object library Cloth<Folder>.
function(cloth_core_part folder)
  cmake_parse_arguments(PART "" "" "SOURCES;DEPENDS" ${ARGN})
  set(target "Cloth${folder}")
  add_library(${target} OBJECT ${PART_SOURCES})
  target_include_directories(${target} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${target} PUBLIC ${PART_DEPENDS})
  # -fno-math-errno: nothing reads errno, and without it every sqrt carries a
  # library-call fallback that keeps the force loops from being inlined tightly.
  target_compile_options(${target} PRIVATE -Wall -Wextra -fno-math-errno)
  # The objects go into the shared ClothCore.
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

set(cloth_core_folders
  Common State Parameters Materials Contact Forces Distributed Solvers Scenes Integration Instruments Checkpoint)
foreach(folder IN LISTS cloth_core_folders)
  add_subdirectory(${folder})
endforeach()

add_library(ClothCore)
foreach(folder IN LISTS cloth_core_folders)
  target_sources(ClothCore PRIVATE $<TARGET_OBJECTS:Cloth${folder}>)
endforeach()
# The whole of Core's include path, for the front ends and the tests.
target_link_libraries(ClothCore PUBLIC ClothInstruments ClothCheckpoint)
set_target_properties(ClothCore PROPERTIES
  LINKER_LANGUAGE CXX
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
install(TARGETS ClothCore LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
