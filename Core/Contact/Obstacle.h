// Obstacles the cloth collides with (section 3.4, "Collision forces"): rigid or
// moving surfaces queried for the nearest surface point of a particle. Analytic
// shapes (a half-space, a sphere, a solid capped cylinder for tables and the
// Cusick support disc, a box for the double tray) are exact; any other surface is
// a triangle mesh (TriangleMeshObstacle.h). Distances are signed, > 0 outside the
// solid.
#pragma once

#include "Vec3.h"

#include <memory>
#include <vector>

namespace cloth
{

/// The nearest point of an obstacle's surface to a query point.
struct SurfacePoint
{
  double distance = 0.0; // signed, m: > 0 outside the obstacle, < 0 inside
  Vec3 normal;           // unit outward normal at the nearest point
  Vec3 velocity;         // velocity of the surface there, m/s
};

/// Axis-aligned box, m.
struct Bounds
{
  Vec3 low, high;
  /// Distance (m) from p to the box, 0 inside it.
  double distanceTo(const Vec3& p) const;
};

/// The smallest box holding a and b.
Bounds merged(const Bounds& a, const Bounds& b);

/// What an obstacle is, for a front end that draws it (the plugin's Obstacles
/// output): the analytic shapes with their dimensions at the current time; a
/// plane or a triangle mesh by its kind alone (a plane has no extent to draw, a
/// mesh came from the front end, which has it).
struct ObstacleShape
{
  enum class Kind
  {
    Plane,
    Sphere, // centre, radius
    Disc,   // centre: of the top face; radius, height (downwards from the top)
    Box,    // box: its two corners; radius: of its rounded edges
    Mesh
  };
  Kind kind = Kind::Mesh;
  Vec3 centre;                       // m
  double radius = 0.0, height = 0.0; // m
  Bounds box;                        // m
};

class Obstacle
{
public:
  virtual ~Obstacle() = default;
  /// Puts the obstacle where it is at time t (s). Called once per step, before
  /// the (parallel, const) queries of that step.
  virtual void moveTo(double time) { (void)time; }
  /// The nearest surface point to p, when it is within reach (|distance| <=
  /// reach, m); false means no surface is that close. A point inside a closed
  /// obstacle but deeper than reach is not reported: the contact pass chooses
  /// reach so a particle cannot get that deep within one step.
  virtual bool nearest(const Vec3& p, double reach, SurfacePoint& out) const = 0;
  /// Box containing the surface at the current time.
  virtual Bounds bounds() const = 0;
  /// The fastest any point of the surface moves, m/s (0 for a fixed obstacle).
  virtual double speedMax() const { return 0.0; }
  /// Its shape at the current time.
  virtual ObstacleShape shape() const = 0;
};

using ObstacleSet = std::vector<std::shared_ptr<Obstacle>>;

/// The fastest surface point of any of the obstacles, m/s (0 without any).
double fastestSurface(const ObstacleSet& obstacles);

/// The solid below the plane through `point` with outward normal `normal`
/// (normalised here): a floor, or an inclined plane.
class PlaneObstacle : public Obstacle
{
public:
  PlaneObstacle(const Vec3& point, const Vec3& normal);
  bool nearest(const Vec3& p, double reach, SurfacePoint& out) const override;
  Bounds bounds() const override;
  ObstacleShape shape() const override { return { ObstacleShape::Kind::Plane, Vec3{}, 0.0, 0.0, Bounds{} }; }

private:
  Vec3 Point, Normal;
};

/// A solid ball, centre in m, radius in m (> 0).
class SphereObstacle : public Obstacle
{
public:
  SphereObstacle(const Vec3& centre, double radius);
  bool nearest(const Vec3& p, double reach, SurfacePoint& out) const override;
  Bounds bounds() const override;
  ObstacleShape shape() const override;

private:
  Vec3 Centre;
  double Radius;
};

/// A solid upright cylinder (axis along z) with flat caps: a table top or the
/// support disc of the Cusick drape tester. `top` is the centre of its upper
/// face, m; radius and height in m (> 0).
class DiscObstacle : public Obstacle
{
public:
  DiscObstacle(const Vec3& top, double radius, double height);
  bool nearest(const Vec3& p, double reach, SurfacePoint& out) const override;
  Bounds bounds() const override;
  ObstacleShape shape() const override;

private:
  Vec3 Top;
  double Radius, Height;
};

/// A solid axis-aligned box between two corners (m, low < high in x, y and z),
/// its edges and corners rounded to edgeRadius (m, >= 0, below half of each
/// side): a tray of the double-tray scene. A sharp edge is exact but folds a
/// particle cloth over one segment; a real tray's rim is rounded.
class BoxObstacle : public Obstacle
{
public:
  explicit BoxObstacle(const Bounds& box, double edgeRadius = 0.0);
  bool nearest(const Vec3& p, double reach, SurfacePoint& out) const override;
  Bounds bounds() const override { return Box; }
  ObstacleShape shape() const override;

private:
  Bounds Box;
  double EdgeRadius;
};

} // namespace cloth
