// Bending hysteresis state update (sections 3.3, 4.2) and the sheet normal it
// needs.
#include "BendingHysteresis.h"

#include "AirResistance.h"

namespace cloth
{

Vec3 gridNormal(const ClothState& s, int i, int j)
{
  const ClothGrid& g = s.grid;
  const std::size_t p = g.index(i, j);
  const Vec3 c{ s.x[p], s.y[p], s.z[p] };
  auto towards = [&](std::size_t q) {
    const Vec3 d = Vec3{ s.x[q], s.y[q], s.z[q] } - c;
    return (1.0 / norm(d)) * d;
  };
  const std::size_t row = static_cast<std::size_t>(g.nx);
  Vec3 e, w, n, so;
  const bool hasE = j + 1 < g.nx, hasW = j > 0, hasN = i + 1 < g.ny, hasS = i > 0;
  if (hasE)
  {
    e = towards(p + 1);
  }
  if (hasW)
  {
    w = towards(p - 1);
  }
  if (hasN)
  {
    n = towards(p + row);
  }
  if (hasS)
  {
    so = towards(p - row);
  }
  return surfaceNormal(hasE ? &e : nullptr, hasW ? &w : nullptr, hasN ? &n : nullptr, hasS ? &so : nullptr);
}

void advanceHysteresis(ClothState& s, const ModelParameters& model, bool start)
{
  const ClothGrid& g = s.grid;
  const bool weft = model.bendingHysteresisWeft > 0.0;
  const bool warp = model.bendingHysteresisWarp > 0.0;
  if (!weft && !warp)
  {
    return;
  }
  const std::size_t n = g.size();
  if (s.weftBranch.size() != n)
  {
    s.weftBranch.assign(n, 0.0);
    s.warpBranch.assign(n, 0.0);
    s.weftCurvatureSeen.assign(n, 0.0);
    s.warpCurvatureSeen.assign(n, 0.0);
  }
  const double kt = model.bendingHysteresisTransition;
  const std::size_t row = static_cast<std::size_t>(g.nx);
  auto position = [&](std::size_t q) { return Vec3{ s.x[q], s.y[q], s.z[q] }; };

#pragma omp parallel for schedule(static)
  for (int i = 0; i < g.ny; ++i)
  {
    for (int j = 0; j < g.nx; ++j)
    {
      const std::size_t p = g.index(i, j);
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
