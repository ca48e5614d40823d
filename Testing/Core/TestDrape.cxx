// The drape scenes and the Cusick drape test: the cut specimen's masses and
// forces, the drape coefficient and node count of known shapes, and the test
// itself on the shipped fabrics (a stiffer fabric drapes less).
#include "CusickInstrument.h"
#include "DrapeScene.h"
#include "ForceAssembly.h"
#include "Material.h"
#include "MaterialPresets.h"
#include "Simulation.h"
#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace cloth;

namespace
{

SceneParameters cusickScene(int n)
{
  SceneParameters scene;
  scene.kind = SceneKind::Cusick;
  scene.nx = scene.ny = n;
  return scene;
}
} // namespace

TEST(Drape, NodesAreTheWavesOfTheOutline)
{
  for (int waves : { 0, 5, 7, 9 })
  {
    std::vector<double> outline(360);
    std::mt19937 rng(waves);
    std::uniform_real_distribution<double> noise(-0.0005, 0.0005);
    for (int k = 0; k < 360; ++k)
    {
      outline[k] = 0.12 + 0.01 * std::cos(waves * k * Pi / 180.0) + noise(rng);
    }
    EXPECT_EQ(countNodes(outline, 15, 0.003), waves);
  }
}

TEST(Drape, CusickSpecimenIsACutDiscWithItsAreaAndAFlatDrapeCoefficientOfOne)
{
  const ModelParameters model;
  const ClothState s = makeDrapeSheet(cusickScene(41), model);
  ASSERT_EQ(s.present.size(), s.size());
  double specimenMass = 0.0;
  int clamped = 0;
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    const double r = std::hypot(s.x[p], s.y[p]);
    if (s.isPresent(p))
    {
      specimenMass += s.mass[p];
      EXPECT_LE(r, CusickSpecimenRadius + s.grid.spacing);
      clamped += s.pinned[p] ? 1 : 0;
      EXPECT_EQ(s.pinned[p] != 0, r <= CusickSupportRadius * (1.0 + 1e-12)) << "particle " << p;
    }
    else
    {
      EXPECT_TRUE(s.pinned[p]);
      EXPECT_GT(r, CusickSpecimenRadius - s.grid.spacing);
    }
  }
  const DrapeReading flat = measureDrape(s, CusickSupportRadius, CusickSpecimenRadius);
  // The cut disc's area is within a cell row of the circle's, and its mass w Sf.
  EXPECT_NEAR(flat.flatArea, Pi * CusickSpecimenRadius * CusickSpecimenRadius, 2 * Pi * 0.15 * s.grid.spacing);
  EXPECT_NEAR(specimenMass, model.arealDensity * flat.flatArea, 1e-12);
  EXPECT_NEAR(flat.coefficient, 1.0, 0.01);
  EXPECT_EQ(flat.nodes, 0);
  EXPECT_GT(clamped, 100);
}

TEST(Drape, CusickGeometryFollowsTheSpecimenAndSupportDiameters)
{
  // The standards' stiff-fabric geometry: a 36 cm specimen on the 18 cm disc.
  SceneParameters scene = cusickScene(41);
  scene.cusickSpecimenDiameter = 0.36;
  const ModelParameters model;
  const ClothState s = makeDrapeSheet(scene, model);
  EXPECT_NEAR(s.grid.spacing, 0.36 / 40, 1e-15);
  double largest = 0.0;
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    const double r = std::hypot(s.x[p], s.y[p]);
    if (s.isPresent(p))
    {
      largest = std::max(largest, r);
      EXPECT_EQ(s.pinned[p] != 0, r <= 0.09 * (1.0 + 1e-12)) << "particle " << p;
    }
  }
  EXPECT_GT(largest, 0.18 - s.grid.spacing);
  EXPECT_LE(largest, 0.18 + s.grid.spacing);
  const DrapeReading flat = measureDrape(s, cusickSupportRadius(scene), cusickSpecimenRadius(scene));
  EXPECT_NEAR(flat.flatArea, Pi * 0.18 * 0.18, 2 * Pi * 0.18 * s.grid.spacing);
  EXPECT_NEAR(flat.supportArea, Pi * 0.09 * 0.09, 1e-12);
  EXPECT_NEAR(flat.coefficient, 1.0, 0.01);

  // The drape scene's obstacle is the support disc.
  scene.cusickSupportDiameter = 0.2;
  EXPECT_DOUBLE_EQ(drapeObstacleRadius(scene), 0.1);
}

TEST(Drape, CusickSupportMustBeSmallerThanTheSpecimen)
{
  SceneParameters scene = cusickScene(21);
  scene.cusickSupportDiameter = 0.3;
  try
  {
    validate(scene);
    FAIL() << "a support as large as the specimen was accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("CusickSupportDiameter"), std::string::npos) << e.what();
  }
  scene.cusickSupportDiameter = 0.18;
  scene.cusickSpecimenDiameter = -0.3;
  EXPECT_THROW(validate(scene), std::invalid_argument);
}

TEST(Drape, CusickTestReadsTheDrapeOnceItHasStoppedMoving)
{
  const SceneParameters scene = cusickScene(21);
  ModelParameters model;
  applyMaterial(materialPreset(MaterialPreset::Wool), model);
  StepControl control;
  control.integrator = Integrator::ImplicitEulerNewton;
  control.maxStep = 0.04;
  // The tolerance the stricter criterion below needs (runCusickTest lowers
  // it to a tenth of the settling speed's move over a step, not below 1e-5):
  // with it, both runs take the same path. At the looser one's own tolerance
  // the path differs (the hysteresis keeps the solve's inexactness): DC 0.528
  // against 0.513 in air.
  control.newtonTolerance = 1e-5;
  CusickSettling settling;
  settling.maxTime = 6.0;
  const CusickResult settled = runCusickTest(scene, model, control, settling);
  ASSERT_TRUE(settled.settled);
  EXPECT_LT(settled.settledTime, settling.maxTime);
  EXPECT_LT(settled.rmsSpeed, settling.rmsSpeed);
  EXPECT_LT(settled.lastChange, settling.dcChange);
  EXPECT_GT(settled.reading.coefficient, 0.2);
  EXPECT_LT(settled.reading.coefficient, 0.9);

  // The same path read against a ten times stricter criterion settles later
  // at nearly the same DC: "settled" is the drape's end, not a pause.
  CusickSettling strict = settling;
  strict.dcChange = 0.1 * settling.dcChange;
  strict.rmsSpeed = 0.1 * settling.rmsSpeed;
  const CusickResult later = runCusickTest(scene, model, control, strict);
  ASSERT_TRUE(later.settled);
  EXPECT_GT(later.settledTime, settled.settledTime);
  EXPECT_NEAR(later.reading.coefficient, settled.reading.coefficient, 0.005);

  // An unreachable criterion gives up at maxTime and says so, with the speed
  // of the drape at that time: ten sums of 0.1 s fall 1e-16 s short of 1 s,
  // and a step across that gap would have read velocities of pure round-off
  // (5e9 m/s was seen).
  CusickSettling never = settling;
  never.rmsSpeed = 1e-12;
  never.maxTime = 1.0;
  const CusickResult unsettled = runCusickTest(scene, model, control, never);
  EXPECT_FALSE(unsettled.settled);
  EXPECT_EQ(unsettled.settledTime, 1.0);
  EXPECT_LT(unsettled.rmsSpeed, 0.1); // m/s

  SceneParameters hanging;
  hanging.kind = SceneKind::Hanging;
  EXPECT_THROW(runCusickTest(hanging, model, control, settling), std::invalid_argument);
}

TEST(Drape, CutSpecimenForcesAreMinusTheGradientOfItsEnergy)
{
  // Every term (stretch, bending with the cells' twist, shear) stops at the
  // cut: the forces are still the gradient of the energy of what is present,
  // and sum to zero.
  ModelParameters model;
  model.gravity = Vec3{};
  model.stretchDamping = 0.0;
  model.c0 = 0.05;
  model.bendingRigidityWeft = 2e-6;
  model.bendingRigidityWarp = 5e-6;
  model.biasBendingRatio = 1.0;
  model.shearRigidity = 0.05;
  ClothState s = makeDrapeSheet(cusickScene(9), model);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> d(-0.1 * s.grid.spacing, 0.1 * s.grid.spacing);
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    s.x[p] += d(rng);
    s.y[p] += d(rng);
    s.z[p] += d(rng);
  }
  ForceField f;
  computeForces(s, model, 0.0, f);
  auto energyAt = [&](std::size_t p, int axis, double delta) {
    return fixtures::internalEnergyMoved(s, model, p, axis, delta);
  };
  double largest = 0.0;
  Vec3 net;
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    largest = std::max({ largest, std::abs(f.fx[p]), std::abs(f.fy[p]), std::abs(f.fz[p]) });
    net += Vec3{ f.fx[p], f.fy[p], f.fz[p] };
  }
  ASSERT_GT(largest, 1e-4);
  EXPECT_LT(norm(net), 1e-12 * largest * s.size());
  const double h = 1e-7 * s.grid.spacing;
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    const double force[3] = { f.fx[p], f.fy[p], f.fz[p] };
    for (int axis = 0; axis < 3; ++axis)
    {
      const double gradient = (energyAt(p, axis, h) - energyAt(p, axis, -h)) / (2 * h);
      EXPECT_NEAR(force[axis], -gradient, 1e-5 * largest) << "particle " << p << " axis " << axis;
      if (!s.isPresent(p))
      {
        EXPECT_EQ(force[axis], 0.0);
      }
    }
  }
}

TEST(Drape, CusickTestCottonDrapesLessThanWoolWithNodes)
{
  // 25 x 25 particles over the 30 cm specimen, the semi-implicit step, 1.5 s.
  StepControl control;
  control.integrator = Integrator::SemiImplicitEuler;
  control.maxStep = 0.01;
  DrapeReading readings[2];
  const MaterialPreset fabrics[2] = { MaterialPreset::Cotton, MaterialPreset::Wool };
  for (int k = 0; k < 2; ++k)
  {
    ModelParameters model;
    applyMaterial(materialPreset(fabrics[k]), model);
    Simulation sim(cusickScene(25), model, control);
    sim.advanceTo(1.5);
    readings[k] = measureDrape(sim.state(), CusickSupportRadius, CusickSpecimenRadius);
    EXPECT_GT(readings[k].coefficient, 0.0);
    EXPECT_LT(readings[k].coefficient, 1.0);
    EXPECT_GE(readings[k].nodes, 3) << materialPresetName(fabrics[k]);
    EXPECT_LE(readings[k].nodes, 15) << materialPresetName(fabrics[k]);
    // Nothing goes through the support disc.
    const std::vector<double> d = obstacleDistances(sim.state(), sim.obstacles());
    for (std::size_t p = 0; p < d.size(); ++p)
    {
      if (sim.state().isPresent(p) && !sim.state().pinned[p])
      {
        EXPECT_GE(d[p], 0.9 * model.contact.thickness);
      }
    }
  }
  // Cotton (B 0.2 gf cm^2/cm, G 1.5 gf/cm/deg, 12 mg/cm^2) is stiffer and
  // lighter than wool (B 0.08-0.10, G 0.6, 22 mg/cm^2): it drapes less.
  EXPECT_GT(readings[0].coefficient, readings[1].coefficient + 0.1)
    << "cotton " << readings[0].coefficient << ", wool " << readings[1].coefficient;
}
