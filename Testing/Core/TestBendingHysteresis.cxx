// Bending hysteresis (sections 3.3, 4.2): the branch rule, and a virtual KES
// bending test - a sheet bent kinematically through the KES cycle 0 -> +2.5 ->
// -2.5 -> 0 1/cm, its moment read from the assembled forces by virtual work -
// that gives back the material's B and 2HB, dissipates energy, and rests off
// flat when unloaded (the deformed equilibrium of Figure 14).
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

namespace
{
constexpr double Sigma = 0.002; // m: 2.5 / cm keeps sigma K well below 2

/// Places an nx x ny sheet with its weft yarns on a circle of signed curvature K
/// (1/m), chord sigma between neighbours; the warp stays straight along z.
void bend(ClothState& s, double curvature)
{
  const double step = 2.0 * std::asin(0.5 * Sigma * curvature);
  for (int i = 0; i < s.grid.ny; ++i)
  {
    for (int j = 0; j < s.grid.nx; ++j)
    {
      const std::size_t p = s.grid.index(i, j);
      if (std::abs(curvature) < 1e-9)
      {
        s.x[p] = j * Sigma;
        s.y[p] = 0.0;
      }
      else
      {
        s.x[p] = std::sin(j * step) / curvature;
        s.y[p] = (1.0 - std::cos(j * step)) / curvature;
      }
      s.z[p] = i * Sigma;
    }
  }
}

/// The KES cycle on the sheet (moment per width against curvature).
std::vector<fixtures::LoopPoint> kesBendingLoop(const ModelParameters& model)
{
  const int nx = 9, ny = 4;
  const double step = kes::curvature(0.01);
  return fixtures::virtualWorkLoop(fixtures::perturbedSheet(nx, ny, Sigma, 0.0, 1), model, bend,
    fixtures::kesCycle(kes::curvature(2.5), step), (nx - 2) * Sigma * (ny - 1) * Sigma, 1e-4);
}

double momentAt(const std::vector<fixtures::LoopPoint>& loop, double k, bool loading)
{
  return fixtures::loopValueAt(loop, k, loading, kes::curvature(0.01));
}
} // namespace

TEST(BendingHysteresis, VirtualKesBendingTestGivesBackBAnd2HBForEachMaterial)
{
  for (const char* file : { "cotton.kes", "wool.kes", "wool-polyester.kes" })
  {
    const Material material = readMaterialFile(std::string(CLOTH_DATA_DIR) + "/materials/" + file);
    ModelParameters model = fixtures::internalOnly(100.0);
    applyMaterial(material, model);
    model.shearRigidity = 0.0;
    model.bendingHysteresisTransition = kes::curvature(0.05);
    const std::vector<fixtures::LoopPoint> loop = kesBendingLoop(model);

    // KES reading: B is the slope of the loading branch between 0.5 and 1.5 /cm,
    // 2HB its width at 1 /cm.
    const double k1 = kes::curvature(0.5), k2 = kes::curvature(1.5), k = kes::curvature(1.0);
    const double slope = (momentAt(loop, k2, true) - momentAt(loop, k1, true)) / (k2 - k1);
    const double width = momentAt(loop, k, true) - momentAt(loop, k, false);
    EXPECT_NEAR(slope, material.bendingRigidityWeft, 0.05 * material.bendingRigidityWeft) << file;
    EXPECT_NEAR(width, material.bendingHysteresisWeft, 0.05 * material.bendingHysteresisWeft) << file;

    // The loop dissipates: the work done over the closed cycle is positive.
    EXPECT_GT(fixtures::loopWork(loop), 0.5 * width * 2.0 * kes::curvature(2.5)) << file; // about 2HB x 2 Kmax
    // Unloading from +2.5 /cm, the moment vanishes off flat, at K = (2HB/2) / B.
    const double rest = 0.5 * material.bendingHysteresisWeft / material.bendingRigidityWeft;
    EXPECT_GT(momentAt(loop, rest + kes::curvature(0.1), false), 0.0) << file;
    EXPECT_LT(momentAt(loop, rest - kes::curvature(0.1), false), 0.0) << file;
  }
}

TEST(BendingHysteresis, ElasticWithoutWidth)
{
  ModelParameters model = fixtures::internalOnly(100.0);
  model.bendingRigidityWeft = 1e-5;
  const std::vector<fixtures::LoopPoint> loop = kesBendingLoop(model);
  const double k = kes::curvature(1.0);
  EXPECT_NEAR(momentAt(loop, k, true), momentAt(loop, k, false), 1e-9);
  EXPECT_NEAR(momentAt(loop, k, true), 1e-5 * k, 1e-3 * 1e-5 * k);
}

TEST(BendingHysteresis, HangingClothLosesEnergyToTheLoop)
{
  // Undamped stretch, with and without a bending loop, gravity tilted out of
  // the cloth's plane so that it swings and bends out of plane (the loop acts
  // on out-of-plane bending only): the loop never creates energy (beyond the
  // explicit step's own small drift) and the cloth with it ends with less.
  auto run = [](double width) {
    SceneParameters scene;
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
