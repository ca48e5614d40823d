// Self-collision: the repulsion R of eq. 6 between the cloth's non-neighbouring
// primitives, found through the box hash, the closest points in parallel and
// the forces shared out to the vertices in the pairs' order (the result does
// not depend on the thread count), and the friction impulses between the
// touching layers.
#include "SelfCollision.h"

#include "Parallel.h"

#include <algorithm>
#include <cmath>

namespace cloth
{

double repulsionEnergy(double r, double h, double c0)
{
  if (r >= h)
  {
    return 0.0;
  }
  const double u = (h - r) / r;
  return c0 * u * u * u * u * u;
}

double repulsionForce(double r, double h, double c0)
{
  if (r >= h)
  {
    return 0.0;
  }
  const double u = (h - r) / r;
  return 5.0 * c0 * u * u * u * u * h / (r * r);
}

double repulsionStiffness(double r, double h, double c0)
{
  if (r >= h)
  {
    return 0.0;
  }
  const double u = (h - r) / r;
  const double hr2 = h / (r * r);
  return 20.0 * c0 * u * u * u * hr2 * hr2 + 10.0 * c0 * u * u * u * u * h / (r * r * r);
}

namespace
{
/// What the pairs of a chunk of candidates add; chunks are folded in order.
struct Repulsion
{
  double energy = 0.0, omegaSquaredMax = 0.0, closest = std::numeric_limits<double>::infinity();
};

/// What one repulsion pass reads.
struct RepulsionPass
{
  const ClothState& s;
  const SelfCollisionSearch& search;
  double h;              // thickness, m
  double c0;             // J
  double reach;          // m: the pairs the stiffness bound looks at
  double predictionStep; // s
};

/// sum over the pair's free vertices of weight^2 / mass (1/kg): the pair's
/// inverse mass along its normal.
double inverseMassAlong(const ClothState& s, const PrimitivePair& pair)
{
  double sum = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    const std::uint32_t v = pair.vertex[k];
    sum += s.pinned[v] ? 0.0 : pair.weight[k] * pair.weight[k] / s.mass[v];
  }
  return sum;
}

/// The relative velocity of the pair's closest points (first minus second), m/s.
Vec3 relativeVelocity(const ClothState& s, const PrimitivePair& pair)
{
  Vec3 v{};
  for (int k = 0; k < 4; ++k)
  {
    const std::uint32_t p = pair.vertex[k];
    v += pair.weight[k] * Vec3{ s.vx[p], s.vy[p], s.vz[p] };
  }
  return v;
}

/// The candidates [first, last): the touching pairs into `touching`.
Repulsion repelChunk(const RepulsionPass& pass, long long first, long long last, std::vector<TouchingPair>& touching)
{
  const ClothState& s = pass.s;
  Repulsion chunk;
  touching.clear();
  for (long long k = first; k < last; ++k)
  {
    const PrimitivePair pair = pass.search.closest(static_cast<std::size_t>(k), s.x.data(), s.y.data(), s.z.data());
    if (!(pair.distance < pass.reach))
    {
      continue;
    }
    // The distance the pair could close to within the prediction step.
    const double closing = std::max(0.0, -dot(relativeVelocity(s, pair), pair.normal));
    const double predicted = std::max(0.5 * pair.distance, pair.distance - closing * pass.predictionStep);
    chunk.omegaSquaredMax = std::max(
      chunk.omegaSquaredMax, repulsionStiffness(predicted, pass.h, pass.c0) * inverseMassAlong(s, pair));
    if (pair.distance < pass.h)
    {
      touching.push_back({ pair, repulsionForce(pair.distance, pass.h, pass.c0) });
      chunk.energy += repulsionEnergy(pair.distance, pass.h, pass.c0);
      chunk.closest = std::min(chunk.closest, pair.distance);
    }
  }
  return chunk;
}

/// The pairs' forces, stiffness blocks and counts onto their vertices, in the
/// pairs' order.
void shareOut(const RepulsionPass& pass, SelfContacts& c, std::vector<double>& fx,
  std::vector<double>& fy, std::vector<double>& fz)
{
  for (const TouchingPair& t : c.touching)
  {
    const PrimitivePair& pair = t.at;
    const Vec3& n = pair.normal;
    const double k2 = repulsionStiffness(pair.distance, pass.h, pass.c0);
    for (int k = 0; k < 4; ++k)
    {
      const std::uint32_t v = pair.vertex[k];
      const double w = pair.weight[k];
      fx[v] += t.force * w * n.x;
      fy[v] += t.force * w * n.y;
      fz[v] += t.force * w * n.z;
      const double kw = k2 * w * w;
      std::array<double, 6>& block = c.stiffness[v];
      block[0] += kw * n.x * n.x;
      block[1] += kw * n.y * n.y;
      block[2] += kw * n.z * n.z;
      block[3] += kw * n.x * n.y;
      block[4] += kw * n.x * n.z;
      block[5] += kw * n.y * n.z;
      ++c.count[v];
    }
  }
}
} // namespace

SelfRepulsion addSelfRepulsion(const ClothState& s, const ModelParameters& model, double predictionStep,
  double speedMax, SelfContacts& c, std::vector<double>& fx, std::vector<double>& fy, std::vector<double>& fz)
{
  const double h = model.contact.thickness;
  // Two particles at speedMax close at most 2 speedMax per second; the look
  // ahead stops at one thickness, beyond which the pair is for the next step.
  const double lookAhead = std::min(h, 2.0 * speedMax * predictionStep);
  const RepulsionPass pass{ s, c.search, h, model.c0, h + lookAhead, predictionStep };
  c.search.findNear(s, 0.5 * pass.reach);
  const std::size_t n = s.size();
  c.count.assign(n, 0);
  c.stiffness.assign(n, std::array<double, 6>{});
  // Per chunk into lists kept from call to call (a 257 x 257 fold has 1.5
  // million touching pairs: allocating them anew was most of the pass), then
  // joined in chunk order.
  const long long candidates = static_cast<long long>(c.search.candidates());
  const long long chunks = (candidates + ParticleGrain - 1) / ParticleGrain;
  c.chunkPairs.resize(static_cast<std::size_t>(chunks));
  std::vector<Repulsion> partial(static_cast<std::size_t>(chunks));
  parallelFor(0, chunks, [&](long long k) {
    partial[static_cast<std::size_t>(k)] = repelChunk(pass, k * ParticleGrain,
      std::min(candidates, (k + 1) * ParticleGrain), c.chunkPairs[static_cast<std::size_t>(k)]);
  });
  c.touching.clear();
  Repulsion total;
  for (long long k = 0; k < chunks; ++k)
  {
    const Repulsion& b = partial[static_cast<std::size_t>(k)];
    total.energy += b.energy;
    total.omegaSquaredMax = std::max(total.omegaSquaredMax, b.omegaSquaredMax);
    total.closest = std::min(total.closest, b.closest);
    const auto& pairs = c.chunkPairs[static_cast<std::size_t>(k)];
    c.touching.insert(c.touching.end(), pairs.begin(), pairs.end());
  }
  shareOut(pass, c, fx, fy, fz);
  c.pairs = static_cast<int>(c.touching.size());
  c.closest = total.closest;
  return { total.energy, total.omegaSquaredMax };
}

void applySelfFriction(ClothState& s, const ContactParameters& contact, const SelfContacts& c, double h)
{
  const std::size_t n = s.size();
  if (c.touching.empty() || c.count.size() != n || (contact.staticFriction <= 0.0 && contact.kineticFriction <= 0.0))
  {
    return;
  }
  // Every pair at the step's end velocities (Jacobi: the changes are added
  // after all are known), its change shared between the pairs of its most
  // shared vertex, so that they cannot overshoot together.
  std::vector<Vec3> dv(n);
  for (const TouchingPair& t : c.touching)
  {
    const PrimitivePair& pair = t.at;
    const double inverseMass = inverseMassAlong(s, pair);
    if (!(inverseMass > 0.0))
    {
      continue;
    }
    const Vec3 relative = relativeVelocity(s, pair);
    const Vec3 vt = relative - dot(relative, pair.normal) * pair.normal;
    const double slip = norm(vt);
    // The change of relative velocity the repulsion's impulse h |F| can buy.
    const double budget = h * t.force * inverseMass;
    Vec3 change{};
    if (slip <= contact.staticFriction * budget)
    {
      change = -1.0 * vt;
    }
    else if (slip > 0.0)
    {
      change = (-contact.kineticFriction * budget / slip) * vt;
    }
    std::uint32_t shared = 1;
    for (std::uint32_t v : pair.vertex)
    {
      shared = std::max(shared, c.count[v]);
    }
    // The impulse J along -vt with sum(w_k dv_k) = change: dv_k = w_k / m_k J.
    for (int k = 0; k < 4; ++k)
    {
      const std::uint32_t v = pair.vertex[k];
      if (!s.pinned[v])
      {
        dv[v] += (pair.weight[k] / (s.mass[v] * inverseMass * shared)) * change;
      }
    }
  }
  parallelFor(0, static_cast<long long>(n), [&](long long k) {
    const std::size_t p = static_cast<std::size_t>(k);
    s.vx[p] += dv[p].x;
    s.vy[p] += dv[p].y;
    s.vz[p] += dv[p].z;
    s.x[p] += h * dv[p].x;
    s.y[p] += h * dv[p].y;
    s.z[p] += h * dv[p].z;
  }, ParticleGrain);
}

} // namespace cloth
