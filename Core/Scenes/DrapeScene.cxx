// Initial states and obstacles of the drape scenes.
#include "DrapeScene.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace cloth
{

namespace
{
constexpr double TableThickness = 0.02; // m
} // namespace

double drapeObstacleRadius(const SceneParameters& scene)
{
  const double width = (scene.nx - 1) * scene.spacing;
  switch (scene.kind)
  {
    case SceneKind::SphereDrape:
      return scene.obstacleRadius > 0.0 ? scene.obstacleRadius : 0.25 * width;
    case SceneKind::TableDrape:
      return scene.obstacleRadius > 0.0 ? scene.obstacleRadius : 0.3 * width;
    case SceneKind::Cusick:
      return cusickSupportRadius(scene);
    default:
      return 0.0;
  }
}

std::array<Bounds, 2> doubleTrays(const SceneParameters& scene)
{
  const double width = (scene.nx - 1) * scene.spacing, depth = (scene.ny - 1) * scene.spacing;
  const double gap = 0.2 * width, trayWidth = 0.3 * width, height = 0.25 * width, halfDepth = 0.3 * depth;
  const double inner = 0.5 * gap, outer = inner + trayWidth;
  return { Bounds{ { -outer, -halfDepth, -height }, { -inner, halfDepth, 0.0 } },
    Bounds{ { inner, -halfDepth, -height }, { outer, halfDepth, 0.0 } } };
}

double doubleTrayRimRadius(const SceneParameters& scene)
{
  // Of the smaller side: the trays are 0.6 D deep, and a rim of 0.02 W does
  // not fit a tray of a sheet more than 15 times wider than deep.
  return 0.02 * std::min(scene.nx - 1, scene.ny - 1) * scene.spacing;
}

std::vector<double> cutSpecimenMasses(const ClothState& s, double arealDensity)
{
  const double quarterCell = 0.25 * arealDensity * s.grid.spacing * s.grid.spacing;
  std::vector<double> mass(s.size(), 0.0);
  forEachCell(s, [&](const std::size_t* corners) {
    for (int k = 0; k < 4; ++k)
    {
      mass[corners[k]] += quarterCell;
    }
  });
  return mass;
}

ClothState makeDrapeSheet(const SceneParameters& scene, const ModelParameters& model)
{
  validate(scene);
  validate(model);
  const bool cusick = scene.kind == SceneKind::Cusick;
  const int nx = scene.nx;
  const int ny = cusick ? scene.nx : scene.ny;
  const double sigma = cusick ? cusickSpacing(scene) : scene.spacing;
  ClothState s = restingState(ClothGrid{ nx, ny, sigma }, model.arealDensity);

  const double radius = drapeObstacleRadius(scene);
  const double thickness = model.contact.thickness;
  const double height = scene.kind == SceneKind::SphereDrape ? radius + thickness
                                                             : (scene.kind == SceneKind::Sheet ? 0.0 : thickness);
  const double halfX = 0.5 * (nx - 1) * sigma, halfY = 0.5 * (ny - 1) * sigma;
  for (int i = 0; i < ny; ++i)
  {
    for (int j = 0; j < nx; ++j)
    {
      const std::size_t p = s.grid.index(i, j);
      s.x[p] = j * sigma - halfX;
      s.y[p] = i * sigma - halfY;
      s.z[p] = height;
    }
  }
  if (!cusick)
  {
    return s;
  }

  // The specimen: the cells whose centre is within the circle, and their
  // corners. Points outside are held and unconnected.
  const double r2 = cusickSpecimenRadius(scene) * cusickSpecimenRadius(scene);
  s.present.assign(s.size(), 0);
  for (int i = 0; i + 1 < ny; ++i)
  {
    for (int j = 0; j + 1 < nx; ++j)
    {
      const double cx = (j + 0.5) * sigma - halfX, cy = (i + 0.5) * sigma - halfY;
      if (cx * cx + cy * cy <= r2)
      {
        s.present[s.grid.index(i, j)] = s.present[s.grid.index(i, j + 1)] = 1;
        s.present[s.grid.index(i + 1, j)] = s.present[s.grid.index(i + 1, j + 1)] = 1;
      }
    }
  }
  s.mass = cutSpecimenMasses(s, model.arealDensity);
  const double clamp2 = cusickSupportRadius(scene) * cusickSupportRadius(scene);
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    if (!s.present[p])
    {
      // Held and unconnected; a nominal mass keeps 1/m finite.
      s.pinned[p] = 1;
      s.mass[p] = 0.25 * model.arealDensity * sigma * sigma;
    }
    else if (s.x[p] * s.x[p] + s.y[p] * s.y[p] <= clamp2 * (1.0 + 1e-12))
    {
      s.pinned[p] = 1; // clamped between the two discs
    }
  }
  return s;
}

ObstacleSet drapeObstacles(const SceneParameters& scene)
{
  ObstacleSet obstacles;
  const double radius = drapeObstacleRadius(scene);
  switch (scene.kind)
  {
    case SceneKind::SphereDrape:
      obstacles.push_back(std::make_shared<SphereObstacle>(Vec3{}, radius));
      break;
    case SceneKind::TableDrape:
      obstacles.push_back(std::make_shared<DiscObstacle>(Vec3{}, radius, TableThickness));
      break;
    case SceneKind::Cusick:
      obstacles.push_back(std::make_shared<DiscObstacle>(Vec3{}, radius, TableThickness));
      break;
    case SceneKind::DoubleTray:
      for (const Bounds& tray : doubleTrays(scene))
      {
        obstacles.push_back(std::make_shared<BoxObstacle>(tray, doubleTrayRimRadius(scene)));
      }
      break;
    default:
      break;
  }
  return obstacles;
}

} // namespace cloth
