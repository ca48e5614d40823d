// The properties of a case turned into Core's parameters the way the front
// ends do it (Plugin/ClothSimulation/vtkClothSimulationParameters.cxx, which
// clothsim shares), without VTK: the fabric from a material file, a preset or
// k and d, then scaled by M and F; the output times checked first.
#pragma once

#include "RandomProperties.h"
#include "SimulationParameters.h"

#include <string>

namespace cloth
{
namespace fuzz
{

struct FrontEndInputs
{
  SceneParameters scene;
  ModelParameters model;
  StepControl control;
  double duration = 0.0;       // Duration, s
  double outputInterval = 0.0; // OutputInterval, s
};

/// Throws std::invalid_argument naming the property, as the front ends'
/// conversions and checks do (the grid and the scene are checked later, by
/// the simulation).
FrontEndInputs frontEndInputs(const PropertyValues& p);

} // namespace fuzz
} // namespace cloth
