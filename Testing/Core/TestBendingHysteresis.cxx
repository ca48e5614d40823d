// Bending hysteresis (sections 3.3, 4.2): the branch rule, and a swinging cloth
// that loses energy to the loop. The virtual KES bending test, which reads the
// loop back, is TestKesInstrument.cxx.
#include "BendingHysteresis.h"
#include "HysteresisState.h"
#include "ForceAssembly.h"
#include "KesUnits.h"
#include "Material.h"
#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>
#include <array>
#include <algorithm>
#include "Simulation.h"

using namespace cloth;

TEST(BendingHysteresis, BranchFollowsTheDirectionOfChange)
{
  const double kt = 10.0; // 1/m
  // Monotone loading in small steps is the same as one large step.
  double s = 0.0;
  for (int k = 0; k < 100; ++k)
  {
    s = advanceBranch(s, 0.2, kt);
  }
  EXPECT_NEAR(s, advanceBranch(0.0, 20.0, kt), 1e-12);
  EXPECT_NEAR(s, 1.0 - std::exp(-2.0), 1e-12);
  // Reversal heads for -1; no change keeps the branch.
  EXPECT_LT(advanceBranch(s, -1.0, kt), s);
  EXPECT_NEAR(advanceBranch(s, -1e6, kt), -1.0, 1e-12);
  EXPECT_EQ(advanceBranch(s, 0.0, kt), s);
  // The same in the many tiny steps a simulation takes (the polynomial path of
  // expOfMinus): 10^5 steps of 1e-4 Kt.
  double fine = 0.0;
  for (int k = 0; k < 100000; ++k)
  {
    fine = advanceBranch(fine, 1e-4 * kt, kt);
  }
  EXPECT_NEAR(fine, 1.0 - std::exp(-10.0), 1e-12);
}

TEST(BendingHysteresis, ShortExponentialIsExact)
{
  for (double x = 0.0; x < 0.05; x += 1.7e-5)
  {
    EXPECT_NEAR(expOfMinus(x), std::exp(-x), 4e-16) << x;
  }
}

TEST(BendingHysteresis, HangingClothLosesEnergyToTheLoop)
{
  // Undamped stretch, with and without a bending loop, gravity tilted out of
  // the cloth's plane so that it swings and bends out of plane (the loop acts
  // on out-of-plane bending only): the loop never creates energy (beyond the
  // explicit step's own small drift) and the cloth with it ends with less.
  auto run = [](double width) {
    SceneParameters scene;
    scene.kind = SceneKind::Hanging;
    scene.nx = scene.ny = 13;
    scene.spacing = 1.0 / 12;
    scene.pinning = Pinning::TopEdge;
    ModelParameters model;
    model.gravity = Vec3{ 0.0, -6.0, -7.76 }; // 9.81 m/s^2, 38 degrees out of plane
    model.stretchDamping = 0.0;
    model.bendingRigidityWeft = model.bendingRigidityWarp = 2e-4;
    model.bendingHysteresisWeft = model.bendingHysteresisWarp = width;
    StepControl control;
    control.cfl = 0.1;
    Simulation sim(scene, model, control);
    const double e0 = sim.summary().kineticEnergy + sim.summary().potentialEnergy();
    double rise = 0.0, maxKinetic = 0.0;
    for (int frame = 1; frame <= 30; ++frame)
    {
      sim.advanceTo(0.01 * frame);
      const double e = sim.summary().kineticEnergy + sim.summary().potentialEnergy();
      rise = std::max(rise, e - e0);
      maxKinetic = std::max(maxKinetic, sim.summary().kineticEnergy);
    }
    const double e = sim.summary().kineticEnergy + sim.summary().potentialEnergy();
    return std::array<double, 3>{ e - e0, rise, maxKinetic };
  };
  const auto elastic = run(0.0);
  const auto loop = run(2e-2); // 2HB, N
  EXPECT_LT(loop[1], 0.02 * loop[2]); // no energy created
  // Dissipated: more than the elastic run's own energy drift amplitude (J).
  EXPECT_GT(elastic[0] - loop[0], 1.5 * elastic[1]);
}
