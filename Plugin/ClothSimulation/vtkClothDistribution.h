// Which way a rank of a parallel pipeline runs the cloth (README, "Parallel
// runs (MPI)"): replicated, every rank the whole simulation (the default,
// any scene and integrator), or distributed, each rank its band of rows with a
// halo (Core's HaloExchange.h), when the pipeline's pieces are the ranks and
// the run can be split. Not wrapped.
#ifndef vtkClothDistribution_h
#define vtkClothDistribution_h

#include "vtkClothOutput.h"

#include <memory>

class vtkMultiProcessController;

namespace cloth
{
class HaloExchange;

struct ClothDistribution
{
  int ranks = 1;    // the ranks the rows are split across; 1: replicated
  int haloRows = 0; // rows of each neighbour a rank holds (0: replicated)

  bool distributed() const { return ranks > 1; }
  bool operator==(const ClothDistribution& o) const { return ranks == o.ranks && haloRows == o.haloRows; }
  bool operator!=(const ClothDistribution& o) const { return !(*this == o); }
};

/// What decides it, from the source's properties.
struct DistributionInputs
{
  int scene = 0;      // vtkClothSimulation::SceneType
  int integrator = 0; // vtkClothSimulation::IntegratorType
  bool selfCollision = false;
  int rows = 0;       // Resolution[1]
  bool checkpoints = false; // CheckpointFile with an interval, or ResumeFrom
};

/// Distributed when `controller` has more than one process, the request is
/// one piece per process (this process's), the integrator explicit, without
/// SelfCollision or checkpoints, the scene one without readings of the whole
/// cloth (Hanging Cloth, the sphere and table drapes, Horizontal Sheet,
/// Double Tray) and the rows enough for every rank to own a halo's worth
/// (RowPartition.h). The halo is the force stencil's 2 rows, or the ghost
/// levels asked for plus one (the shared row), whichever is more.
ClothDistribution chooseDistribution(
  const OutputPiece& piece, const DistributionInputs& inputs, vtkMultiProcessController* controller);

/// The halo exchange of a distributed run over `controller`'s processes on a
/// grid of nx x ny particles.
std::shared_ptr<HaloExchange> makeHaloExchange(
  const ClothDistribution& distribution, vtkMultiProcessController* controller, int nx, int ny);

} // namespace cloth

#endif
