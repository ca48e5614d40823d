// The analytic obstacles: exact signed distances and outward normals.
#include "Obstacle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cloth
{

namespace
{
void requireFinitePoint(const char* what, const Vec3& p)
{
  if (!isFinite(p))
  {
    throw std::invalid_argument(std::string(what) + " must be finite");
  }
}

void requirePositiveLength(const char* what, double value)
{
  if (!(std::isfinite(value) && value > 0.0))
  {
    throw std::invalid_argument(std::string(what) + " must be a finite length > 0 m");
  }
}

constexpr double Infinity = std::numeric_limits<double>::infinity();
} // namespace

double fastestSurface(const ObstacleSet& obstacles)
{
  double fastest = 0.0;
  for (const auto& obstacle : obstacles)
  {
    fastest = std::max(fastest, obstacle->speedMax());
  }
  return fastest;
}

Bounds merged(const Bounds& a, const Bounds& b)
{
  return { { std::min(a.low.x, b.low.x), std::min(a.low.y, b.low.y), std::min(a.low.z, b.low.z) },
    { std::max(a.high.x, b.high.x), std::max(a.high.y, b.high.y), std::max(a.high.z, b.high.z) } };
}

double Bounds::distanceTo(const Vec3& p) const
{
  const double dx = std::max({ low.x - p.x, 0.0, p.x - high.x });
  const double dy = std::max({ low.y - p.y, 0.0, p.y - high.y });
  const double dz = std::max({ low.z - p.z, 0.0, p.z - high.z });
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

PlaneObstacle::PlaneObstacle(const Vec3& point, const Vec3& normal)
  : Point(point)
{
  requireFinitePoint("the plane's point", point);
  const double length = norm(normal);
  if (!(std::isfinite(length) && length > 0.0))
  {
    throw std::invalid_argument("the plane's normal must be a finite, non-zero vector");
  }
  Normal = (1.0 / length) * normal;
}

bool PlaneObstacle::nearest(const Vec3& p, double reach, SurfacePoint& out) const
{
  const double d = dot(p - Point, Normal);
  if (std::abs(d) > reach)
  {
    return false;
  }
  out = { d, Normal, Vec3{} };
  return true;
}

Bounds PlaneObstacle::bounds() const
{
  return { { -Infinity, -Infinity, -Infinity }, { Infinity, Infinity, Infinity } };
}

SphereObstacle::SphereObstacle(const Vec3& centre, double radius)
  : Centre(centre)
  , Radius(radius)
{
  requireFinitePoint("the sphere's centre", centre);
  requirePositiveLength("the sphere's radius", radius);
}

bool SphereObstacle::nearest(const Vec3& p, double reach, SurfacePoint& out) const
{
  const Vec3 r = p - Centre;
  const double length = norm(r);
  const double d = length - Radius;
  if (std::abs(d) > reach)
  {
    return false;
  }
  // At the centre every direction is nearest; any will do.
  const Vec3 n = length > 0.0 ? (1.0 / length) * r : Vec3{ 0.0, 0.0, 1.0 };
  out = { d, n, Vec3{} };
  return true;
}

Bounds SphereObstacle::bounds() const
{
  const Vec3 r{ Radius, Radius, Radius };
  return { Centre - r, Centre + r };
}

ObstacleShape SphereObstacle::shape() const
{
  return { ObstacleShape::Kind::Sphere, Centre, Radius, 0.0, bounds() };
}

DiscObstacle::DiscObstacle(const Vec3& top, double radius, double height)
  : Top(top)
  , Radius(radius)
  , Height(height)
{
  requireFinitePoint("the disc's top centre", top);
  requirePositiveLength("the disc's radius", radius);
  requirePositiveLength("the disc's height", height);
}

bool DiscObstacle::nearest(const Vec3& p, double reach, SurfacePoint& out) const
{
  // Distance to a capped cylinder from its radial and axial excesses.
  const double half = 0.5 * Height;
  const Vec3 q{ p.x - Top.x, p.y - Top.y, p.z - (Top.z - half) };
  const double radial = std::sqrt(q.x * q.x + q.y * q.y);
  const Vec3 outward = radial > 0.0 ? Vec3{ q.x / radial, q.y / radial, 0.0 } : Vec3{ 1.0, 0.0, 0.0 };
  const Vec3 up{ 0.0, 0.0, q.z >= 0.0 ? 1.0 : -1.0 };
  const double dr = radial - Radius;
  const double dz = std::abs(q.z) - half;
  double d;
  Vec3 n;
  if (dr > 0.0 || dz > 0.0)
  {
    const double er = std::max(dr, 0.0), ez = std::max(dz, 0.0);
    d = std::sqrt(er * er + ez * ez);
    n = (1.0 / d) * (er * outward + ez * up);
  }
  else
  {
    d = std::max(dr, dz);
    n = dr > dz ? outward : up;
  }
  if (std::abs(d) > reach)
  {
    return false;
  }
  out = { d, n, Vec3{} };
  return true;
}

Bounds DiscObstacle::bounds() const
{
  return { { Top.x - Radius, Top.y - Radius, Top.z - Height }, { Top.x + Radius, Top.y + Radius, Top.z } };
}

ObstacleShape DiscObstacle::shape() const
{
  return { ObstacleShape::Kind::Disc, Top, Radius, Height, bounds() };
}

BoxObstacle::BoxObstacle(const Bounds& box, double edgeRadius)
  : Box(box)
  , EdgeRadius(edgeRadius)
{
  requireFinitePoint("the box's low corner", box.low);
  requireFinitePoint("the box's high corner", box.high);
  requirePositiveLength("the box's width (x)", box.high.x - box.low.x);
  requirePositiveLength("the box's depth (y)", box.high.y - box.low.y);
  requirePositiveLength("the box's height (z)", box.high.z - box.low.z);
  const Vec3 size = box.high - box.low;
  if (!(edgeRadius >= 0.0 && 2.0 * edgeRadius < std::min({ size.x, size.y, size.z })))
  {
    throw std::invalid_argument("the box's edge radius must be >= 0 m and below half of its shortest side");
  }
}

bool BoxObstacle::nearest(const Vec3& p, double reach, SurfacePoint& out) const
{
  // The rounded box is the core box (shrunk by the edge radius) grown by that
  // radius. Per axis the excess over the core's nearer face: > 0 outside that
  // slab.
  const Vec3 centre = 0.5 * (Box.low + Box.high);
  const Vec3 half = 0.5 * (Box.high - Box.low) - Vec3{ EdgeRadius, EdgeRadius, EdgeRadius };
  const Vec3 q = p - centre;
  const double sx = q.x >= 0.0 ? 1.0 : -1.0, sy = q.y >= 0.0 ? 1.0 : -1.0, sz = q.z >= 0.0 ? 1.0 : -1.0;
  const Vec3 excess{ std::abs(q.x) - half.x, std::abs(q.y) - half.y, std::abs(q.z) - half.z };
  double d;
  Vec3 n;
  if (excess.x > 0.0 || excess.y > 0.0 || excess.z > 0.0)
  {
    // Outside: the nearest point is on a face, an edge or a corner.
    const Vec3 e{ sx * std::max(excess.x, 0.0), sy * std::max(excess.y, 0.0), sz * std::max(excess.z, 0.0) };
    d = norm(e);
    n = (1.0 / d) * e;
  }
  else
  {
    // Inside: the nearest face is the one with the largest (least negative) excess.
    if (excess.x >= excess.y && excess.x >= excess.z)
    {
      d = excess.x;
      n = { sx, 0.0, 0.0 };
    }
    else if (excess.y >= excess.z)
    {
      d = excess.y;
      n = { 0.0, sy, 0.0 };
    }
    else
    {
      d = excess.z;
      n = { 0.0, 0.0, sz };
    }
  }
  d -= EdgeRadius;
  if (std::abs(d) > reach)
  {
    return false;
  }
  out = { d, n, Vec3{} };
  return true;
}

ObstacleShape BoxObstacle::shape() const
{
  return { ObstacleShape::Kind::Box, 0.5 * (Box.low + Box.high), EdgeRadius, 0.0, Box };
}

} // namespace cloth
