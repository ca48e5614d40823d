// The particle grid of section 3.4 / Figure 7: particles at yarn crossings, ny rows
// (index i, warp direction, "north" is i+1) by nx columns (index j, weft direction,
// "east" is j+1), rest spacing sigma. Particle (i, j) is stored at i * nx + j.
#pragma once

#include <array>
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

/// One of the four quadrants around a particle (Figure 8): whether it exists (a
/// boundary particle lacks some) and the particles at the ends of its two arms.
struct QuadrantArms
{
  bool present;
  std::size_t first, second;
};

/// The quadrants around particle (i, j) in the order east-north, north-west,
/// west-south, south-east (arms: east & north, north & west, ...).
inline std::array<QuadrantArms, 4> quadrantArms(const ClothGrid& g, int i, int j)
{
  const std::size_t p = g.index(i, j);
  const std::size_t row = static_cast<std::size_t>(g.nx);
  const bool east = j + 1 < g.nx, west = j > 0, north = i + 1 < g.ny, south = i > 0;
  return { { { east && north, p + 1, p + row }, { north && west, p + row, p - 1 },
    { west && south, p - 1, p - row }, { south && east, p - row, p + 1 } } };
}

/// Throws std::invalid_argument naming the problem when the grid cannot carry the
/// model (fewer than 2 particles in a direction, non-finite or non-positive sigma).
void validateGrid(const ClothGrid& grid);

/// Particle masses m = w a (section 3.4): a = sigma^2 inside, sigma^2/2 on edges,
/// sigma^2/4 at corners, so the masses sum to w times the cloth area.
/// arealDensity w in kg/m^2, result in kg.
std::vector<double> particleMasses(const ClothGrid& grid, double arealDensity);

} // namespace cloth
