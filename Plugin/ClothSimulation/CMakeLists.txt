vtk_module_add_module(ClothSimulation::vtkClothSimulation
  CLASSES vtkClothSimulation
  SOURCES vtkClothSimulationParameters.cxx vtkClothObstacleInput.cxx
  NOWRAP_HEADERS vtkClothSimulationParameters.h vtkClothObstacleInput.h)
# Public: vtkClothSimulationParameters.h speaks in Core types (clothsim uses it).
vtk_module_link(ClothSimulation::vtkClothSimulation PUBLIC ClothCore)
