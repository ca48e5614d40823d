// The simulation driver (section 4, main loop): forces -> velocities -> positions
// -> new dt, repeated until a requested time, with the state kept between calls so
// a front end advances incrementally. Front ends (the ParaView source, clothsim)
// only set parameters, call advanceTo and read the state.
#pragma once

#include "ClothState.h"
#include "ForceAssembly.h"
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
  void checkHealthy(const char* when) const;

  ModelParameters Model;
  StepControl Control;
  ClothState State;
  ForceField Forces;
  ForceSummary Summary;
};

} // namespace cloth
