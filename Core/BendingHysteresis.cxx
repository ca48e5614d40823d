// The sheet normal at a particle, for the signed curvature of the bending
// hysteresis (sections 3.3, 4.2).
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

} // namespace cloth
