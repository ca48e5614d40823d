// Stretch/compression term (eq. 6, 7, 10, 18) and its damping (section 4.1):
// forces are minus the numerical gradient of the energy, internal forces carry no
// net force or torque.
#include "ForceAssembly.h"
#include "HangingScene.h"
#include "StretchDamping.h"
#include "StretchForce.h"
#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace cloth;

namespace
{
constexpr double Sigma = 0.01; // m
constexpr double C0 = 250.0;   // J
} // namespace

TEST(StretchForce, ForceIsDerivativeOfEnergyOnBothWells)
{
  // Central differences of the energy, relative step 1e-6 of sigma.
  const double h = 1e-6 * Sigma;
  for (double ratio : { 0.55, 0.7, 0.9, 0.99, 1.01, 1.1, 1.3, 1.6 })
  {
    const double r = ratio * Sigma;
    const SegmentResponse s = stretchResponse(r, Sigma, C0);
    const double dE = (stretchResponse(r + h, Sigma, C0).energy -
                        stretchResponse(r - h, Sigma, C0).energy) / (2 * h);
    const double dF = (stretchResponse(r + h, Sigma, C0).force -
                        stretchResponse(r - h, Sigma, C0).force) / (2 * h);
    EXPECT_NEAR(s.force, dE, 1e-6 * std::abs(dE) + 1e-9) << "r/sigma = " << ratio;
    EXPECT_NEAR(s.stiffness, dF, 1e-6 * std::abs(dF) + 1e-6) << "r/sigma = " << ratio;
    EXPECT_GE(s.stiffness, 0.0);
    // Sign: a stretched segment pulls its ends together, a compressed one pushes.
    EXPECT_EQ(s.force > 0, ratio > 1.0) << "r/sigma = " << ratio;
  }
}

TEST(StretchForce, WellsMatchThePaperEnergies)
{
  // S = C0 ((r - s)/s)^5 above sigma, R = C0 ((s - r)/r)^5 below, zero at rest.
  EXPECT_DOUBLE_EQ(stretchResponse(1.2 * Sigma, Sigma, C0).energy, C0 * std::pow(0.2, 5));
  EXPECT_DOUBLE_EQ(stretchResponse(0.8 * Sigma, Sigma, C0).energy, C0 * std::pow(0.2 / 0.8, 5));
  const SegmentResponse rest = stretchResponse(Sigma, Sigma, C0);
  EXPECT_EQ(rest.energy, 0.0);
  EXPECT_EQ(rest.force, 0.0);
  EXPECT_EQ(rest.stiffness, 0.0);
}

TEST(StretchForce, GridForceIsMinusGradientOfTotalEnergy)
{
  ClothState s = fixtures::perturbedSheet(7, 6, Sigma, 0.15, 11);
  ModelParameters model = fixtures::internalOnly(C0);
  model.stretchDamping = 0.0; // velocities are zero anyway; damping has no energy
  ForceField f;
  computeForces(s, model, 0.0, f);

  auto energyAt = [&](std::size_t p, int axis, double delta) {
    ClothState moved = s;
    std::vector<double>* coord[3] = { &moved.x, &moved.y, &moved.z };
    (*coord[axis])[p] += delta;
    ForceField scratch;
    return computeForces(moved, model, 0.0, scratch).stretchEnergy;
  };
  // Fourth-order central differences; the energy is a sum over all segments, so
  // round-off bounds the absolute accuracy: compare against the largest force.
  const double h = 1e-6 * Sigma;
  double largest = 0.0;
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    largest = std::max({ largest, std::abs(f.fx[p]), std::abs(f.fy[p]), std::abs(f.fz[p]) });
  }
  ASSERT_GT(largest, 1e-2); // N: the sheet is really strained
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    const double force[3] = { f.fx[p], f.fy[p], f.fz[p] };
    for (int axis = 0; axis < 3; ++axis)
    {
      const double gradient = (8.0 * (energyAt(p, axis, h) - energyAt(p, axis, -h)) -
                                (energyAt(p, axis, 2 * h) - energyAt(p, axis, -2 * h))) / (12 * h);
      EXPECT_NEAR(force[axis], -gradient, 1e-6 * largest + 1e-6 * std::abs(gradient))
        << "particle " << p << " axis " << axis;
    }
  }
}

TEST(StretchForce, InternalForcesHaveNoNetForceOrTorque)
{
  ClothState s = fixtures::perturbedSheet(9, 8, Sigma, 0.2, 5);
  fixtures::randomizeVelocities(s, 0.5, 3);
  ModelParameters model = fixtures::internalOnly(C0);
  model.stretchDamping = 3.0; // damping is internal too
  ForceField f;
  computeForces(s, model, 0.0, f);

  Vec3 net, torque;
  double scale = 0.0;
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    const Vec3 force{ f.fx[p], f.fy[p], f.fz[p] };
    net += force;
    torque += Vec3{ s.y[p] * force.z - s.z[p] * force.y, s.z[p] * force.x - s.x[p] * force.z,
      s.x[p] * force.y - s.y[p] * force.x };
    scale += norm(force);
  }
  ASSERT_GT(scale, 1.0); // the configuration is really strained
  EXPECT_LT(norm(net), 1e-12 * scale);
  EXPECT_LT(norm(torque), 1e-12 * scale * 0.1);
}

TEST(StretchDamping, IsolatedPairRelativeVelocityDecaysAtTheRate)
{
  // Two free particles at rest length separating at 1 m/s with no stretch force
  // (C0 tiny): the damping alone must make their relative velocity decay as
  // exp(-rate t); integrate the pair ODE with small steps.
  const double rate = 0.9, m1 = 2e-4, m2 = 5e-5;
  double v1 = -0.2, v2 = 0.8; // along the segment, m/s
  const double h = 1e-4;
  for (int k = 0; k < 10000; ++k) // 1 s
  {
    const double tension = stretchDampingForce(rate, m1, m2, v2 - v1);
    v1 += h * tension / m1;
    v2 -= h * tension / m2;
  }
  EXPECT_NEAR(v2 - v1, std::exp(-rate * 1.0), 1e-4);
  // Momentum is untouched by an internal force.
  EXPECT_NEAR(m1 * v1 + m2 * v2, m1 * -0.2 + m2 * 0.8, 1e-15);
}
