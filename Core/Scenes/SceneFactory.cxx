// One case per simulated scene.
#include "SceneFactory.h"

#include "CantileverScene.h"
#include "DrapeScene.h"
#include "HangingScene.h"
#include "WaveScene.h"

#include <stdexcept>

namespace cloth
{

namespace
{
ClothState makeCloth(const SceneParameters& scene, const ModelParameters& model)
{
  switch (scene.kind)
  {
    case SceneKind::Cantilever:
      return makeCantileverStrip(scene, model);
    case SceneKind::Wave:
      return makeWaveSheet(scene, model);
    case SceneKind::KesBendingWeft:
    case SceneKind::KesBendingWarp:
    case SceneKind::KesShear:
      throw std::invalid_argument("Scene: the KES tests are quasi-static, run by KesInstrument, not simulated");
    case SceneKind::SphereDrape:
    case SceneKind::TableDrape:
    case SceneKind::Cusick:
    case SceneKind::Sheet:
    case SceneKind::DoubleTray:
      return makeDrapeSheet(scene, model);
    case SceneKind::Hanging:
      break;
  }
  return makeHangingCloth(scene, model);
}
} // namespace

Scene makeScene(const SceneParameters& scene, const ModelParameters& model)
{
  Scene made;
  made.cloth = makeCloth(scene, model);
  made.drape = isDrape(scene.kind);
  if (made.drape)
  {
    made.obstacles = drapeObstacles(scene);
  }
  return made;
}

} // namespace cloth
