// Soak: long runs stay bounded. The hanging cloth (Custom fabric, explicit
// Euler, 1 ms) and the sphere drape (Cotton with its hysteresis, Implicit
// Euler (Newton), 40 ms) each for CLOTH_SOAK_STEPS steps (10^5 on demand; CI
// runs 10^4): at every output time the state is finite, no segment is
// stretched past its bound, and the total energy KE + PE never rises above its
// start by more than round-off. Both runs only lose energy (stretch damping,
// hysteresis, the implicit step's own dissipation, inelastic contact), so a
// rise means energy was made: a sign or a step-size error that long runs
// magnify. At the end the drape is at rest and the hanging cloth has lost
// energy.
#include "Simulation.h"
#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace cloth
{
namespace
{

long long soakSteps()
{
  const char* text = std::getenv("CLOTH_SOAK_STEPS");
  const long long steps = text ? std::atoll(text) : 10000;
  return steps > 0 ? steps : 10000;
}

struct SoakRecord
{
  long long steps = 0;
  double simulated = 0.0;   // s
  double startEnergy = 0.0; // J
  double peakRise = 0.0;    // largest E - E0 seen, J
  double peakStrain = 0.0;
  double finalKinetic = 0.0; // J
  double finalEnergy = 0.0;  // J
};

SoakRecord soak(Simulation& sim, double interval, long long steps)
{
  SoakRecord r;
  auto energy = [&]() { return sim.summary().kineticEnergy + sim.summary().potentialEnergy(); };
  r.startEnergy = energy();
  for (double t = interval; sim.state().stepCount < steps; t += interval)
  {
    sim.advanceTo(t);
    const ForceSummary& summary = sim.summary();
    EXPECT_TRUE(summary.finite) << "t = " << t;
    r.peakRise = std::max(r.peakRise, energy() - r.startEnergy);
    r.peakStrain = std::max(r.peakStrain, summary.strainMax);
    if (!summary.finite)
    {
      break;
    }
  }
  r.steps = sim.state().stepCount;
  r.simulated = sim.state().time;
  r.finalKinetic = sim.summary().kineticEnergy;
  r.finalEnergy = energy();
  return r;
}

void report(const char* name, const SoakRecord& r)
{
  std::printf("%s: %lld steps, %.1f s simulated, E0 = %.6g J, largest rise %.3g J, peak strain %.4f, final KE %.3g J\n",
    name, r.steps, r.simulated, r.startEnergy, r.peakRise, r.peakStrain, r.finalKinetic);
}

TEST(Soak, HangingClothStaysBoundedForManySteps)
{
  const SceneParameters scene = fixtures::hanging(17);
  ModelParameters model; // the Custom fabric: its stretch damping only
  StepControl control;   // explicit Euler at its 1 ms bound
  Simulation sim(scene, model, control);
  const SoakRecord r = soak(sim, 1.0, soakSteps());
  report("hanging cloth", r);
  EXPECT_GE(r.steps, soakSteps());
  EXPECT_LE(r.peakRise, 1e-9 * std::abs(r.startEnergy) + 1e-12);
  // The Custom fabric stretches 9 % at its top row under its own weight; the
  // swing decays (stretch damping alone, in vacuum) but is not over.
  EXPECT_LT(r.peakStrain, 0.15);
  EXPECT_LT(r.finalEnergy, r.startEnergy);
}

TEST(Soak, SphereDrapeStaysBoundedForManySteps)
{
  SceneParameters scene;
  scene.kind = SceneKind::SphereDrape;
  scene.nx = scene.ny = 17;
  scene.spacing = 1.0 / 16;
  const ModelParameters model = fixtures::cotton();
  StepControl control;
  control.integrator = Integrator::ImplicitEulerNewton;
  control.maxStep = 0.04;
  Simulation sim(scene, model, control);
  const SoakRecord r = soak(sim, 4.0, soakSteps());
  report("sphere drape", r);
  EXPECT_GE(r.steps, soakSteps());
  EXPECT_LE(r.peakRise, 1e-9 * std::abs(r.startEnergy) + 1e-12);
  EXPECT_LT(r.peakStrain, 0.1);
  EXPECT_LT(r.finalKinetic, 1e-6);
}

} // namespace
} // namespace cloth
