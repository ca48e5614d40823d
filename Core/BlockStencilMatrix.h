// Block matrices on the particle grid for the Newton step (NewtonImplicitEuler.h)
// and its multigrid solve (Multigrid.h): one 3 x 3 block per grid node and
// stencil offset, in a fixed pattern that is never rebuilt. Vectors and matrices
// live on the grid padded by a halo of two nodes on each side (the stencils'
// reach), which holds zeros, so no loop over the stencil needs a bounds check.
// Products run in parallel over grid rows (Parallel.h), each row written by one
// chunk: the results do not depend on the thread count.
//
// Blocks are stored in single precision and computed with in double: the
// solves these matrices serve are memory bound (a 129 x 129 Hessian is 16 MB in
// double) and only shape an inexact Newton direction, to a relative residual of
// about 1e-2, while the gradient and energy that decide where Newton stops stay
// in double. A row is accumulated in double and rounded once when stored.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace cloth
{

using Block3 = Eigen::Matrix3d;       // arithmetic
using StoredBlock = Eigen::Matrix3f;  // storage

/// An nx x ny grid padded by Halo nodes on each side.
struct PaddedGrid
{
  static constexpr int Halo = 2;
  int nx = 0;
  int ny = 0;

  int stride() const { return nx + 2 * Halo; }
  long long nodes() const { return static_cast<long long>(nx + 2 * Halo) * (ny + 2 * Halo); }
  /// Padded node of grid point (i, j), row i in [0, ny), column j in [0, nx).
  long long index(int i, int j) const { return static_cast<long long>(i + Halo) * stride() + (j + Halo); }
  bool operator==(const PaddedGrid& o) const { return nx == o.nx && ny == o.ny; }
  bool operator!=(const PaddedGrid& o) const { return !(*this == o); }
};

/// Grid points below which the loops over a grid run on the calling thread
/// alone: there a loop takes a few microseconds, about what sharing it out costs.
constexpr int SerialGridPoints = 0;

/// The grain for `count` parallel chunks of work over `grid`: one chunk, so
/// serial, on a small grid.
inline long long gridGrain(const PaddedGrid& grid, long long count)
{
  return grid.nx * grid.ny < SerialGridPoints ? (count > 1 ? count : 1) : 1;
}

/// A vector of one 3-vector per padded node, all zero.
inline Eigen::VectorXd paddedZero(const PaddedGrid& grid)
{
  return Eigen::VectorXd::Zero(3 * grid.nodes());
}

struct StencilOffset
{
  int di; // rows
  int dj; // columns
};

/// The 13-point stencil of the fine grid (GridStencil.h) and the full 5 x 5 one
/// that Galerkin coarsening produces on every coarser grid (Multigrid.h).
std::vector<StencilOffset> crossStencil();
std::vector<StencilOffset> squareStencil();

class BlockStencilMatrix
{
public:
  /// Shapes the matrix for `grid` and `offsets` (each |di|, |dj| <= 2). After a
  /// change of shape every block is zero; otherwise the blocks keep their
  /// values, because the callers write every row of the grid (the halo's rows
  /// stay zero).
  void shape(const PaddedGrid& grid, const std::vector<StencilOffset>& offsets);

  const PaddedGrid& grid() const { return Grid; }
  int stencilSize() const { return static_cast<int>(Offsets.size()); }
  const StencilOffset& offset(int k) const { return Offsets[static_cast<std::size_t>(k)]; }
  /// Slot of offset (di, dj), -1 when the stencil has none.
  int slot(int di, int dj) const
  {
    return (di < -2 || di > 2 || dj < -2 || dj > 2) ? -1 : Slots[static_cast<std::size_t>(5 * (di + 2) + dj + 2)];
  }
  int centre() const { return slot(0, 0); }
  /// Padded-index distance from a node to its neighbour in slot k.
  long long shift(int k) const { return Shifts[static_cast<std::size_t>(k)]; }

  /// The block in slot k of a node's row.
  Block3 block(long long node, int k) const { return row(node)[k].cast<double>(); }
  void setBlock(long long node, int k, const Block3& value)
  {
    Blocks[static_cast<std::size_t>(node * stencilSize() + k)] = value.cast<StoredBlock::Scalar>();
  }
  /// A node's row: its stencilSize() blocks.
  const StoredBlock* row(long long node) const { return &Blocks[static_cast<std::size_t>(node * stencilSize())]; }

  /// y = A x on padded vectors (the halo of y is left as it is: zero).
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;

private:
  PaddedGrid Grid;
  std::vector<StencilOffset> Offsets;
  std::vector<long long> Shifts;
  std::array<int, 25> Slots{};
  std::vector<StoredBlock> Blocks;
};

} // namespace cloth
