// The classical fourth-order Runge-Kutta method on (x, v) (section 3.5's
// higher-order recommendation): four force evaluations per step, three of them
// at intermediate states. There the hysteresis branches are held at their
// start-of-step values (they are path state and move only along the accepted
// path, when Simulation evaluates the forces at the step's end). Stable for
// h omega < 2.83 on an oscillation and h gamma < 2.78 on a decay
// (AdaptiveTimeStep.h uses the smaller).
#pragma once

#include "ClothState.h"
#include "ExplicitStepper.h"
#include "ForceAssembly.h"
#include "HaloExchange.h"
#include "SimulationParameters.h"

#include <vector>

namespace cloth
{

struct RungeKutta4Workspace
{
  ClothState stage;   // the intermediate state the stage forces are taken at
  ForceField forces;  // stage forces
  // Weighted sums of the stage velocities (dx) and accelerations (dv).
  std::vector<double> dx, dy, dz, dvx, dvy, dvz;
};

/// Advances positions and velocities of the free particles by h (s) from the
/// state whose forces are `forces`; does not touch time or counters. With a
/// halo (a distributed run), each stage state's halo rows are exchanged before
/// its forces are evaluated.
void rungeKutta4Step(ClothState& state, const ForceField& forces, const ModelParameters& model, double h,
  RungeKutta4Workspace& ws, HaloExchange* halo = nullptr);

/// The RK4 integrator (Integrator::RungeKutta4).
class RungeKutta4Stepper final : public ExplicitStepper
{
protected:
  void move(StepContext& c, double h) override { rungeKutta4Step(c.state, c.forces, c.model, h, Stages, c.halo); }

private:
  RungeKutta4Workspace Stages;
};

} // namespace cloth
