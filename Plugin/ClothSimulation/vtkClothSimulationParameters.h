// The one place where vtkClothSimulation's properties become ClothCore
// parameters (SI units on both sides), shared by the source and by clothsim.
// Not wrapped: it speaks in Core types.
#ifndef vtkClothSimulationParameters_h
#define vtkClothSimulationParameters_h

#include "SimulationParameters.h" // Core parameter types
#include "vtkClothSimulationModule.h" // for export macro

class vtkClothSimulation;

namespace cloth
{
VTKCLOTHSIMULATION_EXPORT SceneParameters sceneParameters(vtkClothSimulation* source);
/// The fabric comes from the MaterialFile when one is set, else from the
/// Material preset unless it is Custom, else from the individual properties.
/// Throws std::invalid_argument when the MaterialFile cannot be read or the
/// Material is not one of the menu's values.
VTKCLOTHSIMULATION_EXPORT ModelParameters modelParameters(vtkClothSimulation* source);
VTKCLOTHSIMULATION_EXPORT StepControl stepControl(vtkClothSimulation* source);
} // namespace cloth

#endif
