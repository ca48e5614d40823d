// The drape scenes: a drape over a sphere, over a round table, and the Cusick
// drape test (README, "Contact" and the Scene property). A free sheet lies flat in the x-y plane (z
// up), centred on the z axis, just above the obstacle the scene brings:
//   SphereDrape: a ball of ObstacleRadius (default a quarter of the sheet's
//                width) centred at the origin;
//   TableDrape:  a round table top (a solid disc 2 cm thick) of ObstacleRadius
//                (default 0.3 of the sheet's width), top face at z = 0;
//   Cusick:      the Cusick drape test (BS 5058, ISO 9073-9): a circular
//                specimen of CusickSpecimenDiameter (30 cm by default),
//                clamped between two discs of CusickSupportDiameter (18 cm;
//                the particles within its radius are held), its overhang free
//                to fall. The specimen is cut from a square grid of
//                Resolution[0] x Resolution[0] particles across the diameter
//                (Spacing is not used): the cells whose centre lies in the
//                circle;
//   Sheet:       the sheet alone at z = 0, for obstacles given from outside;
//   DoubleTray:  the paper's gallery "double tray": two solid boxes side by
//                side along x, tops at z = 0, a gap between them
//                (doubleTrays); the sheet falls across both, into the gap and
//                over their outer edges.
// Each starts at rest one thickness above its obstacle.
#pragma once

#include "ClothState.h"
#include "Obstacle.h"
#include "SimulationParameters.h"

#include <array>

namespace cloth
{

/// The Cusick test's specimen and support-disc radii, m: the scene's
/// (CusickSpecimenDiameter, CusickSupportDiameter), and the standards' usual
/// 30 cm / 18 cm, the properties' defaults.
inline double cusickSpecimenRadius(const SceneParameters& scene)
{
  return 0.5 * scene.cusickSpecimenDiameter;
}
inline double cusickSupportRadius(const SceneParameters& scene)
{
  return 0.5 * scene.cusickSupportDiameter;
}
/// The Cusick specimen's grid spacing, m: Resolution[0] particles across its
/// diameter.
inline double cusickSpacing(const SceneParameters& scene)
{
  return 2.0 * cusickSpecimenRadius(scene) / (scene.nx - 1);
}
inline const double CusickSpecimenRadius = cusickSpecimenRadius(SceneParameters{});
inline const double CusickSupportRadius = cusickSupportRadius(SceneParameters{});

/// The two trays of the DoubleTray scene, m, in proportion to the sheet's
/// width W = (Resolution[0] - 1) Spacing and depth D: each 0.3 W wide and
/// 0.25 W high, 0.6 D deep, 0.2 W apart, so that 0.1 W of the sheet overhangs
/// their outer edges and 0.2 D their front and back.
std::array<Bounds, 2> doubleTrays(const SceneParameters& scene);
/// The radius their edges are rounded to, m: 0.02 of the sheet's smaller
/// side, W or D (a sharp edge would fold the cloth over a single segment).
double doubleTrayRimRadius(const SceneParameters& scene);

/// The obstacle's radius the scene uses, m.
double drapeObstacleRadius(const SceneParameters& scene);

/// The sheet at rest above the obstacle; validates both parameter sets first.
ClothState makeDrapeSheet(const SceneParameters& scene, const ModelParameters& model);

/// The scene's obstacles (empty for a scene that is not a drape).
ObstacleSet drapeObstacles(const SceneParameters& scene);

/// Masses m = w a of a grid with some points cut away (ClothState::present):
/// each point carries a quarter of every cell of the cloth it is a corner of
/// (forEachCell), so the masses sum to w times the specimen's area.
std::vector<double> cutSpecimenMasses(const ClothState& state, double arealDensity);

} // namespace cloth
