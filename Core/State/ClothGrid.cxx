// Grid validation and the particle masses of section 3.4.
#include "ClothGrid.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace cloth
{

namespace
{
void requireFits(const ClothGrid& grid, const MemoryBudget& budget)
{
  const double particles = static_cast<double>(grid.nx) * static_cast<double>(grid.ny);
  const double needed = particles * BytesPerParticle;
  if (needed <= static_cast<double>(budget.bytes))
  {
    return;
  }
  const double fitting = static_cast<double>(budget.bytes) / BytesPerParticle;
  const int side = static_cast<int>(std::floor(std::sqrt(fitting)));
  std::ostringstream msg;
  msg << "Resolution " << grid.nx << " x " << grid.ny << " (" << static_cast<long long>(particles)
      << " particles) needs about "
      << describeBytes(needed) << " of memory (" << BytesPerParticle / 1024.0 << " kB per particle); "
      << describeBytes(static_cast<double>(budget.bytes)) << " is available, limited by " << budget.limitedBy
      << ". At most about " << static_cast<long long>(fitting) << " particles fit";
  if (side >= 2)
  {
    msg << ", e.g. " << side << " x " << side;
  }
  throw std::invalid_argument(msg.str());
}
} // namespace

void validateGrid(const ClothGrid& grid)
{
  validateGrid(grid, availableMemory());
}

void validateGrid(const ClothGrid& grid, const MemoryBudget& budget)
{
  if (grid.nx < 2 || grid.ny < 2)
  {
    throw std::invalid_argument("Resolution " + std::to_string(grid.nx) + " x " +
      std::to_string(grid.ny) +
      " is too small: the cloth needs at least 2 particles in each direction");
  }
  if (!std::isfinite(grid.spacing) || grid.spacing <= 0.0)
  {
    throw std::invalid_argument(
      "Spacing must be a positive, finite length in m (got " + std::to_string(grid.spacing) + ")");
  }
  // A finite Spacing can still give a sheet too large for a double (1e308 m),
  // or masses (w sigma^2) that underflow (a denormal Spacing), and then
  // obstacles sized from it with infinite or zero sides.
  const bool tooLarge = !std::isfinite(grid.area());
  if (tooLarge || !(grid.spacing * grid.spacing >= std::numeric_limits<double>::min()))
  {
    std::ostringstream msg;
    msg << "Spacing " << grid.spacing << " m is too " << (tooLarge ? "large" : "small") << " for Resolution "
        << grid.nx << " x " << grid.ny
        << (tooLarge ? ": the cloth's area is not a finite number of m^2"
                     : ": its square is below the smallest normal double (Spacing >= 1.5e-154 m)");
    throw std::invalid_argument(msg.str());
  }
  requireFits(grid, budget);
}

std::vector<double> particleMasses(const ClothGrid& grid, double arealDensity)
{
  validateGrid(grid);
  const double inner = arealDensity * grid.spacing * grid.spacing;
  std::vector<double> mass(grid.size());
  for (int i = 0; i < grid.ny; ++i)
  {
    const bool rowEdge = (i == 0 || i == grid.ny - 1);
    for (int j = 0; j < grid.nx; ++j)
    {
      const bool columnEdge = (j == 0 || j == grid.nx - 1);
      // Each boundary a particle lies on halves the area it represents.
      double share = 1.0;
      if (rowEdge)
      {
        share *= 0.5;
      }
      if (columnEdge)
      {
        share *= 0.5;
      }
      mass[grid.index(i, j)] = inner * share;
    }
  }
  return mass;
}

} // namespace cloth
