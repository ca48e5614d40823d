# ClothCore: the simulator, plain C++17 + Eigen + threads (Parallel.h). No VTK or ParaView here.

# The shipped material files, embedded for the Material presets
# (MaterialPresets.h); editing one re-runs the configure step.
foreach(preset IN ITEMS cotton wool wool-polyester)
  set(file "${PROJECT_SOURCE_DIR}/Data/materials/${preset}.kes")
  string(TOUPPER "${preset}" variable)
  string(REPLACE "-" "_" variable "${variable}")
  file(READ "${file}" "CLOTH_PRESET_${variable}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
endforeach()
configure_file(MaterialPresetText.cxx.in "${CMAKE_CURRENT_BINARY_DIR}/MaterialPresetText.cxx" @ONLY)

add_library(ClothCore
  AdaptiveTimeStep.cxx
  BlockStencilMatrix.cxx
  CantileverScene.cxx
  CantileverTest.cxx
  ClothGrid.cxx
  ClothState.cxx
  DrapeMeasure.cxx
  DrapeScene.cxx
  ExplicitEuler.cxx
  ForceAssembly.cxx
  ForceJacobian.cxx
  HangingScene.cxx
  HysteresisState.cxx
  IncrementalPotential.cxx
  KesLoopFit.cxx
  Leapfrog.cxx
  LinearSolve.cxx
  Material.cxx
  MaterialPresets.cxx
  Multigrid.cxx
  NewtonImplicitEuler.cxx
  Obstacle.cxx
  ObstacleBarrier.cxx
  ObstacleContact.cxx
  Parallel.cxx
  Parameterization.cxx
  RungeKutta4.cxx
  SelfCollision.cxx
  SemiImplicitEuler.cxx
  "${CMAKE_CURRENT_BINARY_DIR}/MaterialPresetText.cxx"
  Simulation.cxx
  SimulationParameters.cxx
  SpatialHash.cxx
  TriangleMeshObstacle.cxx
  VirtualKesTest.cxx
  WaveScene.cxx)
target_include_directories(ClothCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ClothCore PUBLIC Eigen3::Eigen PRIVATE Threads::Threads)
# -fno-math-errno: nothing reads errno, and without it every sqrt carries a
# library-call fallback that keeps the force loops from being inlined tightly.
target_compile_options(ClothCore PRIVATE -Wall -Wextra -fno-math-errno)
set_target_properties(ClothCore PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
install(TARGETS ClothCore LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
