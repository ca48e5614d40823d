// The simulation driver (section 4, main loop): forces -> velocities -> positions
// -> new dt, repeated until a requested time, with the state kept between calls so
// a front end advances incrementally. Front ends (the ParaView source, clothsim)
// only set parameters, call advanceTo and read the state. The step is the
// Stepper of StepControl::integrator (Stepper.h, section 3.5); the simulation
// keeps the time, the contacts, the forces and the roll-back.
#pragma once

#include "ClothState.h"
#include "ForceAssembly.h"
#include "HaloExchange.h"
#include "ObstacleContact.h"
#include "SceneFactory.h"
#include "SimulationParameters.h"
#include "Stepper.h"

#include <functional>
#include <memory>

namespace cloth
{

/// Called during advanceTo with the fraction done (0..1) of that call, after
/// the first step that ends Simulation::ProgressInterval or more after the
/// last call (and at the end); returning false stops the run early at a
/// consistent step.
using ProgressCallback = std::function<bool(double fraction)>;

class Simulation
{
public:
  /// Validates every parameter (std::invalid_argument naming the property) and
  /// builds the scene at t = 0.
  ///
  /// With a halo (HaloExchange.h) the run is this rank's part of a distributed
  /// one: it simulates the rank's rows, exchanges their halo every step and
  /// agrees with the other ranks on every step, every check and every stop,
  /// which all ranks must then make in the same order (the same calls with the
  /// same arguments). Only the explicit integrators and no SelfCollision
  /// (std::invalid_argument naming them otherwise), and no save or restore.
  Simulation(const SceneParameters& scene, const ModelParameters& model, const StepControl& control,
    std::shared_ptr<HaloExchange> halo = nullptr);

  /// Starts from a prepared state (another scene's builder): validates the model,
  /// the step control and the grid, and that there is a mass per particle.
  /// With a halo, `initial` is this rank's rows (HaloExchange::localState).
  Simulation(ClothState initial, const ModelParameters& model, const StepControl& control,
    std::shared_ptr<HaloExchange> halo = nullptr);

  /// Starts from a built scene (SceneFactory.h): its cloth (with a halo, this
  /// rank's rows of it), and its obstacles as the scene's own.
  Simulation(Scene scene, const ModelParameters& model, const StepControl& control,
    std::shared_ptr<HaloExchange> halo = nullptr);

  /// Advances from the current time to `time` (s), landing on it exactly.
  /// In a distributed run every rank calls it with the same time. Earlier
  /// times are an error: the front end resets instead. A time within
  /// TimeRoundOff x max(1, |time|) of the current one counts as reached
  /// without a step. Returns false when the progress callback asked to stop
  /// (state is then at an intermediate step).
  bool advanceTo(double time, const ProgressCallback& progress = {});

  /// Seconds of wall time between two calls of advanceTo's progress callback.
  static constexpr double ProgressInterval = 0.05;

  /// Relative round-off below which a requested time counts as the current one.
  static constexpr double TimeRoundOff = 1e-12;

  /// Takes one adaptive step toward `target` (s, > current time) and returns its
  /// length; lands exactly on target when it is within reach. Throws
  /// SimulationError without rolling back (advanceTo does the roll-back).
  double step(double target);

  /// The implicit steps' bookkeeping (Stepper.h).
  using SolverStatistics = cloth::SolverStatistics;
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
  /// The scene's own obstacles alone (SceneFactory.h).
  const ObstacleSet& sceneObstacles() const { return SceneObstacles; }
  /// Which particles touched an obstacle in the last step.
  const ContactField& contacts() const { return Contacts; }

  const ClothState& state() const { return State; }
  /// Forces, strains and the summary at the current state.
  const ForceField& forces() const { return Forces; }
  const ForceSummary& summary() const { return Summary; }
  const ModelParameters& model() const { return Model; }
  const StepControl& stepControl() const { return Control; }
  /// The halo of a distributed run (null on one process): its piece of the
  /// grid and the traffic so far.
  const HaloExchange* halo() const { return Halo.get(); }

  /// Everything the run carries from one step to the next (the state with
  /// its hysteresis branches, time, step count and last step; the forces and
  /// the workspaces the next step reads; the contacts; the solver counters;
  /// the integrator's proposal and warm start) into `archive`, and back:
  /// after restore, advanceTo continues bit for bit as the saved run would
  /// have (SimulationArchive.cxx). restore needs a simulation built from the
  /// same parameters; ArchiveError when the archive is of another grid or
  /// integrator or holds a non-finite state, and then nothing changes.
  void save(BinaryArchive& archive) const;
  void restore(const BinaryArchive& archive);

  /// Strain above which a run is declared diverged: a yarn segment twice its rest
  /// length is no longer cloth.
  static constexpr double DivergedStrain = 1.0;

private:
  /// Forces at the current positions, the hysteresis branches advanced to them
  /// (started at 0 with `start`).
  void evaluateForces(double predictionStep, bool start);
  /// In a distributed run, the summary and the contact count into the whole
  /// cloth's, with this rank's vote to stop (StopVote) into StopAgreed.
  void agreeAcrossRanks();
  /// In a distributed run, the halo rows' velocities, forces, per-particle
  /// results and contacts from their owners: after every public call the
  /// halo holds what the owners hold, for the front end to output.
  void completeHalo();
  /// No NaN, and no segment past DivergedStrain, at the current forces.
  bool healthy() const;
  void checkHealthy(const char* when) const;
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
  std::unique_ptr<Stepper> Method; // the integrator, with its workspace
  std::shared_ptr<HaloExchange> Halo; // a distributed run's, or null
  // A progress callback's request to stop, which in a distributed run every
  // rank must act on at the same step: voted, and agreed at the next step.
  bool StopVote = false;
  bool StopAgreed = false;
};

} // namespace cloth
