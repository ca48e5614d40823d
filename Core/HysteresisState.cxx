// Hysteresis state update (sections 3.3, 4.2): bending hinges and shear quadrants.
#include "HysteresisState.h"

#include "BendingHysteresis.h"
#include "ShearHysteresis.h"

namespace cloth
{

void advanceHysteresis(ClothState& s, const ModelParameters& model, bool start)
{
  const ClothGrid& g = s.grid;
  const bool weft = model.bendingHysteresisWeft > 0.0;
  const bool warp = model.bendingHysteresisWarp > 0.0;
  const bool shear = model.shearHysteresis > 0.0;
  if (!weft && !warp && !shear)
  {
    return;
  }
  const std::size_t n = g.size();
  if (shear && s.quadrantBranch.size() != 4 * n)
  {
    s.quadrantBranch.assign(4 * n, 0.0);
    s.quadrantAngleSeen.assign(4 * n, 0.0);
  }
  if ((weft || warp) && s.weftBranch.size() != n)
  {
    s.weftBranch.assign(n, 0.0);
    s.warpBranch.assign(n, 0.0);
    s.weftCurvatureSeen.assign(n, 0.0);
    s.warpCurvatureSeen.assign(n, 0.0);
  }
  const double kt = model.bendingHysteresisTransition;
  const double phit = model.shearHysteresisTransition;
  const std::size_t row = static_cast<std::size_t>(g.nx);
  auto position = [&](std::size_t q) { return Vec3{ s.x[q], s.y[q], s.z[q] }; };

#pragma omp parallel for schedule(static)
  for (int i = 0; i < g.ny; ++i)
  {
    for (int j = 0; j < g.nx; ++j)
    {
      const std::size_t p = g.index(i, j);
      if (shear)
      {
        const auto arms = quadrantArms(g, i, j);
        for (int k = 0; k < 4; ++k)
        {
          if (arms[k].present)
          {
            const double phi =
              shearAngle(armPair(position(arms[k].first), position(p), position(arms[k].second))).phi;
            double& branch = s.quadrantBranch[4 * p + k];
            double& seen = s.quadrantAngleSeen[4 * p + k];
            branch = start ? 0.0 : advanceBranch(branch, phi - seen, phit);
            seen = phi;
          }
        }
      }
      const bool weftHinge = weft && j > 0 && j + 1 < g.nx;
      const bool warpHinge = warp && i > 0 && i + 1 < g.ny;
      if (!weftHinge && !warpHinge)
      {
        continue;
      }
      const Vec3 normal = gridNormal(s, i, j);
      auto update = [&](std::size_t a, std::size_t b, double& branch, double& seen) {
        const double k = signedCurvature(armPair(position(a), position(p), position(b)), normal, g.spacing);
        branch = start ? 0.0 : advanceBranch(branch, k - seen, kt);
        seen = k;
      };
      if (weftHinge)
      {
        update(p - 1, p + 1, s.weftBranch[p], s.weftCurvatureSeen[p]);
      }
      if (warpHinge)
      {
        update(p - row, p + row, s.warpBranch[p], s.warpCurvatureSeen[p]);
      }
    }
  }
}

} // namespace cloth
