// The virtual KES bending and shear tests: imposed cycle, hysteresis advanced
// along it, response by virtual work, and the standard's reading of the loop.
#include "KesInstrument.h"

#include "KesUnits.h"
#include "Stepper.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace cloth
{

namespace
{
bool isBending(KesTestKind kind)
{
  return kind != KesTestKind::Shear;
}

/// Particles along the deformed direction: the bent yarns, or across the shear
/// clamps (which hold the first and last warp rows).
int gaugeParticles(KesTestKind kind, int nx, int ny)
{
  return kind == KesTestKind::BendingWeft ? nx : ny;
}
} // namespace

double KesInstrument::maxDeformation(KesTestKind kind)
{
  return isBending(kind) ? kes::curvature(2.5) : 8.0 * kes::degree;
}

double KesInstrument::gaugeLength(KesTestKind kind)
{
  return isBending(kind) ? 1.0 * kes::centimetre : 5.0 * kes::centimetre;
}

KesInstrument::KesInstrument(KesTestKind kind, int nx, int ny, const ModelParameters& model)
  : Kind(kind)
  , Model(model)
{
  if (kind != KesTestKind::BendingWeft && kind != KesTestKind::BendingWarp && kind != KesTestKind::Shear)
  {
    throw std::invalid_argument("Scene: unknown KES test");
  }
  validate(model);
  const int along = gaugeParticles(kind, nx, ny);
  const int needed = isBending(kind) ? 3 : 2;
  if (along < needed || nx < 2 || ny < 2)
  {
    std::ostringstream msg;
    msg << "Resolution: the KES " << (isBending(kind) ? "bending" : "shear") << " specimen needs at least "
        << needed << " particles along the " << (kind == KesTestKind::BendingWeft ? "weft" : "warp")
        << " and 2 across, got " << nx << " x " << ny;
    throw std::invalid_argument(msg.str());
  }
  // What the instrument measures is the fabric's own response: no weight, no air.
  Model.gravity = Vec3{ 0.0, 0.0, 0.0 };
  Model.c3 = 0.0;
  Model.viscousDamping = 0.0;

  const double sigma = gaugeLength(kind) / (along - 1);
  const ClothGrid grid{ nx, ny, sigma };
  validateGrid(grid);
  State = restingState(grid, Model.arealDensity);
  // The area carrying the response: a hinge's energy patch is sigma along its
  // yarn and, across, sigma inside and sigma/2 on the edge yarns; the end
  // particles of a bent yarn are no hinges. Shear: the quadrants tile the sheet.
  switch (kind)
  {
    case KesTestKind::BendingWeft:
      Area = (nx - 2) * sigma * (ny - 1) * sigma;
      break;
    case KesTestKind::BendingWarp:
      Area = (ny - 2) * sigma * (nx - 1) * sigma;
      break;
    case KesTestKind::Shear:
      Area = (nx - 1) * sigma * (ny - 1) * sigma;
      break;
  }
  place(State.x, State.y, State.z, 0.0);
  advanceHysteresisAndComputeForces(State, Model, 0.0, Forces, true);
  sample(0.0);
}

double KesInstrument::deformationAt(double fraction) const
{
  const double max = maxDeformation(Kind);
  if (fraction <= 0.25)
  {
    return 4.0 * fraction * max;
  }
  if (fraction <= 0.75)
  {
    return (2.0 - 4.0 * fraction) * max;
  }
  return (4.0 * fraction - 4.0) * max;
}

void KesInstrument::place(std::vector<double>& x, std::vector<double>& y, std::vector<double>& z, double q) const
{
  const ClothGrid& g = State.grid;
  const double sigma = g.spacing;
  const double cj = 0.5 * (g.nx - 1), ci = 0.5 * (g.ny - 1); // centred specimen
  // Chord sigma on a circle of curvature q turns by 2 asin(sigma q / 2): the
  // hinge's K = 2 cos(theta/2) / sigma is then exactly q.
  const double turn = isBending(Kind) ? 2.0 * std::asin(0.5 * sigma * q) : 0.0;
  const bool straight = std::abs(q) < 1e-12 * maxDeformation(Kind);
  for (int i = 0; i < g.ny; ++i)
  {
    for (int j = 0; j < g.nx; ++j)
    {
      const std::size_t p = g.index(i, j);
      const double a = (j - cj) * sigma, b = (i - ci) * sigma; // along weft, warp
      switch (Kind)
      {
        case KesTestKind::BendingWeft:
        case KesTestKind::BendingWarp:
        {
          const double along = Kind == KesTestKind::BendingWeft ? j - cj : i - ci;
          const double across = Kind == KesTestKind::BendingWeft ? b : a;
          const double u = straight ? along * sigma : std::sin(along * turn) / q;
          const double lift = straight ? 0.0 : (1.0 - std::cos(along * turn)) / q;
          x[p] = Kind == KesTestKind::BendingWeft ? u : across;
          z[p] = Kind == KesTestKind::BendingWeft ? across : u;
          y[p] = lift;
          break;
        }
        case KesTestKind::Shear:
          x[p] = a + b * std::sin(q);
          y[p] = 0.0;
          z[p] = b * std::cos(q);
          break;
      }
    }
  }
}

void KesInstrument::sample(double fraction)
{
  const double q = deformationAt(fraction);
  place(State.x, State.y, State.z, q);
  Summary = advanceHysteresisAndComputeForces(State, Model, 0.0, Forces, false);
  // dx/dq of the imposed shape by central differences (the shape is smooth in q);
  // only positions are needed there, not a whole state.
  const double h = 1e-6 * maxDeformation(Kind);
  const std::size_t n = State.size();
  std::vector<double> ax(n), ay(n), az(n), bx(n), by(n), bz(n);
  place(ax, ay, az, q + h);
  place(bx, by, bz, q - h);
  double work = 0.0;
  for (std::size_t p = 0; p < n; ++p)
  {
    work += Forces.fx[p] * (ax[p] - bx[p]) + Forces.fy[p] * (ay[p] - by[p]) + Forces.fz[p] * (az[p] - bz[p]);
  }
  const double response = -work / (2.0 * h) / Area;
  if (!Summary.finite || !std::isfinite(response))
  {
    // As Simulation does for a diverged step: a fabric value too large for
    // the forces' arithmetic must not reach the loop as NaN or infinity.
    std::ostringstream msg;
    msg << "the KES test's forces are not finite at " << (isBending(Kind) ? "curvature " : "shear angle ") << q
        << (isBending(Kind) ? " 1/m" : " rad") << ": a fabric value is too large (check kBending, kShear, "
        << "BiasBendingRatio, M, F, C0 or the material)";
    throw SimulationError(msg.str());
  }
  const bool loading = fraction <= 0.25 || fraction > 0.75;
  Loop.push_back({ q, response, loading });
  Fraction = fraction;
}

void KesInstrument::advanceTo(double fraction)
{
  if (!std::isfinite(fraction) || fraction < Fraction || fraction > 1.0)
  {
    std::ostringstream msg;
    msg << "the KES test moves forward through its cycle, from " << Fraction << " to at most 1 (got "
        << fraction << ")";
    throw std::invalid_argument(msg.str());
  }
  constexpr int samples = 4 * SamplesPerQuarter;
  // A sample closer than this to the requested fraction is the same point
  // (front ends compute fractions from times, with round-off).
  constexpr double same = 1e-9;
  for (int k = static_cast<int>(std::floor(Fraction * samples + same)) + 1; k < samples + 1; ++k)
  {
    const double u = static_cast<double>(k) / samples;
    if (u >= fraction - same)
    {
      break;
    }
    sample(u);
  }
  if (fraction > Fraction)
  {
    sample(fraction);
  }
}

namespace
{
/// The response on the first sweep of the given direction that passes q, by
/// linear interpolation; NaN when none does.
double branchValue(const std::vector<KesLoopPoint>& loop, double q, bool loading)
{
  for (std::size_t n = 1; n < loop.size(); ++n)
  {
    const KesLoopPoint& a = loop[n - 1];
    const KesLoopPoint& b = loop[n];
    const bool rising = b.deformation > a.deformation;
    if (b.loading != loading || rising != loading || b.deformation == a.deformation)
    {
      continue;
    }
    const double lo = std::min(a.deformation, b.deformation), hi = std::max(a.deformation, b.deformation);
    if (q >= lo && q <= hi)
    {
      const double t = (q - a.deformation) / (b.deformation - a.deformation);
      return a.response + t * (b.response - a.response);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double meanSlope(const std::vector<KesLoopPoint>& loop, double from, double to)
{
  double sum = 0.0;
  for (bool loading : { true, false })
  {
    for (double side : { 1.0, -1.0 })
    {
      sum += (branchValue(loop, side * to, loading) - branchValue(loop, side * from, loading)) /
        (side * (to - from));
    }
  }
  return 0.25 * sum;
}

double meanWidth(const std::vector<KesLoopPoint>& loop, double at)
{
  double sum = 0.0;
  for (double side : { 1.0, -1.0 })
  {
    sum += branchValue(loop, side * at, true) - branchValue(loop, side * at, false);
  }
  return 0.5 * sum;
}
} // namespace

KesReading readKesLoop(const std::vector<KesLoopPoint>& loop, KesTestKind kind)
{
  if (isBending(kind))
  {
    return { meanSlope(loop, kes::curvature(0.5), kes::curvature(1.5)), meanWidth(loop, kes::curvature(1.0)),
      std::numeric_limits<double>::quiet_NaN() };
  }
  return { meanSlope(loop, 0.5 * kes::degree, 5.0 * kes::degree), meanWidth(loop, 0.5 * kes::degree),
    meanWidth(loop, 5.0 * kes::degree) };
}

} // namespace cloth
