// Shear hysteresis (sections 3.3, 4.2; KES 2HG): a virtual KES shear test - the
// weave sheared kinematically through 0 -> +8 -> -8 -> 0 degrees, the shear force
// per length read from the assembled forces by virtual work - gives back each
// shipped material's G and 2HG, and the loop dissipates.
#include "ForceAssembly.h"
#include "KesUnits.h"
#include "Material.h"
#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace cloth;

namespace
{
constexpr double Sigma = 0.005; // m

/// Leans the warp yarns of the sheet by phi (rad), keeping every length.
void shear(ClothState& s, double phi)
{
  for (int i = 0; i < s.grid.ny; ++i)
  {
    for (int j = 0; j < s.grid.nx; ++j)
    {
      const std::size_t p = s.grid.index(i, j);
      s.x[p] = j * Sigma + i * Sigma * std::sin(phi);
      s.y[p] = 0.0;
      s.z[p] = i * Sigma * std::cos(phi);
    }
  }
}

/// The KES shear cycle on the sheet (force per length against shear angle).
std::vector<fixtures::LoopPoint> kesShearLoop(const ModelParameters& model)
{
  const int nx = 6, ny = 5;
  return fixtures::virtualWorkLoop(fixtures::perturbedSheet(nx, ny, Sigma, 0.0, 1), model, shear,
    fixtures::kesCycle(8.0 * kes::degree, 0.05 * kes::degree), (nx - 1) * Sigma * (ny - 1) * Sigma, 1e-6);
}

double forceAt(const std::vector<fixtures::LoopPoint>& loop, double angle, bool loading)
{
  return fixtures::loopValueAt(loop, angle, loading, 0.05 * kes::degree);
}
} // namespace

TEST(ShearHysteresis, VirtualKesShearTestGivesBackGAnd2HGForEachMaterial)
{
  for (const char* file : { "cotton.kes", "wool.kes", "wool-polyester.kes" })
  {
    const Material material = readMaterialFile(std::string(CLOTH_DATA_DIR) + "/materials/" + file);
    ModelParameters model = fixtures::internalOnly(100.0);
    applyMaterial(material, model);
    model.bendingRigidityWarp = model.bendingRigidityWeft = 0.0; // the weave stays flat
    model.bendingHysteresisWarp = model.bendingHysteresisWeft = 0.0;
    model.shearHysteresisTransition = 0.05 * kes::degree;
    const std::vector<fixtures::LoopPoint> loop = kesShearLoop(model);

    // KES reading: G is the slope between 0.5 and 5 degrees, 2HG the width at 0.5.
    const double a1 = 0.5 * kes::degree, a2 = 5.0 * kes::degree;
    const double slope = (forceAt(loop, a2, true) - forceAt(loop, a1, true)) / (a2 - a1);
    const double width = forceAt(loop, a1, true) - forceAt(loop, a1, false);
    const double g = 0.5 * (material.shearRigidityWarp + material.shearRigidityWeft);
    EXPECT_NEAR(slope, g, 0.05 * g) << file;
    EXPECT_NEAR(width, material.shearHysteresis, 0.05 * material.shearHysteresis) << file;

    EXPECT_GT(fixtures::loopWork(loop), 0.5 * width * 2.0 * 8.0 * kes::degree) << file;
  }
}

TEST(ShearHysteresis, OpeningAndClosingQuadrantsLoadOppositely)
{
  // Sheared one way, the east-north quadrant closes (its branch goes to +1) and
  // the north-west one opens (to -1).
  ModelParameters model = fixtures::internalOnly(100.0);
  model.shearHysteresis = 1.0;
  ClothState s = fixtures::perturbedSheet(4, 4, Sigma, 0.0, 1);
  ForceField f;
  shear(s, 0.0);
  advanceHysteresisAndComputeForces(s, model, 0.0, f, true);
  shear(s, 2.0 * kes::degree);
  advanceHysteresisAndComputeForces(s, model, 0.0, f, false);
  const std::size_t p = s.grid.index(1, 1);
  EXPECT_GT(s.quadrantBranch[4 * p + 0], 0.99);
  EXPECT_LT(s.quadrantBranch[4 * p + 1], -0.99);
  EXPECT_GT(s.quadrantBranch[4 * p + 2], 0.99);
  EXPECT_LT(s.quadrantBranch[4 * p + 3], -0.99);
}
