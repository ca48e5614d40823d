// The one interface of the integrators of section 3.5 (after PositionBasedDynamics'
// TimeStep): a Stepper owns its workspace and its step-size logic (the CFL step,
// the adaptation, the retries of a step that failed) and moves the state by one
// step. Simulation (Simulation.h) keeps the time, the output times, the roll-back
// and the contacts, and evaluates the forces at each step's end.
//
// Adding an integrator: its Stepper in this folder, its Integrator value
// (SimulationParameters.h) and one case in makeStepper (Stepper.cxx).
#pragma once

#include "BinaryArchive.h"
#include "ClothState.h"
#include "ForceAssembly.h"
#include "HaloExchange.h"
#include "LinearSolve.h"
#include "Obstacle.h"
#include "SimulationParameters.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace cloth
{

/// Thrown when the simulation cannot go on (a step below MinTimeStep, NaN, a
/// diverging strain). Simulation::advanceTo rolls the state back to where the
/// failed call started.
class SimulationError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// The implicit steps' bookkeeping (zero for the explicit methods).
struct SolverStatistics
{
  // The linear solve of the last accepted step; for the Newton step its
  // iterations are those of all its Newton iterations, its residual the last's.
  SolveReport last;
  long long iterations = 0;    // CG iterations or Gauss-Seidel sweeps, all steps
  long long rejectedSteps = 0; // steps retried shorter (no convergence, strain change, a layer crossed)
  int lastNewtonIterations = 0;     // Newton iterations of the last accepted step
  long long newtonIterations = 0;   // all steps
};

/// What a step works on: the simulation's own, lent for one step. The forces
/// and summary are those at the step's start (at its end in afterForces).
struct StepContext
{
  ClothState& state;
  ForceField& forces;
  ForceSummary& summary;
  SolverStatistics& statistics;
  const ModelParameters& model;
  const StepControl& control;
  const ObstacleSet& obstacles;
  // A distributed run's halo (HaloExchange.h), null on one process: a method
  // that evaluates forces within its step exchanges it before each evaluation.
  HaloExchange* halo = nullptr;
};

/// How a step ended, for Simulation to finish it.
struct StepResult
{
  double h = 0.0;        // the step taken, s
  double forecast = 0.0; // the next step's expected length, s (the hysteresis prediction at the end)
  // The obstacle contacts were part of the step's own solve
  // (resolveObstacleContacts' inStep, ObstacleContact.h).
  bool contactsInStep = false;
};

class Stepper
{
public:
  virtual ~Stepper() = default;

  /// Moves the positions, the velocities and state.time by one step toward
  /// `target` (s, beyond the current time), landing on it exactly when it is
  /// within reach, and retries shorter as the method needs. The contacts and
  /// the forces at the step's end are the caller's. Throws SimulationError when
  /// the step would fall below MinTimeStep.
  virtual StepResult advance(StepContext& c, double target) = 0;

  /// Around the contact impulses that follow the step: a method that carries
  /// velocities of its own (leapfrog's v(1/2)) adds the impulses to them.
  virtual void beforeContacts(const ClothState&) {}
  virtual void afterContacts(const ClothState&) {}

  /// After the forces at the step's end are evaluated (leapfrog's second kick).
  virtual void afterForces(StepContext&, double /*h*/) {}

  /// What the method carries from one step to the next (its next step's
  /// proposal, its warm start), into a checkpoint, and back from one: a
  /// resumed run then takes the same steps as one that never stopped.
  virtual void save(BinaryArchive&) const {}
  virtual void restore(const BinaryArchive&) {}
};

/// The step control shared by the implicit methods: the step they will try
/// next, kept from one step to the next.
class ImplicitStepper : public Stepper
{
public:
  void save(BinaryArchive& archive) const override { archive.putValue("stepper.proposedStep", ProposedStep); }
  void restore(const BinaryArchive& archive) override { archive.getValue("stepper.proposedStep", ProposedStep); }

protected:
  /// The first step to try: the last proposal, capped at MaxTimeStep.
  double firstTry(const StepControl& control) const
  {
    return ProposedStep > 0.0 ? std::min(ProposedStep, control.maxStep) : control.maxStep;
  }

  double ProposedStep = 0.0; // s (0: MaxTimeStep)
};

/// The stepper of StepControl::integrator.
std::unique_ptr<Stepper> makeStepper(Integrator integrator);

} // namespace cloth
