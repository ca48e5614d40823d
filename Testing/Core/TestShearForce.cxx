// Shearing (eq. 15, 17, 20; Figure 8), elastic part: a uniformly sheared weave
// has the shear angle it was given in every quadrant, opening and closing
// quadrants alternate, the energy is G sigma^2 phi^2 / 2 per cell, and the
// quadrant forces are the exact gradient of the quadrant energy.
#include "ForceAssembly.h"
#include "ShearForce.h"
#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace cloth;

namespace
{
constexpr double Sigma = 0.01; // m
constexpr double G = 50.0;     // N/m per rad

/// An nx x ny weave in the x-z plane whose warp yarns lean by phi: the weft
/// stays along x, every warp segment keeps its length sigma.
ClothState shearedSheet(int nx, int ny, double phi)
{
  ClothState s = fixtures::perturbedSheet(nx, ny, Sigma, 0.0, 1);
  for (int i = 0; i < ny; ++i)
  {
    for (int j = 0; j < nx; ++j)
    {
      const std::size_t p = s.grid.index(i, j);
      s.x[p] = j * Sigma + i * Sigma * std::sin(phi);
      s.z[p] = i * Sigma * std::cos(phi);
    }
  }
  return s;
}
} // namespace

TEST(ShearForce, QuadrantAngleAndEnergy)
{
  for (double degrees : { -8.0, -1.0, 0.5, 8.0, 30.0 })
  {
    const double phi = degrees * cloth::Pi / 180.0;
    const Vec3 c{ 0, 0, 0 }, east{ Sigma, 0, 0 }, north{ Sigma * std::sin(phi), 0, Sigma * std::cos(phi) };
    const QuadrantResponse q = quadrantResponse(east, c, north, G, Sigma);
    EXPECT_NEAR(q.angle, phi, 1e-12) << degrees << " degrees";
    EXPECT_NEAR(q.energy, G * Sigma * Sigma * phi * phi / 8.0, 1e-15);
  }
}

TEST(ShearForce, QuadrantForcesAreTheGradientOfItsEnergy)
{
  const Vec3 a{ 0.011, 0.001, 0.002 }, c{ 0.0, 0.0, 0.0 }, b{ 0.003, -0.002, 0.009 };
  const QuadrantResponse q = quadrantResponse(a, c, b, G, Sigma);
  const double step = 1e-8;
  auto energy = [&](Vec3 aa, Vec3 cc, Vec3 bb) { return quadrantResponse(aa, cc, bb, G, Sigma).energy; };
  const Vec3 axes[3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  const Vec3 onCentre = -1.0 * (q.onFirst + q.onSecond);
  const double scale = G * Sigma; // N
  for (int k = 0; k < 3; ++k)
  {
    const Vec3 d = step * axes[k];
    EXPECT_NEAR(dot(q.onFirst, axes[k]), -(energy(a + d, c, b) - energy(a - d, c, b)) / (2 * step), 1e-7 * scale);
    EXPECT_NEAR(dot(q.onSecond, axes[k]), -(energy(a, c, b + d) - energy(a, c, b - d)) / (2 * step), 1e-7 * scale);
    EXPECT_NEAR(dot(onCentre, axes[k]), -(energy(a, c + d, b) - energy(a, c - d, b)) / (2 * step), 1e-7 * scale);
  }
}

TEST(ShearForce, UniformlyShearedWeave)
{
  const double phi = 8.0 * cloth::Pi / 180.0; // the KES shear test's largest angle
  const int nx = 7, ny = 6;
  ClothState s = shearedSheet(nx, ny, phi);
  ModelParameters model = fixtures::internalOnly(100.0);
  model.shearRigidity = G;
  ForceField f;
  const ForceSummary summary = computeForces(s, model, 0.0, f);
  const double cells = (nx - 1) * (ny - 1);
  EXPECT_NEAR(summary.shearEnergy, cells * G * Sigma * Sigma * phi * phi / 2.0, 1e-12);
  EXPECT_NEAR(summary.stretchEnergy, 0.0, 1e-15); // no segment changed length
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    EXPECT_NEAR(f.shearAngle[p], phi, 1e-12) << "particle " << p;
  }
  // Opening and closing quadrants: east-north closes, north-west opens.
  const Vec3 c{ s.x[8], s.y[8], s.z[8] };
  const Vec3 east{ s.x[9], s.y[9], s.z[9] }, north{ s.x[8 + nx], s.y[8 + nx], s.z[8 + nx] },
    west{ s.x[7], s.y[7], s.z[7] };
  EXPECT_NEAR(quadrantResponse(east, c, north, G, Sigma).angle, phi, 1e-12);
  EXPECT_NEAR(quadrantResponse(north, c, west, G, Sigma).angle, -phi, 1e-12);
}

TEST(ShearForce, UnshearedWeaveFeelsNothing)
{
  ClothState s = fixtures::perturbedSheet(6, 5, Sigma, 0.0, 1);
  ModelParameters model = fixtures::internalOnly(100.0);
  model.shearRigidity = G;
  ForceField f;
  const ForceSummary summary = computeForces(s, model, 0.0, f);
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    EXPECT_NEAR(norm(Vec3{ f.fx[p], f.fy[p], f.fz[p] }), 0.0, 1e-15);
  }
  EXPECT_NEAR(summary.shearEnergy, 0.0, 1e-20);
}

namespace
{
/// A 3 cm square weave of spacing sigma bent without stretch or shear onto a
/// cylinder of radius r whose axis lies at `axisAngle` (rad) to the weft: an
/// isometry, so the continuum has no shear energy. Returns the discrete
/// model's shear energy over its bending energy.
double spuriousShearOverBending(double sigma, double r, double axisAngle)
{
  ModelParameters model;
  model.arealDensity = 0.0837; // Petrak F2: W, the geometric mean of its FAST B, and its G
  model.bendingRigidityWeft = model.bendingRigidityWarp = 1.52e-6;
  model.shearRigidity = 16.0;
  model.gravity = Vec3{ 0.0, 0.0, 0.0 };
  const int n = static_cast<int>(std::lround(0.03 / sigma)) + 1;
  ClothState s = restingState(ClothGrid{ n, n, sigma }, model.arealDensity);
  const double c = std::cos(axisAngle), sn = std::sin(axisAngle);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const double u = j * sigma - 0.015, v = i * sigma - 0.015;
      const double along = c * u + sn * v, across = (-sn * u + c * v) / r; // arc angle around the axis
      const double y = r * std::sin(across);
      const std::size_t p = s.grid.index(i, j);
      s.x[p] = c * along - sn * y;
      s.y[p] = sn * along + c * y;
      s.z[p] = r * (1.0 - std::cos(across));
    }
  }
  ForceField forces;
  const ForceSummary energy = computeForces(s, model, 0.0, forces);
  return energy.shearEnergy / energy.bendingEnergy;
}
} // namespace

TEST(ShearForce, ABiasFoldLocksAsTheFourthPowerOfTheSpacing)
{
  // The quadrants measure the angle between chords, not between the yarns'
  // tangents: bent across the yarns, a weave that does not shear reads a
  // shear angle of order (sigma / r)^2, and its shear energy over its bending
  // energy is of order (G / B) sigma^4 / r^2. Measured on a 5 mm fold of F2
  // at 45 degrees: 6.6 at sigma 5 mm (61 x 61 across a 30 cm Cusick specimen),
  // 0.39 at 2.5 mm, 0.12 at 1.875 mm (161 x 161). A fold along a yarn reads none.
  const double r = 0.005;
  for (double sigma : { 0.005, 0.0025 })
  {
    EXPECT_LT(spuriousShearOverBending(sigma, r, 0.0), 1e-9) << "a fold along the warp shears nothing";
  }
  const double bias = cloth::Pi / 4.0;
  const double coarse = spuriousShearOverBending(0.005, r, bias);
  const double fine = spuriousShearOverBending(0.0025, r, bias);
  const double finer = spuriousShearOverBending(0.00125, r, bias);
  EXPECT_NEAR(coarse, 6.6, 0.5) << "the lock at 61 x 61";
  EXPECT_NEAR(std::log2(coarse / fine), 4.0, 0.4);
  EXPECT_NEAR(std::log2(fine / finer), 4.0, 0.4);
}
