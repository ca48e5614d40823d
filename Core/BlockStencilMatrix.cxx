// Stencil block matrices on the padded grid: shape and product.
#include "BlockStencilMatrix.h"

#include "GridStencil.h"
#include "Parallel.h"

namespace cloth
{

std::vector<StencilOffset> crossStencil()
{
  std::vector<StencilOffset> offsets;
  for (const auto& o : StencilOffsets)
  {
    offsets.push_back({ o[0], o[1] });
  }
  return offsets;
}

std::vector<StencilOffset> squareStencil()
{
  std::vector<StencilOffset> offsets;
  for (int di = -2; di <= 2; ++di)
  {
    for (int dj = -2; dj <= 2; ++dj)
    {
      offsets.push_back({ di, dj });
    }
  }
  return offsets;
}

void BlockStencilMatrix::shape(const PaddedGrid& grid, const std::vector<StencilOffset>& offsets)
{
  bool same = grid == Grid && offsets.size() == Offsets.size();
  for (std::size_t k = 0; same && k < offsets.size(); ++k)
  {
    same = offsets[k].di == Offsets[k].di && offsets[k].dj == Offsets[k].dj;
  }
  if (!same)
  {
    Grid = grid;
    Offsets = offsets;
    Slots.fill(-1);
    Shifts.clear();
    for (std::size_t k = 0; k < Offsets.size(); ++k)
    {
      Slots[static_cast<std::size_t>(5 * (Offsets[k].di + 2) + Offsets[k].dj + 2)] = static_cast<int>(k);
      Shifts.push_back(static_cast<long long>(Offsets[k].di) * Grid.stride() + Offsets[k].dj);
    }
    Blocks.assign(static_cast<std::size_t>(Grid.nodes()) * Offsets.size(), StoredBlock::Zero());
  }
}

void BlockStencilMatrix::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const
{
  const int size = stencilSize();
  parallelFor(0, Grid.ny, [&](long long i) {
    for (int j = 0; j < Grid.nx; ++j)
    {
      const long long p = Grid.index(static_cast<int>(i), j);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      const StoredBlock* blocks = row(p);
      for (int k = 0; k < size; ++k)
      {
        sum.noalias() += blocks[k].cast<double>() * x.segment<3>(3 * (p + Shifts[static_cast<std::size_t>(k)]));
      }
      y.segment<3>(3 * p) = sum;
    }
  }, gridGrain(Grid, Grid.ny));
}

} // namespace cloth
