// Main loop of section 4 with the explicit adaptive step, roll-back on failure.
#include "Simulation.h"

#include "AdaptiveTimeStep.h"
#include "ExplicitEuler.h"
#include "CantileverScene.h"
#include "HangingScene.h"
#include "WaveScene.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace cloth
{

namespace
{
ClothState makeScene(const SceneParameters& scene, const ModelParameters& model)
{
  switch (scene.kind)
  {
    case SceneKind::Cantilever:
      return makeCantileverStrip(scene, model);
    case SceneKind::Wave:
      return makeWaveSheet(scene, model);
    case SceneKind::KesBendingWeft:
    case SceneKind::KesBendingWarp:
    case SceneKind::KesShear:
      throw std::invalid_argument("Scene: the KES tests are quasi-static, run by VirtualKesTest, not simulated");
    case SceneKind::Hanging:
      break;
  }
  return makeHangingCloth(scene, model);
}
} // namespace

Simulation::Simulation(
  const SceneParameters& scene, const ModelParameters& model, const StepControl& control)
  : Simulation(makeScene(scene, model), model, control)
{
}

Simulation::Simulation(ClothState initial, const ModelParameters& model, const StepControl& control)
  : Model(model)
  , Control(control)
  , State(std::move(initial))
{
  validate(model);
  validate(control);
  validateGrid(State.grid);
  const std::size_t n = State.grid.size();
  if (State.x.size() != n || State.y.size() != n || State.z.size() != n || State.vx.size() != n ||
    State.vy.size() != n || State.vz.size() != n || State.mass.size() != n || State.pinned.size() != n)
  {
    throw std::invalid_argument("the initial state does not have one entry per particle");
  }
  evaluateForces(Control.maxStep, true);
  checkHealthy("in the initial state");
}

void Simulation::evaluateForces(double predictionStep, bool start)
{
  Summary = advanceHysteresisAndComputeForces(State, Model, predictionStep, Forces, start);
}

void Simulation::checkHealthy(const char* when) const
{
  if (!Summary.finite || !(Summary.strainMax < DivergedStrain))
  {
    std::ostringstream msg;
    msg << "simulation diverged " << when << " at t = " << State.time << " s (step "
        << State.stepCount << "): ";
    if (!Summary.finite)
    {
      msg << "a position, velocity or force is NaN or infinite";
    }
    else
    {
      msg << "a yarn segment reached strain " << Summary.strainMax;
    }
    msg << ". Lower CFL or MaxTimeStep, or check C0 and the forces applied";
    throw SimulationError(msg.str());
  }
}

double Simulation::step(double target)
{
  // Forces at x0, v0 are already evaluated (constructor, or the previous step),
  // so the step size comes from this configuration.
  const double stable = stableTimeStep(Summary, State.grid.spacing, Control, State.lastTimeStep);
  if (stable < Control.minStep)
  {
    std::ostringstream msg;
    msg << "the stable time step " << stable << " s fell below MinTimeStep " << Control.minStep
        << " s at t = " << State.time
        << " s: the cloth is too stiff for the explicit step here (largest strain "
        << Summary.strainMax << "). Lower C0 or MinTimeStep";
    throw SimulationError(msg.str());
  }
  const double remaining = target - State.time;
  const double h = landingTimeStep(stable, remaining, Control);

  explicitEulerStep(State, Forces, h);
  State.time = (h >= remaining) ? target : State.time + h;
  State.lastTimeStep = h;
  ++State.stepCount;

  evaluateForces(std::min(Control.maxStep, Control.maxGrowth * h), false);
  checkHealthy("during the step");
  return h;
}

bool Simulation::advanceTo(double time, const ProgressCallback& progress)
{
  if (!std::isfinite(time) || time < State.time)
  {
    std::ostringstream msg;
    msg << "cannot advance to t = " << time << " s from t = " << State.time
        << " s: the simulation only moves forward (reset it to go back)";
    throw std::invalid_argument(msg.str());
  }
  const double start = State.time;
  const ClothState lastGood = State;
  const ForceField lastGoodForces = Forces;
  const ForceSummary lastGoodSummary = Summary;
  auto rollBack = [&]() {
    State = lastGood;
    Forces = lastGoodForces;
    Summary = lastGoodSummary;
  };

  try
  {
    long long stepsThisCall = 0;
    while (State.time < time)
    {
      step(time);
      ++stepsThisCall;
      if (progress && (stepsThisCall % 256) == 0 &&
        !progress((State.time - start) / (time - start)))
      {
        return false;
      }
    }
  }
  catch (...)
  {
    rollBack();
    throw;
  }
  if (progress)
  {
    progress(1.0);
  }
  return true;
}

} // namespace cloth
