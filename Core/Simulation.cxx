// Main loop of section 4 with the adaptive step of each integrator, roll-back on
// failure.
#include "Simulation.h"

#include "AdaptiveTimeStep.h"
#include "CantileverScene.h"
#include "DrapeScene.h"
#include "ExplicitEuler.h"
#include "ForceJacobian.h"
#include "HangingScene.h"
#include "Parallel.h"
#include "WaveScene.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace cloth
{

namespace
{
/// The largest |strain now - strain at the forces' evaluation| over all
/// segments: how far one step moved the stiff stretch wells.
double largestStrainChange(const ClothState& s, const ForceField& before)
{
  const ClothGrid& g = s.grid;
  const long long n = static_cast<long long>(s.size());
  const std::size_t row = static_cast<std::size_t>(g.nx);
  auto segmentsOf = [&](long long first, long long last) {
    double largest = 0.0;
    for (std::size_t p = static_cast<std::size_t>(first); p < static_cast<std::size_t>(last); ++p)
    {
      const bool ends[2] = { (p % row) + 1 < row && s.linked(p, p + 1), p + row < s.size() && s.linked(p, p + row) };
      const std::size_t to[2] = { p + 1, p + row };
      for (int k = 0; k < 2; ++k)
      {
        if (ends[k])
        {
          const double dx = s.x[to[k]] - s.x[p], dy = s.y[to[k]] - s.y[p], dz = s.z[to[k]] - s.z[p];
          const double strain = (std::sqrt(dx * dx + dy * dy + dz * dz) - g.spacing) / g.spacing;
          largest = std::max(largest, std::abs(strain - before.segments[p].strain[k]));
        }
      }
    }
    return largest;
  };
  return parallelReduce(0, n, ParticleGrain, 0.0, segmentsOf, [](double a, double b) { return std::max(a, b); });
}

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
    case SceneKind::SphereDrape:
    case SceneKind::TableDrape:
    case SceneKind::Cusick:
    case SceneKind::Sheet:
      return makeDrapeSheet(scene, model);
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
  if (isDrape(scene.kind))
  {
    SceneObstacles = drapeObstacles(scene);
    setObstacles({});
  }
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
    State.vy.size() != n || State.vz.size() != n || State.mass.size() != n || State.pinned.size() != n ||
    (!State.present.empty() && State.present.size() != n))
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

bool Simulation::healthy() const
{
  return Summary.finite && Summary.strainMax < DivergedStrain;
}

void Simulation::checkHealthy(const char* when) const
{
  if (!healthy())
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
  double h = 0.0;
  switch (Control.integrator)
  {
    case Integrator::SemiImplicitEuler:
      h = semiImplicitStep(target);
      break;
    case Integrator::ImplicitEulerNewton:
      h = newtonStep(target);
      break;
    default:
      h = explicitStep(target);
  }
  State.lastTimeStep = h;
  ++State.stepCount;
  return h;
}

double Simulation::explicitStep(double target)
{
  // Forces at x0, v0 are already evaluated (constructor, or the previous step),
  // so the step size comes from this configuration.
  const double stable = stableTimeStep(
    Summary, State.grid.spacing, Control, State.lastTimeStep, explicitStabilityLimit(Control.integrator));
  if (stable < Control.minStep)
  {
    std::ostringstream msg;
    msg << "the stable time step " << stable << " s fell below MinTimeStep " << Control.minStep
        << " s at t = " << State.time << " s: the cloth is too stiff for the explicit "
        << integratorName(Control.integrator) << " step here (largest strain " << Summary.strainMax
        << "). Lower C0 or MinTimeStep, or use the Semi-Implicit Euler integrator";
    throw SimulationError(msg.str());
  }
  const double remaining = target - State.time;
  const double h = landingTimeStep(stable, remaining, Control);
  const double next = std::min(Control.maxStep, Control.maxGrowth * h);

  const bool leapfrog = Control.integrator == Integrator::Leapfrog;
  if (leapfrog)
  {
    leapfrogDrift(State, Forces, h, Verlet);
  }
  else if (Control.integrator == Integrator::RungeKutta4)
  {
    rungeKutta4Step(State, Forces, Model, h, Stages);
  }
  else
  {
    explicitEulerStep(State, Forces, h);
  }
  State.time = (h >= remaining) ? target : State.time + h;
  applyContacts(h);
  evaluateForces(next, false);
  if (leapfrog)
  {
    // The second kick needs the forces at the new positions.
    leapfrogKick(State, Forces, h, Verlet);
    updateKinematics();
  }
  checkHealthy("during the step");
  return h;
}

double Simulation::semiImplicitStep(double target)
{
  const double remaining = target - State.time;
  double proposal = ProposedStep > 0.0 ? std::min(ProposedStep, Control.maxStep) : Control.maxStep;
  assembleForceJacobian(State, Model, Forces, JacobianForm::Definite, Implicit.jacobian);
  const std::vector<double> x0 = State.x, y0 = State.y, z0 = State.z;
  const std::vector<double> vx0 = State.vx, vy0 = State.vy, vz0 = State.vz;

  for (;;)
  {
    const double h = landingTimeStep(proposal, remaining, Control);
    const SolveReport solve = solveVelocityChange(State, Forces, h, Control, Implicit);
    double strainChange = 0.0;
    if (solve.converged)
    {
      applyVelocityChange(State, Implicit.dv, h);
      strainChange = largestStrainChange(State, Forces);
      if (strainChange <= Control.maxStrainChange)
      {
        Solver.last = solve;
        Implicit.lastDv = Implicit.dv;
        Implicit.lastStep = h;
        Solver.iterations += solve.iterations;
        State.time = (h >= remaining) ? target : State.time + h;
        // Grow when the step was easy: the solve well inside its cap and the
        // strain well inside its bound.
        const bool easy = 2 * solve.iterations <= Control.solverMaxIterations &&
          2.0 * strainChange <= Control.maxStrainChange;
        ProposedStep = std::min(Control.maxStep, easy ? Control.maxGrowth * h : h);
        applyContacts(h);
        evaluateForces(ProposedStep, false);
        checkHealthy("during the step");
        return h;
      }
      State.x = x0;
      State.y = y0;
      State.z = z0;
      State.vx = vx0;
      State.vy = vy0;
      State.vz = vz0;
    }
    ++Solver.rejectedSteps;
    // Shorter: a quarter on a failed solve, in proportion to the strain bound
    // (with a margin) otherwise.
    const double shorter = solve.converged ? std::max(0.1, 0.8 * Control.maxStrainChange / strainChange) : 0.25;
    proposal = shorter * h;
    if (proposal < Control.minStep || h <= Control.minStep)
    {
      std::ostringstream msg;
      msg << "the semi-implicit step fell below MinTimeStep " << Control.minStep << " s at t = " << State.time
          << " s: ";
      if (!solve.converged)
      {
        msg << "the " << linearSolverName(Control.solver) << " solve did not converge (relative residual "
            << solve.residual << " after " << solve.iterations << " iterations, SolverTolerance "
            << Control.solverTolerance << "). Raise SolverMaxIterations or SolverTolerance";
      }
      else
      {
        msg << "a step of " << h << " s changes a segment's strain by " << strainChange
            << " (MaxStrainChange " << Control.maxStrainChange << "). Raise MaxStrainChange or lower C0";
      }
      throw SimulationError(msg.str());
    }
  }
}

double Simulation::newtonStep(double target)
{
  const double remaining = target - State.time;
  double proposal = ProposedStep > 0.0 ? std::min(ProposedStep, Control.maxStep) : Control.maxStep;
  for (;;)
  {
    const double h = landingTimeStep(proposal, remaining, Control);
    const double end = (h >= remaining) ? target : State.time + h;
    for (const auto& obstacle : Obstacles)
    {
      obstacle->moveTo(end); // the step's minimisation sees them where the step ends
    }
    const NewtonReport report = newtonImplicitEulerStep(State, Forces, Model, Control, Obstacles, h, Newton);
    if (report.converged)
    {
      Solver.last = { report.linearIterations, report.linearResidual, true };
      Solver.iterations += report.linearIterations;
      Solver.lastNewtonIterations = report.iterations;
      Solver.newtonIterations += report.iterations;
      State.time = end;
      // After a halving, grow back by 2x per step.
      ProposedStep = std::min(Control.maxStep, 2.0 * h);
      applyContacts(h, true);
      evaluateForces(Control.maxStep, false);
      checkHealthy("during the step");
      return h;
    }
    ++Solver.rejectedSteps;
    Solver.iterations += report.linearIterations; // the work of a retried step counts too
    Solver.newtonIterations += report.iterations;
    proposal = 0.5 * h;
    if (proposal < Control.minStep)
    {
      std::ostringstream msg;
      msg << "the implicit Euler (Newton) step fell below MinTimeStep " << Control.minStep << " s at t = "
          << State.time << " s: " << report.failure << " (" << report.iterations << " Newton iterations, last "
          << "correction " << report.correction << " m, NewtonTolerance " << Control.newtonTolerance
          << " x Spacing; last CG residual " << report.linearResidual << "). Raise NewtonMaxIterations or "
          << "NewtonTolerance, or check C0 and the forces applied";
      throw SimulationError(msg.str());
    }
  }
}

StartPlacement Simulation::setObstacles(const ObstacleSet& added)
{
  ObstacleSet obstacles = SceneObstacles;
  for (const auto& obstacle : added)
  {
    if (!obstacle)
    {
      throw std::invalid_argument("an obstacle is missing (null)");
    }
    obstacles.push_back(obstacle);
  }
  for (const auto& obstacle : obstacles)
  {
    obstacle->moveTo(State.time);
  }
  ClothState before = State;
  ContactField contactsBefore = Contacts;
  const StartPlacement placement = placeOutsideObstacles(State, obstacles, Model.contact, Contacts);
  if (placement.moved > 0)
  {
    const ForceField forcesBefore = Forces;
    const ForceSummary summaryBefore = Summary;
    evaluateForces(Control.maxStep, State.stepCount == 0);
    if (!healthy())
    {
      const double strain = Summary.strainMax;
      State = std::move(before);
      Contacts = std::move(contactsBefore);
      Forces = forcesBefore;
      Summary = summaryBefore;
      std::ostringstream msg;
      msg << placement.moved << " cloth particles start inside an obstacle or closer than Thickness to it "
          << "(the deepest " << -placement.deepest << " m inside); moving them out to its surface would "
          << "stretch a yarn segment to strain " << strain
          << ". Place the cloth outside the obstacle (or the obstacle away from the cloth)";
      throw SimulationError(msg.str());
    }
  }
  Obstacles = std::move(obstacles);
  return placement;
}

void Simulation::applyContacts(double h, bool inStep)
{
  if (Obstacles.empty() && !Model.contact.selfCollision)
  {
    return;
  }
  // The leapfrog kick starts from its own half-step velocity: the impulses
  // must reach it too.
  const bool leapfrog = Control.integrator == Integrator::Leapfrog;
  if (leapfrog)
  {
    Verlet.beforeContactVx = State.vx;
    Verlet.beforeContactVy = State.vy;
    Verlet.beforeContactVz = State.vz;
  }
  if (Model.contact.selfCollision)
  {
    applySelfFriction(State, Model.contact, Forces.self, h);
  }
  for (const auto& obstacle : Obstacles)
  {
    obstacle->moveTo(State.time);
  }
  resolveObstacleContacts(State, Obstacles, Model.contact, h, Contacts, inStep);
  if (leapfrog)
  {
    for (std::size_t p = 0; p < State.size(); ++p)
    {
      Verlet.halfVx[p] += State.vx[p] - Verlet.beforeContactVx[p];
      Verlet.halfVy[p] += State.vy[p] - Verlet.beforeContactVy[p];
      Verlet.halfVz[p] += State.vz[p] - Verlet.beforeContactVz[p];
    }
  }
}

void Simulation::updateKinematics()
{
  double kinetic = 0.0, speedMax = 0.0;
  const std::size_t n = State.size();
  for (std::size_t p = 0; p < n; ++p)
  {
    if (!State.pinned[p])
    {
      const double speedSquared = State.vx[p] * State.vx[p] + State.vy[p] * State.vy[p] + State.vz[p] * State.vz[p];
      kinetic += 0.5 * State.mass[p] * speedSquared;
      speedMax = std::max(speedMax, std::sqrt(speedSquared));
    }
  }
  Summary.kineticEnergy = kinetic;
  Summary.speedMax = speedMax;
  Summary.finite = Summary.finite && std::isfinite(kinetic);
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
  const ContactField lastGoodContacts = Contacts;
  auto rollBack = [&]() {
    State = lastGood;
    Forces = lastGoodForces;
    Summary = lastGoodSummary;
    Contacts = lastGoodContacts;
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
