// The obstacles' repulsion and the path check of the implicit step
// (ObstacleBarrier.h).
#include "ObstacleBarrier.h"

#include "SelfCollision.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cloth
{

BarrierResponse obstacleBarrier(const ObstacleSet& obstacles, const Vec3& position, double thickness, double c0)
{
  BarrierResponse out;
  Vec3 support;
  for (const auto& obstacle : obstacles)
  {
    if (obstacle->bounds().distanceTo(position) > thickness)
    {
      continue;
    }
    SurfacePoint sp;
    if (!obstacle->nearest(position, thickness, sp) || sp.distance >= thickness)
    {
      continue;
    }
    if (!(sp.distance > 0.0))
    {
      out.energy = std::numeric_limits<double>::infinity();
      return out;
    }
    // repulsionForce is -dR/dd (> 0, outward).
    const double push = repulsionForce(sp.distance, thickness, c0);
    const double k = repulsionStiffness(sp.distance, thickness, c0);
    const Vec3& n = sp.normal;
    out.energy += repulsionEnergy(sp.distance, thickness, c0);
    out.gradient -= push * n;
    support += push * n;
    out.stiffness[0] += k * n.x * n.x;
    out.stiffness[1] += k * n.y * n.y;
    out.stiffness[2] += k * n.z * n.z;
    out.stiffness[3] += k * n.x * n.y;
    out.stiffness[4] += k * n.x * n.z;
    out.stiffness[5] += k * n.y * n.z;
  }
  out.support = norm(support);
  return out;
}

double obstacleClearance(const ObstacleSet& obstacles, const Vec3& position, double reach)
{
  double clearance = reach;
  for (const auto& obstacle : obstacles)
  {
    SurfacePoint sp;
    if (obstacle->bounds().distanceTo(position) < clearance && obstacle->nearest(position, clearance, sp))
    {
      clearance = std::min(clearance, std::abs(sp.distance));
    }
  }
  return clearance;
}

bool obstaclePathClear(const ObstacleSet& obstacles, const Vec3& from, const Vec3& to, double margin)
{
  const Vec3 path = to - from;
  const double length = norm(path);
  double travelled = 0.0;
  for (int advance = 0; advance < 64; ++advance)
  {
    const double remaining = length - travelled;
    const Vec3 at = from + (length > 0.0 ? travelled / length : 0.0) * path;
    const double free = obstacleClearance(obstacles, at, remaining + margin);
    if (free >= remaining)
    {
      return true;
    }
    if (free <= margin)
    {
      return false;
    }
    travelled += free;
  }
  return false;
}

} // namespace cloth
