// Virtual cantilever test (Peirce, ASTM D1388): the measured bending length of
// the simulated strip follows c = (B / W)^(1/3), for two fabrics and two
// resolutions, and approaches it as the grid is refined; the strip's droop
// converges at second order in the spacing to the exact heavy elastica.
#include "CantileverInstrument.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace cloth;

namespace
{
struct Fabric
{
  const char* name;
  double rigidity;     // B, N m
  double arealDensity; // w, kg/m^2
};
// The heavy elastica: an inextensible strip of bending length c clamped
// horizontally at s = 0, free at s = L, under its own weight. With s in units
// of c and theta the slope below the horizontal,
//   theta'' = -(L/c - s) cos theta,  theta(0) = 0,  theta'(L/c) = 0
// (B theta'' = -w g (L - s) cos theta). Solved by shooting on theta'(0) with
// classical Runge-Kutta; returns the chord angle from the clamp to the tip, rad.
class HeavyElastica
{
public:
  explicit HeavyElastica(double lengthOverC)
    : Length(lengthOverC)
  {
  }

  double chordAngle() const
  {
    double low = 0.0, high = Length * Length; // theta'(0) = the integral of (L - s) cos theta <= L^2 / 2
    for (int iteration = 0; iteration < 60; ++iteration)
    {
      const double root = 0.5 * (low + high);
      (shoot(root, 2000).slopeRate > 0.0 ? high : low) = root;
    }
    const Shape tip = shoot(0.5 * (low + high), 20000);
    return std::atan2(tip.drop, tip.reach);
  }

private:
  struct Shape
  {
    double slope = 0.0, slopeRate = 0.0, reach = 0.0, drop = 0.0; // theta, theta', x, -z (units of c)
  };

  Shape rate(double s, const Shape& y) const
  {
    return { y.slopeRate, -(Length - s) * std::cos(y.slope), std::cos(y.slope), std::sin(y.slope) };
  }

  static Shape along(const Shape& y, double h, const Shape& dy)
  {
    return { y.slope + h * dy.slope, y.slopeRate + h * dy.slopeRate, y.reach + h * dy.reach, y.drop + h * dy.drop };
  }

  Shape shoot(double rootCurvature, int steps) const
  {
    Shape y;
    y.slopeRate = rootCurvature;
    const double h = Length / steps;
    for (int k = 0; k < steps; ++k)
    {
      const double s = k * h;
      const Shape k1 = rate(s, y);
      const Shape k2 = rate(s + 0.5 * h, along(y, 0.5 * h, k1));
      const Shape k3 = rate(s + 0.5 * h, along(y, 0.5 * h, k2));
      const Shape k4 = rate(s + h, along(y, h, k3));
      y.slope += h / 6.0 * (k1.slope + 2.0 * k2.slope + 2.0 * k3.slope + k4.slope);
      y.slopeRate += h / 6.0 * (k1.slopeRate + 2.0 * k2.slopeRate + 2.0 * k3.slopeRate + k4.slopeRate);
      y.reach += h / 6.0 * (k1.reach + 2.0 * k2.reach + 2.0 * k3.reach + k4.reach);
      y.drop += h / 6.0 * (k1.drop + 2.0 * k2.drop + 2.0 * k3.drop + k4.drop);
    }
    return y;
  }

  double Length;
};

} // namespace

TEST(Cantilever, HeavyElasticaReference)
{
  // L = 2c: the strip reaches the 41.5 degrees ASTM D1388 reads c = L/2 at.
  EXPECT_NEAR(HeavyElastica(2.0).chordAngle() * 180.0 / cloth::Pi, 41.49, 0.01);
  // A short strip: the small-deflection beam, tip drop w g L^4 / (8 B), so the
  // chord angle is atan((L/c)^3 / 8).
  EXPECT_NEAR(HeavyElastica(0.3).chordAngle(), std::atan(0.3 * 0.3 * 0.3 / 8.0), 2e-5);
}

TEST(Cantilever, DroopConvergesAtSecondOrderToTheHeavyElastica)
{
  // The Custom fabric of the README's table (W 200 g/m^2, B 0.05 gf cm^2/cm,
  // no loop), its stretch 10^4 stiffer than the default C0 so that the strip is
  // the elastica's inextensible one (at the default C0 its own weight stretches
  // it by about 0.01 degrees of droop, which is the fabric, not the grid).
  ModelParameters model;
  model.arealDensity = 0.2;
  model.bendingRigidityWeft = model.bendingRigidityWarp = 0.05 * 9.80665e-5;
  model.c0 *= 1e4;
  const double c = expectedBendingLength(model);
  // Relaxed by Newton steps (70-160 of them; explicit Euler takes 10^4-10^6
  // for so stiff a stretch), solved tightly enough that the stiff stretch
  // leaves every particle in balance to the instrument's 0.1 % of its weight.
  StepControl relaxation;
  relaxation.integrator = Integrator::ImplicitEulerNewton;
  relaxation.maxStep = 0.04;
  relaxation.newtonTolerance = 1e-6;
  struct Case
  {
    double lengthOverC;
    double errorAt24; // bound on |chord angle - exact| at 24 segments, degrees
  };
  // Measured on this build: 0.013, 0.085 and 0.16 degrees at 24
  // segments; before the clamp-edge hinge (HingeShare.h) 0.60, 2.36, 1.80.
  for (const Case& test : { Case{ 1.0, 0.03 }, Case{ 2.0, 0.15 }, Case{ 4.0, 0.3 } })
  {
    const double exact = HeavyElastica(test.lengthOverC).chordAngle();
    std::vector<double> errors;
    for (int segments : { 12, 24, 48, 96 })
    {
      CantileverParameters strip;
      strip.overhang = test.lengthOverC * c;
      strip.segments = segments;
      strip.tolerance = 1e-8;
      const CantileverResult r = runCantileverTest(strip, model, relaxation);
      ASSERT_TRUE(r.converged) << "L/c " << test.lengthOverC << ", " << segments << " segments";
      errors.push_back(std::abs(r.tipAngle - exact) * 180.0 / cloth::Pi);
    }
    EXPECT_LT(errors[1], test.errorAt24) << "L/c " << test.lengthOverC << ": " << errors[1] << " degrees at 24 segments";
    for (std::size_t k = 0; k + 1 < errors.size(); ++k)
    {
      // Second order halves the error four times per halving of the spacing;
      // first order (the clamp sigma/2 inside the clamp) only twice.
      const double order = std::log2(errors[k] / errors[k + 1]);
      EXPECT_GT(order, 1.6) << "L/c " << test.lengthOverC << ", " << (12 << k) << " to " << (24 << k)
                            << " segments: errors " << errors[k] << " and " << errors[k + 1] << " degrees";
    }
  }
}

TEST(Cantilever, PeirceRelation)
{
  // c = l (cos(theta/2) / (8 tan theta))^(1/3); at 30 degrees 0.593569 l.
  EXPECT_NEAR(peirceBendingLength(2.0, 30.0 * cloth::Pi / 180.0), 2.0 * 0.5935694, 1e-6);
  // ASTM D1388 reads c = l / 2 where the tip reaches 41.5 degrees: Peirce's
  // relation gives 0.509 l there, the standard's rounding.
  EXPECT_NEAR(peirceBendingLength(1.0, 41.5 * cloth::Pi / 180.0), 0.5, 0.01);
}

TEST(Cantilever, BendingLengthFollowsRigidityOverWeight)
{
  const Fabric fabrics[] = { { "stiff cotton-like", 2e-5, 0.2 }, { "soft wool-like", 0.6e-5, 0.3 } };
  for (const Fabric& fabric : fabrics)
  {
    ModelParameters model;
    model.bendingRigidityWeft = model.bendingRigidityWarp = fabric.rigidity;
    model.arealDensity = fabric.arealDensity;
    const double expected = std::cbrt(fabric.rigidity / (fabric.arealDensity * 9.81));
    // Peirce's relation is itself an approximation of the elastica: on the
    // exact heavy elastica at l = 2c it reads c 1.9 % long. The grid's reading
    // converges to that.
    const double overhang = 2.0 * expected; // the tip then droops to about 41.5 degrees
    const double peirceOnTheElastica = peirceBendingLength(overhang, HeavyElastica(2.0).chordAngle());
    double previousError = 1.0;
    for (int segments : { 12, 24 })
    {
      CantileverParameters test;
      test.overhang = overhang;
      test.segments = segments;
      const CantileverResult r = runCantileverTest(test, model, StepControl{});
      ASSERT_TRUE(r.converged) << fabric.name << ", " << segments << " segments";
      EXPECT_NEAR(r.expectedBendingLength, expected, 1e-12);
      EXPECT_LT(std::abs(r.bendingLength / expected - 1.0), 0.10)
        << fabric.name << ", " << segments << " segments: c = " << r.bendingLength << " m, expected " << expected
        << " m";
      const double error = std::abs(r.bendingLength / peirceOnTheElastica - 1.0);
      EXPECT_LT(error, previousError) << "refining the grid must bring c closer to Peirce's reading of the elastica";
      EXPECT_NEAR(r.tipAngle * 180.0 / cloth::Pi, 41.5, 6.0);
      previousError = error;
    }
  }
}

TEST(Cantilever, RejectsAStripWithoutRigidityOrWithSidewaysGravity)
{
  CantileverParameters test;
  ModelParameters model; // B = 0: a string, not a cantilever
  EXPECT_THROW(runCantileverTest(test, model, StepControl{}), std::invalid_argument);
  model.bendingRigidityWeft = 1e-5;
  model.gravity = Vec3{ 9.81, 0.0, 0.0 };
  EXPECT_THROW(runCantileverTest(test, model, StepControl{}), std::invalid_argument);
  test.segments = 1;
  model.gravity = Vec3{ 0.0, 0.0, -9.81 };
  EXPECT_THROW(runCantileverTest(test, model, StepControl{}), std::invalid_argument);
}
