// KES units (the paper's scale factors derived, not copied) and material files:
// the shipped fabrics load and order as the paper describes them, and every kind
// of malformed file is refused with its name and line.
#include "KesUnits.h"
#include "Material.h"
#include "MaterialPresets.h"

#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

using namespace cloth;

TEST(KesUnits, ThePapersScaleFactorsFollowFromItsGramForce)
{
  EXPECT_DOUBLE_EQ(kes::paperBendingScale, 0.0097880);       // eq. 16
  EXPECT_NEAR(kes::paperShearScale, 0.0019576, 1e-15);       // eq. 17
  EXPECT_NEAR(kes::paperGramForce / kes::gramForce, 0.9981, 1e-4); // 0.19 % below standard
}

TEST(KesUnits, ConversionsToSI)
{
  EXPECT_NEAR(kes::bendingRigidity(1.0), 9.80665e-5, 1e-17);  // gf cm^2/cm -> N m
  EXPECT_NEAR(kes::bendingMoment(1.0), 9.80665e-3, 1e-15);    // gf cm/cm -> N
  EXPECT_NEAR(kes::shearRigidity(1.0), 0.980665 * 180.0 / cloth::Pi, 1e-12); // -> N/m/rad
  EXPECT_NEAR(kes::forcePerLength(1.0), 0.980665, 1e-15);     // gf/cm -> N/m
  EXPECT_NEAR(kes::arealWeight(1.0), 0.01, 1e-15);            // mg/cm^2 -> kg/m^2
  EXPECT_NEAR(kes::curvature(2.5), 250.0, 1e-12);             // the KES bending test's 2.5/cm
}

namespace
{
const std::string dataDir = CLOTH_DATA_DIR;

const char* const goodFile = "name = Test\n"
                             "source = a unit test\n"
                             "W = 20 mg/cm^2\n"
                             "B_warp = 0.1 gf*cm^2/cm\n"
                             "B_weft = 1e-5 N*m\n"
                             "G_warp = 1 gf/cm/deg\n"
                             "G_weft = 50 N/m/rad\n";
} // namespace

TEST(Material, ShippedFabricsLoadAndOrderAsThePaperDescribesThem)
{
  const Material cotton = readMaterialFile(dataDir + "/materials/cotton.kes");
  const Material wool = readMaterialFile(dataDir + "/materials/wool.kes");
  const Material blend = readMaterialFile(dataDir + "/materials/wool-polyester.kes");
  for (const Material* m : { &cotton, &wool, &blend })
  {
    EXPECT_FALSE(m->source.empty()) << m->name;
    EXPECT_GT(m->arealDensity, 0.05) << m->name; // kg/m^2
    EXPECT_GT(m->bendingRigidityWarp, 0.0) << m->name;
    EXPECT_GT(m->shearRigidityWeft, 0.0) << m->name;
  }
  // Section 4.2: the paper's cotton loop f(x) = 0.2 x +/- 0.1.
  EXPECT_NEAR(cotton.bendingRigidityWarp, kes::bendingRigidity(0.2), 1e-15);
  EXPECT_NEAR(cotton.bendingHysteresisWarp, kes::bendingMoment(0.2), 1e-15);
  // Section 3.3: wool is the softest, with the tightest hysteresis; the blend in between.
  EXPECT_LT(wool.bendingRigidityWarp, blend.bendingRigidityWarp);
  EXPECT_LT(blend.bendingRigidityWarp, cotton.bendingRigidityWarp);
  EXPECT_LT(wool.shearRigidityWarp, blend.shearRigidityWarp);
  EXPECT_LT(blend.shearRigidityWarp, cotton.shearRigidityWarp);
  EXPECT_LT(wool.bendingHysteresisWarp, cotton.bendingHysteresisWarp);
  EXPECT_LT(wool.shearHysteresis, cotton.shearHysteresis);
}

TEST(Material, PresetsAreTheShippedFilesCompiledIn)
{
  // The build embeds the files' text: a preset and its file give the same numbers.
  const std::pair<MaterialPreset, const char*> presets[] = { { MaterialPreset::Cotton, "cotton" },
    { MaterialPreset::Wool, "wool" }, { MaterialPreset::WoolPolyester, "wool-polyester" } };
  for (const auto& [preset, file] : presets)
  {
    const Material compiled = materialPreset(preset);
    const Material read = readMaterialFile(dataDir + "/materials/" + file + ".kes");
    EXPECT_EQ(materialPresetName(preset), file);
    EXPECT_EQ(compiled.name, read.name) << file;
    EXPECT_EQ(compiled.arealDensity, read.arealDensity) << file;
    EXPECT_EQ(compiled.bendingRigidityWarp, read.bendingRigidityWarp) << file;
    EXPECT_EQ(compiled.bendingRigidityWeft, read.bendingRigidityWeft) << file;
    EXPECT_EQ(compiled.bendingHysteresisWarp, read.bendingHysteresisWarp) << file;
    EXPECT_EQ(compiled.bendingHysteresisWeft, read.bendingHysteresisWeft) << file;
    EXPECT_EQ(compiled.shearRigidityWarp, read.shearRigidityWarp) << file;
    EXPECT_EQ(compiled.shearRigidityWeft, read.shearRigidityWeft) << file;
    EXPECT_EQ(compiled.shearHysteresis, read.shearHysteresis) << file;
    EXPECT_EQ(compiled.shearHysteresis5, read.shearHysteresis5) << file;
    EXPECT_EQ(compiled.c0, read.c0) << file;
  }
  // Custom is not a material, nor is a value outside the menu.
  for (const int value : { 0, 4, -1 })
  {
    try
    {
      materialPreset(static_cast<MaterialPreset>(value));
      ADD_FAILURE() << "accepted preset " << value;
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find("Material"), std::string::npos) << e.what();
    }
  }
}

TEST(Material, UnitsConvertAndApplyToTheModel)
{
  const Material m = readMaterialFile(fixtures::writeTempFile("good.kes", goodFile));
  EXPECT_EQ(m.name, "Test");
  EXPECT_NEAR(m.arealDensity, 0.2, 1e-15);
  EXPECT_NEAR(m.bendingRigidityWarp, 9.80665e-6, 1e-18);
  EXPECT_NEAR(m.bendingRigidityWeft, 1e-5, 1e-18);
  ModelParameters model;
  const double c0 = model.c0;
  applyMaterial(m, model);
  EXPECT_EQ(model.arealDensity, m.arealDensity);
  EXPECT_EQ(model.bendingRigidityWarp, m.bendingRigidityWarp);
  EXPECT_EQ(model.bendingRigidityWeft, m.bendingRigidityWeft);
  EXPECT_NEAR(model.shearRigidity, 0.5 * (kes::shearRigidity(1.0) + 50.0), 1e-12);
  EXPECT_EQ(model.c0, c0); // not in the file: kept
}

TEST(Material, NumbersAtTheEdgesOfADoubleAreRefusedOrKeptFinite)
{
  // 1e308 gf/cm/deg is a finite number that is infinite in N/m/rad.
  std::string overflowing = goodFile;
  overflowing.replace(overflowing.find("G_warp = 1 "), 11, "G_warp = 1e308 ");
  std::istringstream in(overflowing);
  try
  {
    parseMaterial(in, "overflow.kes");
    ADD_FAILURE() << "an infinite G was accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("overflow.kes:6: G_warp must be a finite number"), std::string::npos)
      << e.what();
  }
  // 1e-321 mg/cm^2 is positive, and subnormal in kg/m^2.
  std::string tiny = goodFile;
  tiny.replace(tiny.find("W = 20 "), 7, "W = 1e-321 ");
  std::istringstream tinyIn(tiny);
  EXPECT_THROW(parseMaterial(tinyIn, "tiny.kes"), std::invalid_argument);
  // Two shear rigidities near the largest double have a finite mean.
  Material huge;
  huge.arealDensity = 0.1;
  huge.shearRigidityWarp = huge.shearRigidityWeft = 1.5e308;
  ModelParameters model;
  applyMaterial(huge, model);
  EXPECT_EQ(model.shearRigidity, 1.5e308);
}

TEST(Material, BadFilesNameTheFileAndLine)
{
  const std::string good = goodFile;
  const struct
  {
    const char* name;
    std::string text;
    const char* expected; // in the message, after the path
  } cases[] = {
    { "empty.kes", "", ": the material file is empty" },
    { "comments.kes", "# nothing but a comment\n\n", ": the material file is empty" },
    { "noequals.kes", good + "B_warp 0.1 gf*cm^2/cm\n", ":8: expected 'key = value unit'" },
    { "unknownkey.kes", good + "stiffness = 3 J\n", ":8: unknown key 'stiffness'" },
    { "unknownunit.kes", good + "2HG = 1 lbf/in\n", ":8: unit 'lbf/in' is not a unit of 2HG" },
    { "notanumber.kes", good + "2HB_warp = lots gf*cm/cm\n", ":8: 2HB_warp needs one number and one unit" },
    { "nounit.kes", good + "2HB_warp = 0.1\n", ":8: 2HB_warp needs one number and one unit" },
    { "negative.kes", good + "2HG5 = -1 gf/cm\n", ":8: 2HG5 must be a finite number >= 0" },
    { "nan.kes", good + "2HG5 = nan gf/cm\n", ":8: 2HG5" },
    { "duplicate.kes", good + "W = 21 mg/cm^2\n", ":8: W is already given on line 3" },
    { "missing.kes", "name = x\nsource = y\nW = 1 mg/cm^2\n", ": missing key '" },
    { "zeroweight.kes", "name = x\nsource = y\nW = 0 mg/cm^2\nB_warp = 1 N*m\nB_weft = 1 N*m\n"
                        "G_warp = 1 N/m/rad\nG_weft = 1 N/m/rad\n", ":3: W must be > 0" },
  };
  for (const auto& c : cases)
  {
    const std::string path = fixtures::writeTempFile(c.name, c.text);
    try
    {
      readMaterialFile(path);
      ADD_FAILURE() << c.name << " was accepted";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(path + c.expected), std::string::npos)
        << c.name << ": " << e.what();
    }
  }
  EXPECT_THROW(readMaterialFile(dataDir + "/materials/no-such-fabric.kes"), std::invalid_argument);
}
