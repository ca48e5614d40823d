// How the grid's rows are shared among the pieces of a parallel run: one
// partition for what a rank outputs (the plugin's pieces) and what it
// simulates (a distributed run, HaloExchange.h), so that the two always agree.
#pragma once

namespace cloth
{

/// Rows [first, last) of the grid (of cells or of points).
struct RowRange
{
  int first = 0;
  int last = 0;

  int count() const { return last > first ? last - first : 0; }
  bool empty() const { return last <= first; }
  bool contains(int row) const { return row >= first && row < last; }
};

/// The rows of grid cells that piece `piece` of `pieces` owns on a grid of
/// `ny` rows of particles: the ny - 1 rows of cells in contiguous bands as
/// even as integers allow, in piece order; empty bands when there are more
/// pieces than rows of cells.
RowRange cellRowBand(int piece, int pieces, int ny);

/// The rows of particles piece `piece` owns: those that start a row of cells
/// of its band; the last piece also owns the top row, which starts none. Each
/// row is owned by exactly one piece.
RowRange ownedPointRows(int piece, int pieces, int ny);

/// Rows of particles beyond the owned ones that the forces on an owned
/// particle read: a bending hinge or shear quadrant centred on a neighbour row
/// reaches one row further (ForceAssembly.cxx, pass 1).
constexpr int ForceStencilRows = 2;

/// What one rank of a distributed run holds of a grid of nx x ny particles:
/// its owned rows and around them up to `halo` rows of each neighbour (fewer
/// at the grid's edges), all as rows of the whole grid.
struct ClothPiece
{
  int piece = 0;
  int pieces = 1;
  int nx = 0;
  int ny = 0;
  RowRange owned; // rows this rank computes
  RowRange local; // owned plus the halo: the rows of the rank's ClothState

  int haloBelow() const { return owned.first - local.first; }
  int haloAbove() const { return local.last - owned.last; }
};

/// The piece of rank `piece` of `pieces` with a halo of `halo` rows
/// (>= ForceStencilRows). Throws std::invalid_argument when a piece would own
/// fewer rows than the halo (its neighbours' halos would then reach two ranks
/// away): the message names the grid's rows and the number of ranks.
ClothPiece clothPiece(int piece, int pieces, int nx, int ny, int halo = ForceStencilRows);

} // namespace cloth
