// The particle grid of section 3.4 / Figure 7: particles at yarn crossings, ny rows
// (index i, warp direction, "north" is i+1) by nx columns (index j, weft direction,
// "east" is j+1), rest spacing sigma. Particle (i, j) is stored at i * nx + j.
#pragma once

#include "MemoryBudget.h"

#include <cstddef>
#include <vector>

namespace cloth
{

struct ClothGrid
{
  int nx = 0;         // columns (weft yarn count)
  int ny = 0;         // rows (warp yarn count)
  double spacing = 0; // sigma, rest distance between neighbours, m

  std::size_t size() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  std::size_t index(int i, int j) const
  {
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(j);
  }
  /// Cloth area (m^2) covered by the grid: (nx - 1) sigma by (ny - 1) sigma.
  double area() const { return (nx - 1) * spacing * (ny - 1) * spacing; }
};

/// Memory a run needs per particle, bytes, the most demanding way: the
/// semi-implicit integrator with self-collision measured 6.4 kB per particle at
/// 513 x 513 (peak resident set less the process's own 50 MB; the Newton
/// integrator 4.4 kB), with room for the output arrays and the roll-back copy.
constexpr double BytesPerParticle = 8192.0;

/// Throws std::invalid_argument naming the problem when the grid cannot carry the
/// model (fewer than 2 particles in a direction, non-finite or non-positive sigma,
/// an area that is not finite, a sigma^2 below the smallest normal double)
/// or would need more memory than `budget` (BytesPerParticle each; the message
/// gives the need, what is available and the largest square grid that fits).
void validateGrid(const ClothGrid& grid, const MemoryBudget& budget);
/// The same against this process's availableMemory().
void validateGrid(const ClothGrid& grid);

/// Particle masses m = w a (section 3.4): a = sigma^2 inside, sigma^2/2 on edges,
/// sigma^2/4 at corners, so the masses sum to w times the cloth area.
/// arealDensity w in kg/m^2, result in kg.
std::vector<double> particleMasses(const ClothGrid& grid, double arealDensity);

} // namespace cloth
