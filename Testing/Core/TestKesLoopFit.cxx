// Fitting the two-line hysteresis model (section 4.2) to a KES loop CSV: exact
// data gives B and 2HB back, noisy data within its noise, and malformed files are
// refused with their name and line.
#include "KesLoopFit.h"
#include "KesUnits.h"

#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>

using namespace cloth;

TEST(KesLoopFit, ShippedCottonLoopGivesThePapersLines)
{
  const KesLoopFit fit = fitKesLoop(std::string(CLOTH_DATA_DIR) + "/materials/cotton-bending-loop.csv");
  EXPECT_TRUE(fit.bending);
  EXPECT_NEAR(fit.rigidity, kes::bendingRigidity(0.2), 1e-9 * kes::bendingRigidity(0.2));
  EXPECT_NEAR(fit.width, kes::bendingMoment(0.2), 1e-9 * kes::bendingMoment(0.2));
  EXPECT_LT(fit.rmsError, 1e-12);
  EXPECT_GT(fit.points, 30);
}

TEST(KesLoopFit, NoisyShearLoopWithinItsNoise)
{
  // G = 1.2 gf/cm/deg, 2HG = 1.6 gf/cm, +-0.05 gf/cm of noise.
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::ostringstream csv;
  csv << "angle [deg], force [gf/cm], branch\n";
  for (double a = 0.5; a <= 8.0; a += 0.5)
    csv << a << ", " << 1.2 * a + 0.8 + noise(rng) << ", loading\n";
  for (double a = 7.5; a >= -8.0; a -= 0.5)
    csv << a << ", " << 1.2 * a - 0.8 + noise(rng) << ", unloading\n";
  const KesLoopFit fit = fitKesLoop(fixtures::writeTempFile("shear.csv", csv.str()));
  EXPECT_FALSE(fit.bending);
  EXPECT_NEAR(fit.rigidity, kes::shearRigidity(1.2), 0.02 * kes::shearRigidity(1.2));
  EXPECT_NEAR(fit.width, kes::forcePerLength(1.6), 0.05 * kes::forcePerLength(1.6));
  EXPECT_NEAR(fit.rmsError, kes::forcePerLength(0.05), 0.3 * kes::forcePerLength(0.05));
}

TEST(KesLoopFit, BadFilesNameTheFileAndLine)
{
  const std::string header = "curvature [1/cm], moment [gf*cm/cm], branch\n";
  const std::string good = header + "0.5, 0.2, loading\n1.0, 0.3, loading\n0.5, 0.0, unloading\n";
  const struct
  {
    const char* name;
    std::string text;
    const char* expected;
  } cases[] = {
    { "empty.csv", "", ": the KES loop file is empty" },
    { "noheader.csv", "0.5, 0.2, loading\n", ":1: expected the header" },
    { "quantities.csv", "length [cm], weight [g], branch\n", ":1: unknown quantities 'length' and 'weight'" },
    { "unit.csv", "curvature [1/in], moment [gf*cm/cm], branch\n", ":1: unknown unit '1/in' for curvature" },
    { "columns.csv", header + "0.5, 0.2\n", ":2: expected 3 columns" },
    { "number.csv", header + "0.5, lots, loading\n", ":2: moment 'lots' is not a finite number" },
    { "branch.csv", header + "0.5, 0.2, up\n", ":2: branch must be 'loading' or 'unloading'" },
    { "monotone.csv", header + "0.5, 0.2, loading\n0.4, 0.2, loading\n", ":3: not monotone" },
    { "onebranch.csv", header + "0.5, 0.2, loading\n1.0, 0.3, loading\n1.5, 0.4, loading\n",
      ": a loop needs at least 3 points with both loading and unloading rows" },
    // Finite cells whose squares overflow in the fit.
    { "huge.csv", header + "0.5, 1e308, loading\n1.0, -1e308, loading\n0.5, 1e308, unloading\n",
      ": the loop's numbers are too large to fit" },
  };
  for (const auto& c : cases)
  {
    const std::string path = fixtures::writeTempFile(c.name, c.text);
    try
    {
      fitKesLoop(path);
      ADD_FAILURE() << c.name << " was accepted";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(path + c.expected), std::string::npos) << c.name << ": " << e.what();
    }
  }
  EXPECT_NO_THROW(fitKesLoop(fixtures::writeTempFile("good.csv", good)));
  // As ParaView's CSV writer quotes a table's header and string cells.
  const KesLoopFit quoted = fitKesLoop(fixtures::writeTempFile("quoted.csv",
    "\"curvature [1/cm]\",\"moment [gf*cm/cm]\",\"branch\"\n0.5,0.2,\"loading\"\n1.0,0.3,\"loading\"\n"
    "0.5,0.0,\"unloading\"\n"));
  EXPECT_EQ(quoted.points, 3);
  EXPECT_NEAR(quoted.rigidity, fitKesLoop(fixtures::writeTempFile("good.csv", good)).rigidity, 1e-15);
}
