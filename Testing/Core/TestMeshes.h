// Obstacle meshes with known geometry for the Core tests and the benchmarks.
#pragma once

#include "TriangleMeshObstacle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace cloth
{
namespace fixtures
{

/// An icosphere of `radius` (m) at `centre`, subdivided `levels` times: a
/// closed mesh.
inline TriangleMeshObstacle icosphere(const Vec3& centre, double radius, int levels)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t }, { 0, 1, t },
    { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  std::vector<std::array<int, 3>> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 },
    { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 },
    { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = middle.find(key);
      if (found != middle.end())
      {
        return found->second;
      }
      v.push_back(0.5 * (v[a] + v[b]));
      return middle[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& tri : f)
    {
      const int a = mid(tri[0], tri[1]), b = mid(tri[1], tri[2]), c = mid(tri[2], tri[0]);
      finer.push_back({ tri[0], a, c });
      finer.push_back({ tri[1], b, a });
      finer.push_back({ tri[2], c, b });
      finer.push_back({ a, b, c });
    }
    f = finer;
  }
  for (Vec3& p : v)
  {
    p = centre + (radius / norm(p)) * p;
  }
  return TriangleMeshObstacle(v, f);
}

} // namespace fixtures
} // namespace cloth
