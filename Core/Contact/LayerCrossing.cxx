// The crossing check of a step: the swept candidates, then the conservative
// bound of each pair's closing.
#include "LayerCrossing.h"

#include "Parallel.h"

#include <algorithm>
#include <limits>

namespace cloth
{

namespace
{
/// How much deeper into the thickness a pair may go in one step, as a
/// fraction of its distance (or of the thickness, from outside). R of eq. 6
/// with C0 = 1000 J is 3.5e-6 J at 0.98 h but 1000 J at h / 2: a step that
/// carries a pair halfway in hands the semi-implicit and explicit methods an
/// energy they cannot take back (a strip of h = 0.1 Spacing folding onto
/// itself reached 20 m/s), while the repulsion holds a layer's weight at
/// 0.997 h.
constexpr double DepthPerStep = 0.02;
} // namespace

LayerCrossingCheck checkLayerCrossing(const ClothState& s, const double* x0, const double* y0, const double* z0,
  double thickness, SelfCollisionSearch& search, bool limitDepth)
{
  search.findSwept(s, x0, y0, z0, 0.5 * thickness);
  auto displacement = [&](std::uint32_t p) { return Vec3{ s.x[p] - x0[p], s.y[p] - y0[p], s.z[p] - z0[p] }; };
  auto fractionOf = [&](long long first, long long last) {
    double fraction = std::numeric_limits<double>::infinity();
    for (long long k = first; k < last; ++k)
    {
      const PrimitivePair start = search.closest(static_cast<std::size_t>(k), x0, y0, z0);
      Vec3 u[4];
      Vec3 mean{};
      for (int i = 0; i < 4; ++i)
      {
        u[i] = displacement(start.vertex[i]);
        mean += 0.25 * u[i];
      }
      // A vertex-triangle pair's first primitive is its one vertex.
      const int split = start.edgeEdge ? 2 : 1;
      double first = 0.0, second = 0.0;
      for (int i = 0; i < 4; ++i)
      {
        double& side = i < split ? first : second;
        side = std::max(side, norm(u[i] - mean));
      }
      const double closing = first + second;
      if (closing > 0.0)
      {
        fraction = std::min(fraction, 0.5 * start.distance / closing);
      }
      if (!limitDepth)
      {
        continue;
      }
      // Into the repulsion: where the step ends, not a bound.
      const double entry = std::min(start.distance, thickness);
      const double end = search.closest(static_cast<std::size_t>(k), s.x.data(), s.y.data(), s.z.data()).distance;
      if (end < (1.0 - DepthPerStep) * entry)
      {
        fraction = std::min(fraction, (start.distance - (1.0 - DepthPerStep) * entry) / (start.distance - end));
      }
    }
    return fraction;
  };
  const double fraction = parallelReduce(0, static_cast<long long>(search.candidates()), ParticleGrain,
    std::numeric_limits<double>::infinity(), fractionOf, [](double a, double b) { return std::min(a, b); });
  return { std::min(1.0, fraction), search.candidates() };
}

} // namespace cloth
