// Bending (eq. 11-14, 19, Figure 3), elastic part: the curvature of a hinge on a
// circle is the circle's, the energy is sigma^2 B K^2 / 2, a flat sheet feels
// nothing, and each hinge's forces are the exact gradient of its energy.
#include "BendingForce.h"
#include "ForceAssembly.h"
#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace cloth;

namespace
{
constexpr double Sigma = 0.01; // m
constexpr double B = 3e-4;     // N m
} // namespace

TEST(BendingForce, HingeOnACircleHasItsCurvatureAndEnergy)
{
  for (double radius : { 0.004, 0.01, 0.05, 1.0 }) // m; 0.004 m is K = 2.5 / cm
  {
    if (Sigma > 2 * radius)
    {
      continue;
    }
    // Three points a chord sigma apart on a circle of the given radius.
    const double step = 2.0 * std::asin(Sigma / (2.0 * radius));
    auto onCircle = [&](double angle) {
      return Vec3{ radius * std::sin(angle), radius * (1.0 - std::cos(angle)), 0.0 };
    };
    const HingeResponse h = hingeResponse(onCircle(-step), onCircle(0.0), onCircle(step), B, Sigma);
    EXPECT_NEAR(h.curvature, 1.0 / radius, 1e-9 / radius) << "R = " << radius;
    EXPECT_NEAR(h.energy, 0.5 * Sigma * Sigma * B * h.curvature * h.curvature, 1e-12 * B);
    // The forces straighten the hinge: the centre (the arc's lowest point) is
    // pushed up towards the chord through the ends, the ends down.
    const Vec3 onCentre = -1.0 * (h.onFirst + h.onSecond);
    EXPECT_GT(onCentre.y, 0.0);
    EXPECT_LT(h.onFirst.y, 0.0);
    EXPECT_LT(h.onSecond.y, 0.0);
  }
}

TEST(BendingForce, HingeForcesAreTheGradientOfItsEnergy)
{
  const Vec3 a{ -0.011, 0.002, 0.001 }, c{ 0.0, 0.0, 0.0 }, b{ 0.009, 0.004, -0.002 };
  const HingeResponse h = hingeResponse(a, c, b, B, Sigma);
  const double step = 1e-8;
  auto energy = [&](Vec3 aa, Vec3 cc, Vec3 bb) { return hingeResponse(aa, cc, bb, B, Sigma).energy; };
  const Vec3 axes[3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  const Vec3 onCentre = -1.0 * (h.onFirst + h.onSecond);
  for (int k = 0; k < 3; ++k)
  {
    const Vec3 d = step * axes[k];
    const double ga = (energy(a + d, c, b) - energy(a - d, c, b)) / (2 * step);
    const double gb = (energy(a, c, b + d) - energy(a, c, b - d)) / (2 * step);
    const double gc = (energy(a, c + d, b) - energy(a, c - d, b)) / (2 * step);
    EXPECT_NEAR(dot(h.onFirst, axes[k]), -ga, 1e-6 * B / Sigma);
    EXPECT_NEAR(dot(h.onSecond, axes[k]), -gb, 1e-6 * B / Sigma);
    EXPECT_NEAR(dot(onCentre, axes[k]), -gc, 1e-6 * B / Sigma);
  }
}

TEST(BendingForce, FlatUnstrainedSheetFeelsNoForce)
{
  ClothState s = fixtures::perturbedSheet(8, 6, Sigma, 0.0, 1); // exact grid
  ModelParameters model = fixtures::internalOnly(100.0);
  model.bendingRigidityWeft = B;
  model.bendingRigidityWarp = 2 * B;
  ForceField f;
  const ForceSummary summary = computeForces(s, model, 0.0, f);
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    EXPECT_NEAR(f.fx[p], 0.0, 1e-15);
    EXPECT_NEAR(f.fy[p], 0.0, 1e-15);
    EXPECT_NEAR(f.fz[p], 0.0, 1e-15);
  }
  EXPECT_NEAR(summary.bendingEnergy, 0.0, 1e-18);
}

TEST(BendingForce, CurvedSheetStoresTheContinuumEnergy)
{
  // A sheet rolled onto a cylinder of radius R about the z axis: the weft yarns
  // have curvature 1/R, the warp yarns none. The bending energy must be the
  // continuum B K^2 / 2 times the area the hinges cover: (nx - 2) sigma along
  // the weft by the full width (ny - 1) sigma (edge rows count half).
  const int nx = 9, ny = 5;
  const double radius = 0.05;
  ClothState s = fixtures::perturbedSheet(nx, ny, Sigma, 0.0, 1);
  const double step = 2.0 * std::asin(Sigma / (2.0 * radius));
  for (int i = 0; i < ny; ++i)
  {
    for (int j = 0; j < nx; ++j)
    {
      const std::size_t p = s.grid.index(i, j);
      s.x[p] = radius * std::sin(j * step);
      s.y[p] = radius * (1.0 - std::cos(j * step));
    }
  }
  ModelParameters model = fixtures::internalOnly(100.0);
  model.bendingRigidityWeft = B;
  model.bendingRigidityWarp = 7 * B; // the straight warp yarns store nothing
  ForceField f;
  const double energy = computeForces(s, model, 0.0, f).bendingEnergy;
  const double area = (nx - 2) * Sigma * (ny - 1) * Sigma;
  EXPECT_NEAR(energy, 0.5 * B / (radius * radius) * area, 1e-12 * energy);
  // The reported curvature: 1/R inside the weft yarns, 0 at their ends; the
  // warp yarns stay straight.
  for (int i = 0; i < ny; ++i)
  {
    for (int j = 0; j < nx; ++j)
    {
      const std::size_t p = s.grid.index(i, j);
      const bool inside = j > 0 && j + 1 < nx;
      EXPECT_NEAR(f.weftCurvature[p], inside ? 1.0 / radius : 0.0, 1e-9 / radius);
      EXPECT_NEAR(f.warpCurvature[p], 0.0, 1e-6);
    }
  }
}

TEST(BendingForce, WeftAndWarpRigiditiesActOnTheirOwnYarns)
{
  // A sheet folded about the z axis (a crease along the warp) bends only the weft
  // yarns: the energy is carried by the weft rigidity alone.
  ClothState s = fixtures::perturbedSheet(7, 5, Sigma, 0.0, 1);
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    s.y[p] = 0.3 * std::abs(s.x[p]); // V shape across x
  }
  ModelParameters weftOnly = fixtures::internalOnly(100.0);
  weftOnly.bendingRigidityWeft = B;
  ModelParameters warpOnly = fixtures::internalOnly(100.0);
  warpOnly.bendingRigidityWarp = B;
  ForceField f;
  EXPECT_GT(computeForces(s, weftOnly, 0.0, f).bendingEnergy, 1e-3 * B);
  EXPECT_NEAR(computeForces(s, warpOnly, 0.0, f).bendingEnergy, 0.0, 1e-18);
}
