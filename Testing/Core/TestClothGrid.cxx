// Particle grid and masses of section 3.4.
#include "ClothGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>

using namespace cloth;

TEST(ClothGrid, MassesSumToArealDensityTimesArea)
{
  for (auto [nx, ny] : { std::pair{ 2, 2 }, std::pair{ 3, 7 }, std::pair{ 65, 65 }, std::pair{ 40, 9 } })
  {
    const ClothGrid g{ nx, ny, 0.013 };
    const double w = 0.185; // kg/m^2
    const std::vector<double> m = particleMasses(g, w);
    const double total = std::accumulate(m.begin(), m.end(), 0.0);
    EXPECT_NEAR(total, w * (nx - 1) * 0.013 * (ny - 1) * 0.013, 1e-14) << nx << " x " << ny;
  }
}

TEST(ClothGrid, InnerEdgeAndCornerAreas)
{
  const ClothGrid g{ 5, 4, 0.02 };
  const double w = 0.3;
  const std::vector<double> m = particleMasses(g, w);
  const double inner = w * 0.02 * 0.02;
  EXPECT_DOUBLE_EQ(m[g.index(1, 2)], inner);
  EXPECT_DOUBLE_EQ(m[g.index(0, 2)], inner / 2);     // bottom edge
  EXPECT_DOUBLE_EQ(m[g.index(2, 4)], inner / 2);     // east edge
  EXPECT_DOUBLE_EQ(m[g.index(3, 0)], inner / 4);     // corner
  EXPECT_DOUBLE_EQ(m[g.index(0, 4)], inner / 4);     // corner
}

TEST(ClothGrid, RejectsDegenerateGrids)
{
  EXPECT_THROW(validateGrid(ClothGrid{ 1, 1, 0.01 }), std::invalid_argument);
  EXPECT_THROW(validateGrid(ClothGrid{ 1, 10, 0.01 }), std::invalid_argument);
  EXPECT_THROW(validateGrid(ClothGrid{ 10, 0, 0.01 }), std::invalid_argument);
  EXPECT_THROW(validateGrid(ClothGrid{ 10, 10, 0.0 }), std::invalid_argument);
  EXPECT_THROW(validateGrid(ClothGrid{ 10, 10, -0.01 }), std::invalid_argument);
  EXPECT_THROW(validateGrid(ClothGrid{ 10, 10, std::nan("") }), std::invalid_argument);
  // Finite, but the sheet's area is not (the double tray's boxes were sized from it).
  EXPECT_THROW(validateGrid(ClothGrid{ 9, 3, 1e308 }), std::invalid_argument);
  // Positive, but its square (the masses) underflows to 0.
  EXPECT_THROW(validateGrid(ClothGrid{ 2, 6, 4.9e-324 }), std::invalid_argument);
  EXPECT_NO_THROW(validateGrid(ClothGrid{ 2, 2, 0.01 }));
}

TEST(ClothGrid, RefusesGridsBeyondTheMemoryBudget)
{
  const MemoryBudget oneGigabyte{ 1000000000ULL, "a test budget" };
  // 1e9 / 8192 = 122070 particles fit: 349 x 349 does, 350 x 350 does not.
  EXPECT_NO_THROW(validateGrid(ClothGrid{ 349, 349, 0.01 }, oneGigabyte));
  try
  {
    validateGrid(ClothGrid{ 3000, 3000, 0.01 }, oneGigabyte);
    FAIL() << "a 3000 x 3000 grid fits a 1 GB budget";
  }
  catch (const std::invalid_argument& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("3000 x 3000"), std::string::npos) << what;
    EXPECT_NE(what.find("73.7 GB"), std::string::npos) << what;
    EXPECT_NE(what.find("a test budget"), std::string::npos) << what;
    EXPECT_NE(what.find("e.g. 349 x 349"), std::string::npos) << what;
  }
  // The largest int resolution overflows no count on the way to the refusal.
  EXPECT_THROW(validateGrid(ClothGrid{ 2147483647, 2147483647, 0.01 }, oneGigabyte), std::invalid_argument);
  // This machine cannot hold 100000 x 100000 (1e10 particles, 82 TB).
  EXPECT_THROW(validateGrid(ClothGrid{ 100000, 100000, 0.01 }), std::invalid_argument);
}
