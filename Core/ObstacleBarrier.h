// Obstacle contact inside an implicit step (IncrementalPotential.h): a particle
// closer than the cloth thickness h to an obstacle surface feels the
// repulsion R of eq. 6 with the distance d to the surface for r and the
// thickness for sigma,
//   R(d) = C0 ((h - d) / d)^5   for 0 < d < h,   +infinity at d <= 0,
// the same energy the self-collision puts between particles (SelfCollision.h).
// In the step's minimisation the obstacle then carries the cloth resting on it
// (the support force -dR/dd along the outward normal), instead of the step
// moving the cloth into it and a projection moving it back, which leaves the
// segments at a support's edge strained by the difference. A straight move
// from the step's start to a trial position that crosses a surface is not a
// move the step may take (conservative advancement along the path): with
// frame-sized steps a particle would otherwise pass through a thin or open
// obstacle between two trial positions. The surface's curvature term of the
// Hessian (R' times the derivative of the normal) is left out.
#pragma once

#include "Obstacle.h"

#include <array>

namespace cloth
{

/// The obstacles' repulsion on one particle.
struct BarrierResponse
{
  double energy = 0.0;    // J; +infinity on or inside a surface
  Vec3 gradient;          // dR/dx, N
  std::array<double, 6> stiffness{}; // sum of R'' n n^T, N/m (xx, yy, zz, xy, xz, yz)
  double support = 0.0;   // |sum of -R' n|, N: the normal force the obstacles exert
};

/// R, its gradient and stiffness at `position` from every obstacle within the
/// thickness (m); c0 in J.
BarrierResponse obstacleBarrier(const ObstacleSet& obstacles, const Vec3& position, double thickness, double c0);

/// The distance (m) from `position` to the nearest obstacle surface, or `reach`
/// when none is closer: a move shorter than this cannot reach a surface.
double obstacleClearance(const ObstacleSet& obstacles, const Vec3& position, double reach);

/// True when the segment from `from` to `to` touches no obstacle surface:
/// conservative advancement, each point's distance to the surfaces being a ball
/// the path may cross freely. A path that comes within `margin` (m) of a
/// surface, or needs more than 64 advances (grazing it), is not clear.
bool obstaclePathClear(const ObstacleSet& obstacles, const Vec3& from, const Vec3& to, double margin);

} // namespace cloth
