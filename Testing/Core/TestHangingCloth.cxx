// The hanging-cloth scene end to end: pins, the 1 s acceptance state of the
// default 65 x 65 cloth, free fall against the analytic solution, energy
// behaviour, thread-count independence and roll-back on divergence.
#include "HangingScene.h"
#include "Simulation.h"
#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace cloth;

namespace
{
SceneParameters scene(int n, double spacing, Pinning pinning = Pinning::TopCorners)
{
  SceneParameters s;
  s.kind = SceneKind::Hanging;
  s.nx = n;
  s.ny = n;
  s.spacing = spacing;
  s.pinning = pinning;
  return s;
}
} // namespace

TEST(HangingCloth, PinnedParticlesNeverMove)
{
  for (Pinning pinning : { Pinning::TopCorners, Pinning::TopEdge })
  {
    Simulation sim(scene(17, 1.0 / 16, pinning), ModelParameters{}, StepControl{});
    const ClothState initial = sim.state();
    int pinnedCount = 0;
    for (double t : { 0.05, 0.1, 0.2, 0.3 })
    {
      sim.advanceTo(t);
      const ClothState& s = sim.state();
      for (std::size_t p = 0; p < s.size(); ++p)
      {
        if (s.pinned[p])
        {
          ASSERT_EQ(s.x[p], initial.x[p]);
          ASSERT_EQ(s.y[p], initial.y[p]);
          ASSERT_EQ(s.z[p], initial.z[p]);
          ASSERT_EQ(s.vz[p], 0.0);
          pinnedCount += t == 0.3;
        }
      }
    }
    EXPECT_EQ(pinnedCount, pinning == Pinning::TopEdge ? 17 : 2);
    // ... while the rest of the cloth sagged: its centre of mass went down.
    auto centreZ = [](const ClothState& c) {
      double mz = 0.0, m = 0.0;
      for (std::size_t p = 0; p < c.size(); ++p)
      {
        mz += c.mass[p] * c.z[p];
        m += c.mass[p];
      }
      return mz / m;
    };
    EXPECT_LT(centreZ(sim.state()), centreZ(initial) - 1e-3);
  }
}

TEST(HangingCloth, DefaultClothAfterOneSecond)
{
  // The acceptance state: 65 x 65, 1 m x 1 m, default C0, t = 1 s.
  SceneParameters sc; // the default grid, hanging
  sc.kind = SceneKind::Hanging;
  ASSERT_EQ(sc.nx, 65);
  Simulation sim(sc, ModelParameters{}, StepControl{});
  const ClothState initial = sim.state();
  sim.advanceTo(1.0);
  const ClothState& s = sim.state();
  ASSERT_EQ(s.time, 1.0);
  const double pinZ = initial.z[s.grid.index(sc.ny - 1, 0)];
  double lowest = pinZ;
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    ASSERT_TRUE(std::isfinite(s.x[p]) && std::isfinite(s.y[p]) && std::isfinite(s.z[p]));
    if (s.pinned[p])
    {
      ASSERT_EQ(s.x[p], initial.x[p]);
      ASSERT_EQ(s.z[p], initial.z[p]);
    }
    else
    {
      ASSERT_LT(s.z[p], pinZ) << "particle " << p << " is above the pins";
    }
    lowest = std::min(lowest, s.z[p]);
  }
  EXPECT_LT(lowest, initial.z[0]); // it has sagged below its initial bottom edge
  EXPECT_LT(sim.summary().strainMax, 0.10);
  EXPECT_GT(sim.summary().strainMax, 0.0);
}

TEST(HangingCloth, FreeFallMatchesSymplecticEulerAnalytically)
{
  // Unpinned, no strain: every particle falls with g. Symplectic Euler with steps
  // h_k gives z = z0 - g sum_k h_k t_k (t_k the time after step k), which is
  // z0 - g t^2/2 - g h t / 2 for equal steps: within g h t / 2 of the exact fall.
  ModelParameters model;
  StepControl control;
  control.maxStep = 1e-3;
  Simulation sim(scene(9, 0.05, Pinning::None), model, control);
  const double z0 = sim.state().z[40];
  const double t = 0.5;
  sim.advanceTo(t);
  const double g = -model.gravity.z;
  const double exact = z0 - 0.5 * g * t * t;
  EXPECT_NEAR(sim.state().z[40], exact, 0.5 * g * control.maxStep * t * 1.0001);
  EXPECT_LT(sim.state().z[40], exact); // the first-order error has a known sign
  EXPECT_NEAR(sim.state().vz[40], -g * t, 1e-9);
  EXPECT_NEAR(sim.summary().strainMax, 0.0, 1e-9);
}

TEST(HangingCloth, EnergyIsConservedWithoutDampingAndDecaysWithIt)
{
  ModelParameters model;
  model.stretchDamping = 0.0;
  model.bendingRigidityWeft = 1e-4; // N m: the hinge energy enters the balance too
  model.bendingRigidityWarp = 2e-4;
  model.shearRigidity = 5.0; // N/m per rad
  StepControl control;
  control.cfl = 0.1;
  auto totalEnergy = [](const Simulation& sim) {
    const ForceSummary& s = sim.summary();
    return s.kineticEnergy + s.potentialEnergy();
  };
  Simulation sim(scene(17, 1.0 / 16), model, control);
  const double e0 = totalEnergy(sim);
  double maxKinetic = 0.0, maxDrift = 0.0;
  for (int frame = 1; frame <= 30; ++frame)
  {
    sim.advanceTo(0.01 * frame);
    maxKinetic = std::max(maxKinetic, sim.summary().kineticEnergy);
    maxDrift = std::max(maxDrift, std::abs(totalEnergy(sim) - e0));
  }
  ASSERT_GT(maxKinetic, 1e-3); // the cloth really moved (J)
  EXPECT_LT(maxDrift, 0.02 * maxKinetic);

  // With strong damping the same cloth ends with less energy than it started.
  // Without shear stiffness, so that the motion is mostly stretching (stretch
  // damping, by design, leaves rigid swinging alone).
  model.stretchDamping = 20.0;
  model.shearRigidity = 0.0;
  Simulation damped(scene(17, 1.0 / 16), model, control);
  damped.advanceTo(0.3);
  EXPECT_LT(totalEnergy(damped), e0 - 0.1 * maxKinetic);
}

TEST(HangingCloth, CoarseSoftClothStaysStableForSeconds)
{
  // Coarse grids of soft segments swing hard and stiffen fast: the adaptive step
  // must keep them bounded (a stiffness bound that only looks at the present
  // length, or only ahead along the present strain rate, lets these diverge).
  for (double c0 : { 100.0, 250.0 })
  {
    ModelParameters model;
    model.c0 = c0;
    Simulation sim(scene(9, 1.0 / 8), model, StepControl{});
    double peak = 0.0;
    for (int frame = 1; frame <= 75; ++frame) // 3 s at the default 0.04 s frames
    {
      ASSERT_NO_THROW(sim.advanceTo(0.04 * frame)) << "C0 = " << c0;
      peak = std::max(peak, sim.summary().strainMax);
    }
    EXPECT_LT(peak, 0.3) << "C0 = " << c0;
  }
}

TEST(HangingCloth, ViscousDampingDecaysRigidMotionAtItsRate)
{
  // A free sheet drifting at 1 m/s in zero gravity: only -alpha m v acts, so
  // v(t) = exp(-alpha t) (first-order accurate in the step).
  SceneParameters sc = scene(5, 0.05, Pinning::None);
  ModelParameters model;
  model.gravity = Vec3{ 0.0, 0.0, 0.0 };
  model.c3 = 0.0; // in vacuum: air would add its own drag
  model.viscousDamping = 3.0;
  ClothState start = makeHangingCloth(sc, model);
  std::fill(start.vy.begin(), start.vy.end(), 1.0);
  StepControl control;
  control.maxStep = 1e-4;
  Simulation sim(start, model, control);
  sim.advanceTo(0.5);
  for (double vy : sim.state().vy)
  {
    EXPECT_NEAR(vy, std::exp(-1.5), 1e-3);
  }
  EXPECT_NEAR(sim.summary().strainMax, 0.0, 1e-12); // rigid: nothing stretched
}

TEST(HangingCloth, ResultDoesNotDependOnThreadCount)
{
  fixtures::expectSameOnOneAndTwoThreads([] {
    Simulation sim(scene(33, 1.0 / 32), ModelParameters{}, StepControl{});
    sim.advanceTo(0.15);
    return sim.state();
  });
}

TEST(HangingCloth, DivergenceIsReportedAndRolledBack)
{
  // A feather-light C0 under 100 g: the segments stretch past 100 %.
  ModelParameters model;
  model.c0 = 1e-3;
  model.gravity = Vec3{ 0.0, 0.0, -1000.0 };
  Simulation sim(scene(9, 0.05), model, StepControl{});
  sim.advanceTo(0.001);
  const ClothState before = sim.state();
  try
  {
    sim.advanceTo(2.0);
    FAIL() << "expected SimulationError";
  }
  catch (const SimulationError& e)
  {
    EXPECT_NE(std::string(e.what()).find("diverged"), std::string::npos) << e.what();
  }
  EXPECT_EQ(sim.state().time, before.time);
  EXPECT_EQ(sim.state().stepCount, before.stepCount);
  EXPECT_EQ(sim.state().z, before.z);
}
