vtk_module_add_module(ClothSimulation::vtkClothSimulation
  CLASSES vtkClothSimulation
  SOURCES vtkClothSimulationParameters.cxx vtkClothObstacleInput.cxx vtkClothObstacleTracker.cxx
    vtkClothOutput.cxx vtkClothObstacleOutput.cxx vtkClothProperties.cxx vtkClothRankCommunicator.cxx
    vtkClothDistribution.cxx
  NOWRAP_HEADERS vtkClothSimulationParameters.h vtkClothObstacleInput.h vtkClothObstacleTracker.h
    vtkClothOutput.h vtkClothObstacleOutput.h vtkClothProperties.h vtkClothFieldNames.h
    vtkClothRankCommunicator.h vtkClothDistribution.h)
# Public: vtkClothSimulationParameters.h speaks in Core types (clothsim uses it).
vtk_module_link(ClothSimulation::vtkClothSimulation PUBLIC ClothCore)
