// The per-hinge and per-quadrant state of the hysteresis loops (BendingHysteresis.h,
// ShearHysteresis.h), advanced once per step after the positions have moved.
#pragma once

#include "ClothState.h"
#include "SimulationParameters.h"

namespace cloth
{

/// Moves every hinge's and quadrant's branch by the change of its signed
/// curvature or shear angle since the last call and records the new value. With
/// `start`, only records them and puts every branch at 0 (an unloaded fabric).
void advanceHysteresis(ClothState& state, const ModelParameters& model, bool start);

} // namespace cloth
