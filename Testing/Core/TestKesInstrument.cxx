// The virtual KES bending and shear tests (sections 3.3, 4.2; the scenes of the
// same name): the imposed cycle gives back each shipped material's B and 2HB in
// both directions and G and 2HG, by the standard's reading of the simulated
// loop; the loop dissipates, rests off flat when unloaded, closes without a
// width, does not depend on how the cycle is cut into requests, and survives
// the trip through the loop CSV.
#include "KesInstrument.h"
#include "KesLoopFit.h"
#include "KesUnits.h"
#include "Material.h"
#include "Stepper.h"
#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace cloth;

namespace
{
Material shipped(const char* file)
{
  return readMaterialFile(std::string(CLOTH_DATA_DIR) + "/materials/" + file);
}

ModelParameters modelOf(const Material& material)
{
  ModelParameters model;
  applyMaterial(material, model);
  return model;
}

std::vector<KesLoopPoint> fullCycle(KesTestKind kind, const ModelParameters& model, int nx = 9, int ny = 5)
{
  KesInstrument test(kind, nx, ny, model);
  test.advanceTo(1.0);
  return test.loop();
}

/// Work done on the specimen over the loop (trapezoid rule), J/m^2: > 0 is
/// dissipated.
double loopWork(const std::vector<KesLoopPoint>& loop)
{
  double work = 0.0;
  for (std::size_t n = 1; n < loop.size(); ++n)
  {
    work += 0.5 * (loop[n].response + loop[n - 1].response) * (loop[n].deformation - loop[n - 1].deformation);
  }
  return work;
}
} // namespace

TEST(KesInstrument, BendingGivesBackBAnd2HBOfBothDirectionsForEachMaterial)
{
  for (const char* file : { "cotton.kes", "wool.kes", "wool-polyester.kes" })
  {
    const Material material = shipped(file);
    const ModelParameters model = modelOf(material); // shear on too: pure bending does not shear
    const KesReading weft = readKesLoop(fullCycle(KesTestKind::BendingWeft, model), KesTestKind::BendingWeft);
    const KesReading warp = readKesLoop(fullCycle(KesTestKind::BendingWarp, model), KesTestKind::BendingWarp);
    EXPECT_NEAR(weft.rigidity, material.bendingRigidityWeft, 0.05 * material.bendingRigidityWeft) << file;
    EXPECT_NEAR(weft.width, material.bendingHysteresisWeft, 0.05 * material.bendingHysteresisWeft) << file;
    EXPECT_NEAR(warp.rigidity, material.bendingRigidityWarp, 0.05 * material.bendingRigidityWarp) << file;
    EXPECT_NEAR(warp.width, material.bendingHysteresisWarp, 0.05 * material.bendingHysteresisWarp) << file;
    EXPECT_TRUE(std::isnan(weft.width5));
  }
}

TEST(KesInstrument, ShearGivesBackGAnd2HGForEachMaterial)
{
  for (const char* file : { "cotton.kes", "wool.kes", "wool-polyester.kes" })
  {
    const Material material = shipped(file);
    const ModelParameters model = modelOf(material); // bending on too: pure shear does not bend
    const KesReading r = readKesLoop(fullCycle(KesTestKind::Shear, model), KesTestKind::Shear);
    const double g = 0.5 * (material.shearRigidityWarp + material.shearRigidityWeft);
    EXPECT_NEAR(r.rigidity, g, 0.05 * g) << file;
    EXPECT_NEAR(r.width, material.shearHysteresis, 0.05 * material.shearHysteresis) << file;
    // The model has one shear width: at 5 degrees the loop is as wide as at 0.5.
    EXPECT_NEAR(r.width5, r.width, 0.01 * r.width) << file;
  }
}

TEST(KesInstrument, TheLoopDissipatesAndRestsOffFlat)
{
  const Material cotton = shipped("cotton.kes");
  const std::vector<KesLoopPoint> loop = fullCycle(KesTestKind::BendingWeft, modelOf(cotton));
  // A parallelogram of width 2HB over +-Kmax, 2HB x 2 Kmax, less what the
  // branch transitions cut off: 2HB Kt at each of the two reversals and HB Kt
  // at the start (the branch starts at 0), Kt the transition curvature.
  const ModelParameters model = modelOf(cotton);
  const double expected = cotton.bendingHysteresisWeft *
    (2.0 * KesInstrument::maxDeformation(KesTestKind::BendingWeft) - 2.5 * model.bendingHysteresisTransition);
  EXPECT_NEAR(loopWork(loop), expected, 0.01 * expected);
  // Unloading from +2.5 /cm, the moment vanishes off flat, at K = (2HB/2) / B
  // (the deformed equilibrium of Figure 14).
  const double rest = 0.5 * cotton.bendingHysteresisWeft / cotton.bendingRigidityWeft;
  bool crossed = false;
  for (std::size_t n = 1; n < loop.size(); ++n)
  {
    if (!loop[n].loading && loop[n - 1].response > 0.0 && loop[n].response <= 0.0)
    {
      EXPECT_NEAR(loop[n].deformation, rest, kes::curvature(0.05));
      crossed = true;
      break;
    }
  }
  EXPECT_TRUE(crossed);

  // Without a width the loop closes and the moment is B K.
  ModelParameters elastic = modelOf(cotton);
  elastic.bendingHysteresisWeft = 0.0;
  const std::vector<KesLoopPoint> line = fullCycle(KesTestKind::BendingWeft, elastic);
  EXPECT_NEAR(loopWork(line), 0.0, 1e-6 * expected);
  const KesReading r = readKesLoop(line, KesTestKind::BendingWeft);
  EXPECT_NEAR(r.width, 0.0, 1e-9);
  EXPECT_NEAR(r.rigidity, cotton.bendingRigidityWeft, 1e-6 * cotton.bendingRigidityWeft);
}

TEST(KesInstrument, RequestsInPiecesGiveTheSameLoop)
{
  const ModelParameters model = modelOf(shipped("wool.kes"));
  KesInstrument whole(KesTestKind::Shear, 6, 5, model);
  whole.advanceTo(1.0);
  KesInstrument pieces(KesTestKind::Shear, 6, 5, model);
  for (double f : { 0.013, 0.2, 0.25, 0.31, 0.5, 0.74, 0.9, 1.0 })
  {
    pieces.advanceTo(f);
    EXPECT_NEAR(pieces.state().x[pieces.state().grid.index(4, 0)] - pieces.state().x[pieces.state().grid.index(0, 0)],
      0.05 * std::sin(pieces.deformationAt(f)), 1e-12)
      << "the clamps are where the cycle says at " << f;
  }
  const KesReading a = readKesLoop(whole.loop(), KesTestKind::Shear);
  const KesReading b = readKesLoop(pieces.loop(), KesTestKind::Shear);
  EXPECT_NEAR(a.rigidity, b.rigidity, 1e-9 * a.rigidity);
  EXPECT_NEAR(a.width, b.width, 1e-6 * a.width);
  EXPECT_THROW(pieces.advanceTo(0.5), std::invalid_argument); // backwards
}

TEST(KesInstrument, TheLoopAsCsvFitsBackToTheMaterial)
{
  // The table a user saves from ParaView (or clothsim writes) is a KES loop CSV:
  // fitting it gives the material back (the fit's straight lines ignore the
  // branch transitions, so within 5 %, not exactly).
  const Material wool = shipped("wool.kes");
  const std::vector<KesLoopPoint> loop = fullCycle(KesTestKind::BendingWarp, modelOf(wool));
  const std::string path = (std::filesystem::temp_directory_path() / "cloth-virtual-kes-loop.csv").string();
  {
    std::ofstream out(path);
    writeKesLoop(out, loop, true, "virtual KES bending test\nwool, warp");
  }
  const KesLoopFit fit = fitKesLoop(path);
  EXPECT_TRUE(fit.bending);
  EXPECT_EQ(fit.points, static_cast<int>(loop.size()));
  EXPECT_NEAR(fit.rigidity, wool.bendingRigidityWarp, 0.05 * wool.bendingRigidityWarp);
  EXPECT_NEAR(fit.width, wool.bendingHysteresisWarp, 0.05 * wool.bendingHysteresisWarp);
  std::filesystem::remove(path);
}

TEST(KesInstrument, BadSpecimensNameTheResolution)
{
  const ModelParameters model;
  try
  {
    KesInstrument(KesTestKind::BendingWeft, 2, 5, model);
    ADD_FAILURE() << "a 2-particle bent yarn was accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("Resolution: the KES bending specimen needs at least 3 particles along the weft"),
      std::string::npos)
      << e.what();
  }
  EXPECT_THROW(KesInstrument(KesTestKind::BendingWarp, 5, 2, model), std::invalid_argument);
  EXPECT_NO_THROW(KesInstrument(KesTestKind::Shear, 2, 2, model));
  ModelParameters bad;
  bad.bendingRigidityWeft = -1.0;
  EXPECT_THROW(KesInstrument(KesTestKind::Shear, 4, 4, bad), std::invalid_argument);
}

TEST(KesInstrument, ForcesTooLargeForADoubleAreAnErrorNotANaNInTheLoop)
{
  // Valid (finite, >= 0), but the twist rigidity overflows the forces (already
  // at the flat start: 0 times infinity).
  ModelParameters model = fixtures::cotton();
  model.biasBendingRatio = 1e308;
  try
  {
    KesInstrument test(KesTestKind::Shear, 4, 3, model);
    test.advanceTo(0.1);
    ADD_FAILURE() << "a loop with forces that are not finite was recorded";
  }
  catch (const SimulationError& e)
  {
    EXPECT_NE(std::string(e.what()).find("BiasBendingRatio"), std::string::npos) << e.what();
  }
}
