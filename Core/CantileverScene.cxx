// Cantilever strip scene and Peirce's measurement of it.
#include "CantileverScene.h"

#include <cmath>

namespace cloth
{

ClothState makeCantileverStrip(const SceneParameters& scene, const ModelParameters& model)
{
  validate(scene);
  validate(model);
  ClothState s = restingState(ClothGrid{ scene.nx, scene.ny, scene.spacing }, model.arealDensity);
  for (int i = 0; i < s.grid.ny; ++i)
  {
    for (int j = 0; j < s.grid.nx; ++j)
    {
      const std::size_t p = s.grid.index(i, j);
      s.x[p] = (j - 1) * scene.spacing;
      s.y[p] = i * scene.spacing;
      s.pinned[p] = j < 2;
    }
  }
  return s;
}

double cantileverTipAngle(const ClothState& s)
{
  double sum = 0.0;
  for (int i = 0; i < s.grid.ny; ++i)
  {
    const std::size_t edge = s.grid.index(i, 1);
    const std::size_t tip = s.grid.index(i, s.grid.nx - 1);
    sum += std::atan2(s.z[edge] - s.z[tip], s.x[tip] - s.x[edge]);
  }
  return sum / s.grid.ny;
}

double peirceBendingLength(double overhang, double tipAngle)
{
  return overhang * std::cbrt(std::cos(0.5 * tipAngle) / (8.0 * std::tan(tipAngle)));
}

double expectedBendingLength(const ModelParameters& model)
{
  return std::cbrt(model.bendingRigidityWeft / (model.arealDensity * norm(model.gravity)));
}

} // namespace cloth
