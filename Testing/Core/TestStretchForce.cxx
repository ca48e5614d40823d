// Stretch/compression term (eq. 6, 7, 10, 18) and its damping (section 4.1): the
// force is the exact derivative of the paper's energies; the damping makes an
// isolated pair's relative velocity decay at the given rate.
#include "StretchDamping.h"
#include "StretchForce.h"

#include <gtest/gtest.h>

#include <cmath>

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
