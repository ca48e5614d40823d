// The simulation driver (section 4, main loop): forces -> velocities -> positions
// -> new dt, repeated until a requested time, with the state kept between calls so
// a front end advances incrementally. Front ends (the ParaView source, clothsim)
// only set parameters, call advanceTo and read the state. The step is the one of
// StepControl::integrator (section 3.5): explicit Euler, semi-implicit Euler,
// leapfrog, RK4, or implicit Euler solved by Newton's method.
#pragma once

#include "ClothState.h"
#include "ForceAssembly.h"
#include "Leapfrog.h"
#include "NewtonImplicitEuler.h"
#include "ObstacleContact.h"
#include "RungeKutta4.h"
#include "SemiImplicitEuler.h"
#include "SimulationParameters.h"

#include <functional>
#include <stdexcept>

namespace cloth
{

/// Thrown when the simulation cannot go on (a step below MinTimeStep, NaN, a
/// diverging strain). The state is rolled back to where the failed call started.
class SimulationError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Called now and then during advanceTo with the fraction done (0..1) of that
/// call; returning false stops the run early at a consistent step.
using ProgressCallback = std::function<bool(double fraction)>;

class Simulation
{
public:
  /// Validates every parameter (std::invalid_argument naming the property) and
  /// builds the scene at t = 0.
  Simulation(const SceneParameters& scene, const ModelParameters& model, const StepControl& control);

  /// Starts from a prepared state (another scene's builder): validates the model,
  /// the step control and the grid, and that there is a mass per particle.
  Simulation(ClothState initial, const ModelParameters& model, const StepControl& control);

  /// Advances from the current time to `time` (s), landing on it exactly. Earlier
  /// times are an error: the front end resets instead. Returns false when the
  /// progress callback asked to stop (state is then at an intermediate step).
  bool advanceTo(double time, const ProgressCallback& progress = {});

  /// Takes one adaptive step toward `target` (s, > current time) and returns its
  /// length; lands exactly on target when it is within reach. Throws
  /// SimulationError without rolling back (advanceTo does the roll-back).
  double step(double target);

  /// The implicit steps' bookkeeping (zero for the explicit methods).
  struct SolverStatistics
  {
    // The linear solve of the last accepted step; for the Newton step its
    // iterations are those of all its Newton iterations, its residual the last's.
    SolveReport last;
    long long iterations = 0;    // CG iterations or Gauss-Seidel sweeps, all steps
    long long rejectedSteps = 0; // steps retried shorter (no convergence, strain change)
    int lastNewtonIterations = 0;     // Newton iterations of the last accepted step
    long long newtonIterations = 0;   // all steps
  };
  const SolverStatistics& solverStatistics() const { return Solver; }

  /// The obstacles the cloth collides with (ObstacleContact.h): the scene's
  /// own (a drape scene's sphere, table or disc) and `added`, which replaces
  /// any added before. The caller may move them between calls
  /// (Obstacle::moveTo is called at every step's end time). Free particles that
  /// are closer than the thickness now, or inside, are moved out to it; the
  /// result says how many. When that would tear the cloth, SimulationError and
  /// nothing changes.
  StartPlacement setObstacles(const ObstacleSet& added);
  const ObstacleSet& obstacles() const { return Obstacles; }
  /// Which particles touched an obstacle in the last step.
  const ContactField& contacts() const { return Contacts; }

  const ClothState& state() const { return State; }
  /// Forces, strains and the summary at the current state.
  const ForceField& forces() const { return Forces; }
  const ForceSummary& summary() const { return Summary; }
  const ModelParameters& model() const { return Model; }
  const StepControl& stepControl() const { return Control; }

  /// Strain above which a run is declared diverged: a yarn segment twice its rest
  /// length is no longer cloth.
  static constexpr double DivergedStrain = 1.0;

private:
  /// Forces at the current positions, the hysteresis branches advanced to them
  /// (started at 0 with `start`).
  void evaluateForces(double predictionStep, bool start);
  /// No NaN, and no segment past DivergedStrain, at the current forces.
  bool healthy() const;
  void checkHealthy(const char* when) const;
  /// Advances positions and velocities by an explicit method; returns h.
  double explicitStep(double target);
  /// The semi-implicit step with its own adaptation; returns h.
  double semiImplicitStep(double target);
  /// The implicit Euler (Newton) step, halved when Newton does not converge;
  /// returns h.
  double newtonStep(double target);
  /// Kinetic energy and fastest speed in Summary from the current velocities.
  void updateKinematics();
  /// After the positions of a step of h moved (before the forces there): the
  /// obstacle contacts and the self-collision friction; inStep as for
  /// resolveObstacleContacts.
  void applyContacts(double h, bool inStep = false);

  ModelParameters Model;
  StepControl Control;
  ClothState State;
  ForceField Forces;
  ForceSummary Summary;
  SolverStatistics Solver;
  ObstacleSet SceneObstacles; // the scene's own (DrapeScene.h)
  ObstacleSet Obstacles;      // those and the ones added (setObstacles)
  ContactField Contacts;
  double ProposedStep = 0.0; // the semi-implicit step's next try, s (0: MaxTimeStep)
  SemiImplicitWorkspace Implicit;
  NewtonWorkspace Newton;
  LeapfrogWorkspace Verlet;
  RungeKutta4Workspace Stages;
};

} // namespace cloth
