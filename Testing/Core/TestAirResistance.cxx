// Air resistance (eq. 21): terminal velocity of a falling sheet, drag along the
// relative wind, no energy fed in by still air, wind pushing the cloth downwind.
#include "AirResistance.h"
#include "ForceAssembly.h"
#include "Simulation.h"
#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace cloth;

TEST(AirResistance, NormalOfAFlatPatchAndDegenerateCases)
{
  const Vec3 e{ 1, 0, 0 }, w{ -1, 0, 0 }, n{ 0, 0, 1 }, s{ 0, 0, -1 };
  const Vec3 inner = surfaceNormal(&e, &w, &n, &s);
  EXPECT_NEAR(std::abs(inner.y), 1.0, 1e-15); // the x-z plane's normal is +-y
  const Vec3 corner = surfaceNormal(&e, nullptr, &n, nullptr);
  EXPECT_NEAR(dot(corner, inner), 1.0, 1e-15); // same orientation from one quadrant
  EXPECT_EQ(norm(surfaceNormal(&e, &w, nullptr, nullptr)), 0.0); // a line has none
}

TEST(AirResistance, DragIsAlongTheRelativeWindWithProjectedArea)
{
  const Vec3 normal{ 0, 0, 1 };
  for (const Vec3 U : { Vec3{ 0, 0, 2 }, Vec3{ 0, 0, -2 }, Vec3{ 1, 0, 1 }, Vec3{ -3, 1, -0.5 } })
  {
    const Vec3 f = airForce(0.6, 1e-4, normal, U);
    EXPECT_NEAR(norm(cross(f, U)), 0.0, 1e-15);
    EXPECT_GE(dot(f, U), 0.0); // pushes with the wind, whatever side it hits
    // |F| = C3 * (area projected across the wind) * |U|^2
    const double projected = 1e-4 * std::abs(dot(normal, U)) / norm(U);
    EXPECT_NEAR(norm(f), 0.6 * projected * dot(U, U), 1e-15);
  }
}

TEST(AirResistance, StillAirNeverFeedsEnergyIn)
{
  // Forces from air alone: an unstrained sheet (no stretch force), no gravity,
  // no damping, random velocities; every particle's drag power is <= 0.
  ClothState s = fixtures::perturbedSheet(9, 7, 0.02, 0.0, 1);
  fixtures::randomizeVelocities(s, 2.0, 9);
  ModelParameters model = fixtures::internalOnly(100.0);
  model.stretchDamping = 0.0;
  model.c3 = 0.6;
  ForceField f;
  computeForces(s, model, 0.0, f);
  double total = 0.0;
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    const double power = f.fx[p] * s.vx[p] + f.fy[p] * s.vy[p] + f.fz[p] * s.vz[p];
    EXPECT_LE(power, 0.0) << "particle " << p;
    total += power;
  }
  EXPECT_LT(total, -1e-4); // W: the air really took energy out
}

TEST(AirResistance, FallingSheetReachesTerminalVelocity)
{
  // A free sheet in the x-z plane falling along -y, flat to the air: every
  // particle has m / a = w, so m g = C3 a v^2 gives v_t = sqrt(w g / C3) for all.
  SceneParameters scene;
  scene.kind = SceneKind::Hanging;
  scene.nx = scene.ny = 9;
  scene.spacing = 0.05;
  scene.pinning = Pinning::None;
  ModelParameters model;
  model.gravity = Vec3{ 0.0, -9.81, 0.0 };
  model.c3 = 0.6;
  Simulation sim(scene, model, StepControl{});
  const double terminal = std::sqrt(model.arealDensity * 9.81 / model.c3); // 1.81 m/s
  sim.advanceTo(0.1);
  EXPECT_LT(-sim.state().vy[40], 0.9 * terminal); // still accelerating early on
  sim.advanceTo(2.0); // ~11 time constants v_t / g
  for (std::size_t p = 0; p < sim.state().size(); ++p)
  {
    EXPECT_NEAR(-sim.state().vy[p], terminal, 1e-3 * terminal) << "particle " << p;
    EXPECT_NEAR(sim.state().vx[p], 0.0, 1e-9);
  }
}

TEST(AirResistance, WindPushesTheClothDownwind)
{
  SceneParameters scene;
  scene.kind = SceneKind::Hanging;
  scene.nx = scene.ny = 9;
  scene.spacing = 1.0 / 8;
  scene.pinning = Pinning::TopEdge;
  for (double direction : { 1.0, -1.0 })
  {
    ModelParameters model;
    model.c3 = 0.6;
    model.wind = Vec3{ 0.0, 5.0 * direction, 0.0 }; // across the hanging sheet
    Simulation sim(scene, model, StepControl{});
    sim.advanceTo(1.0);
    double meanY = 0.0;
    for (double y : sim.state().y)
    {
      meanY += y / static_cast<double>(sim.state().size());
    }
    EXPECT_GT(direction * meanY, 0.05) << "wind " << model.wind.y << " m/s"; // m
  }
  // No wind: the hanging sheet stays in its plane.
  ModelParameters still;
  still.c3 = 0.6;
  Simulation sim(scene, still, StepControl{});
  sim.advanceTo(1.0);
  for (double y : sim.state().y)
  {
    EXPECT_EQ(y, 0.0);
  }
}
