// The row partition shared by the pieces' output and the distributed run.
#include "RowPartition.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace cloth
{

RowRange cellRowBand(int piece, int pieces, int ny)
{
  const long long rows = std::max(ny - 1, 0);
  return { static_cast<int>(rows * piece / pieces), static_cast<int>(rows * (piece + 1) / pieces) };
}

RowRange ownedPointRows(int piece, int pieces, int ny)
{
  RowRange rows = cellRowBand(piece, pieces, ny);
  if (piece == pieces - 1)
  {
    rows.last = ny;
  }
  return rows;
}

ClothPiece clothPiece(int piece, int pieces, int nx, int ny, int halo)
{
  if (pieces < 1 || piece < 0 || piece >= pieces)
  {
    std::ostringstream msg;
    msg << "piece " << piece << " of " << pieces << " does not exist";
    throw std::invalid_argument(msg.str());
  }
  if (halo < ForceStencilRows)
  {
    std::ostringstream msg;
    msg << "a halo of " << halo << " rows is narrower than the forces' stencil (" << ForceStencilRows << " rows)";
    throw std::invalid_argument(msg.str());
  }
  // Every piece, not only this one: all ranks must reach the same verdict.
  for (int k = 0; k < pieces && pieces > 1; ++k)
  {
    if (ownedPointRows(k, pieces, ny).count() < halo)
    {
      std::ostringstream msg;
      msg << "the cloth's " << ny << " rows (Resolution[1]) cannot be split across " << pieces
          << " ranks with a halo of " << halo << " rows: each rank must own at least " << halo
          << " rows, so at most " << std::max((ny - 1) / halo, 1) << " ranks (or a finer Resolution)";
      throw std::invalid_argument(msg.str());
    }
  }
  ClothPiece p;
  p.piece = piece;
  p.pieces = pieces;
  p.nx = nx;
  p.ny = ny;
  p.owned = ownedPointRows(piece, pieces, ny);
  p.local = { std::max(p.owned.first - halo, 0), std::min(p.owned.last + halo, ny) };
  return p;
}

} // namespace cloth
