// The choice between the replicated and the distributed cloth.
#include "vtkClothDistribution.h"

#include "HaloExchange.h"
#include "RowPartition.h"
#include "vtkClothRankCommunicator.h"
#include "vtkClothSimulation.h"

#include "vtkMultiProcessController.h"

#include <algorithm>

namespace cloth
{

namespace
{
bool explicitIntegrator(int integrator)
{
  return integrator == vtkClothSimulation::EXPLICIT_EULER || integrator == vtkClothSimulation::LEAPFROG ||
    integrator == vtkClothSimulation::RUNGE_KUTTA_4;
}

/// The scenes whose output is the cloth and its contacts alone: the others
/// read the whole cloth (flatness, tip angle, drape coefficient) or are the
/// quasi-static KES instruments.
bool sceneWithoutWholeReadings(int scene)
{
  switch (scene)
  {
    case vtkClothSimulation::SCENE_HANGING:
    case vtkClothSimulation::SCENE_SPHERE_DRAPE:
    case vtkClothSimulation::SCENE_TABLE_DRAPE:
    case vtkClothSimulation::SCENE_SHEET:
    case vtkClothSimulation::SCENE_DOUBLE_TRAY:
      return true;
    default:
      return false;
  }
}

/// Every rank owns at least `halo` rows (the same verdict on every rank).
bool rowsSuffice(int rows, int ranks, int halo)
{
  for (int k = 0; k < ranks; ++k)
  {
    if (ownedPointRows(k, ranks, rows).count() < halo)
    {
      return false;
    }
  }
  return true;
}
} // namespace

ClothDistribution chooseDistribution(
  const OutputPiece& piece, const DistributionInputs& inputs, vtkMultiProcessController* controller)
{
  const int processes = controller ? controller->GetNumberOfProcesses() : 1;
  const int halo = std::max(ForceStencilRows, piece.ghostLevels + 1);
  const bool splittable = processes > 1 && piece.pieces == processes &&
    piece.piece == controller->GetLocalProcessId() && explicitIntegrator(inputs.integrator) &&
    !inputs.selfCollision && !inputs.checkpoints && sceneWithoutWholeReadings(inputs.scene) &&
    rowsSuffice(inputs.rows, processes, halo);
  if (!splittable)
  {
    return {};
  }
  return { processes, halo };
}

std::shared_ptr<HaloExchange> makeHaloExchange(
  const ClothDistribution& distribution, vtkMultiProcessController* controller, int nx, int ny)
{
  if (!distribution.distributed())
  {
    return nullptr;
  }
  return std::make_shared<HaloExchange>(
    std::make_shared<vtkClothRankCommunicator>(controller), nx, ny, distribution.haloRows);
}

} // namespace cloth
