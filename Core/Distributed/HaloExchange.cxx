// The halo of a distributed cloth: slicing the rows, exchanging them, reducing
// the summary.
#include "HaloExchange.h"

#include <algorithm>
#include <stdexcept>

namespace cloth
{

namespace
{
/// Elements [first * perParticle, (first + count) * perParticle) of a
/// per-particle array; an empty array (a feature the run does not use) stays
/// empty.
template <class T>
std::vector<T> sliceParticles(const std::vector<T>& whole, std::size_t first, std::size_t count, std::size_t perParticle = 1)
{
  if (whole.empty())
  {
    return {};
  }
  const auto begin = whole.begin() + static_cast<std::ptrdiff_t>(first * perParticle);
  return std::vector<T>(begin, begin + static_cast<std::ptrdiff_t>(count * perParticle));
}
} // namespace

HaloExchange::HaloExchange(std::shared_ptr<RankCommunicator> communicator, int nx, int ny, int halo)
  : Communicator(std::move(communicator))
{
  if (!Communicator)
  {
    throw std::invalid_argument("a distributed cloth needs a communicator (null)");
  }
  Piece = clothPiece(Communicator->rank(), Communicator->size(), nx, ny, halo);
}

std::size_t HaloExchange::localParticles() const
{
  return static_cast<std::size_t>(Piece.local.count()) * static_cast<std::size_t>(Piece.nx);
}

ClothState HaloExchange::localState(const ClothState& whole) const
{
  if (whole.grid.nx != Piece.nx || whole.grid.ny != Piece.ny)
  {
    throw std::invalid_argument("the cloth's grid is not the one the distributed run was split for");
  }
  const std::size_t first = whole.grid.index(Piece.local.first, 0);
  const std::size_t n = localParticles();
  ClothState s;
  s.grid = whole.grid;
  s.grid.ny = Piece.local.count();
  // Every per-particle array of ClothState (the hysteresis ones hold one
  // value per hinge centre, four per particle for the quadrants).
  using Values = std::vector<double> ClothState::*;
  using Flags = std::vector<std::uint8_t> ClothState::*;
  for (Values v : { &ClothState::x, &ClothState::y, &ClothState::z, &ClothState::vx, &ClothState::vy, &ClothState::vz,
         &ClothState::mass, &ClothState::weftBranch, &ClothState::warpBranch, &ClothState::weftCurvatureSeen,
         &ClothState::warpCurvatureSeen })
  {
    s.*v = sliceParticles(whole.*v, first, n);
  }
  for (Values v : { &ClothState::quadrantBranch, &ClothState::quadrantAngleSeen })
  {
    s.*v = sliceParticles(whole.*v, first, n, 4);
  }
  for (Flags f : { &ClothState::pinned, &ClothState::present })
  {
    s.*f = sliceParticles(whole.*f, first, n);
  }
  s.time = whole.time;
  s.stepCount = whole.stepCount;
  s.lastTimeStep = whole.lastTimeStep;
  s.ownedRowFirst = Piece.haloBelow();
  s.ownedRowLast = Piece.haloBelow() + Piece.owned.count();
  return s;
}

void HaloExchange::exchangeMotion(ClothState& s)
{
  if (s.size() != localParticles())
  {
    throw std::invalid_argument("the state is not this rank's rows of the cloth");
  }
  exchangeRows({ s.x.data(), s.y.data(), s.z.data(), s.vx.data(), s.vy.data(), s.vz.data() });
  ++Traffic.haloExchanges;
}

void HaloExchange::exchangeRows(const std::vector<double*>& fields)
{
  // The lower side first on every rank: with blocking sends, rank r + 1
  // answers r before it turns to r + 2, so the chain never waits in a circle.
  exchangeSide(-1, fields);
  exchangeSide(+1, fields);
}

void HaloExchange::exchangeResults(ClothState& s, ForceField& f, ContactField& contacts)
{
  const std::size_t n = localParticles();
  if (s.size() != n || f.fx.size() != n)
  {
    throw std::invalid_argument("the state and forces are not this rank's rows of the cloth");
  }
  // The flags travel as doubles (0 or 1, exact), with the rest in one message.
  std::vector<double> touched(n, 0.0);
  const bool withContacts = contacts.contact.size() == n;
  if (withContacts)
  {
    std::copy(contacts.contact.begin(), contacts.contact.end(), touched.begin());
  }
  exchangeRows({ s.vx.data(), s.vy.data(), s.vz.data(), f.fx.data(), f.fy.data(), f.fz.data(), f.strain.data(),
    f.weftCurvature.data(), f.warpCurvature.data(), f.shearAngle.data(), touched.data() });
  if (withContacts)
  {
    std::transform(touched.begin(), touched.end(), contacts.contact.begin(),
      [](double t) { return static_cast<std::uint8_t>(t != 0.0); });
  }
}

void HaloExchange::exchangeSide(int side, const std::vector<double*>& fields)
{
  const int rows = side < 0 ? Piece.haloBelow() : Piece.haloAbove();
  if (rows == 0 || Piece.pieces == 1)
  {
    return;
  }
  // Rows as rows of the local state: the owned rows next to the neighbour,
  // and the halo rows of its that lie beyond them.
  const int ownedFirst = Piece.owned.first - Piece.local.first;
  const int ownedLast = Piece.owned.last - Piece.local.first;
  const int sendFirst = side < 0 ? ownedFirst : ownedLast - rows;
  const int receiveFirst = side < 0 ? 0 : ownedLast;
  const std::size_t nx = static_cast<std::size_t>(Piece.nx);
  const std::size_t perField = static_cast<std::size_t>(rows) * nx;
  SendBuffer.resize(perField * fields.size());
  ReceiveBuffer.resize(SendBuffer.size());
  for (std::size_t f = 0; f < fields.size(); ++f)
  {
    const double* from = fields[f] + static_cast<std::size_t>(sendFirst) * nx;
    std::copy(from, from + perField, SendBuffer.begin() + static_cast<std::ptrdiff_t>(f * perField));
  }
  Communicator->exchange(Piece.piece + side, SendBuffer, ReceiveBuffer);
  Traffic.bytesSent += static_cast<long long>(SendBuffer.size() * sizeof(double));
  ++Traffic.messages;
  for (std::size_t f = 0; f < fields.size(); ++f)
  {
    const auto from = ReceiveBuffer.begin() + static_cast<std::ptrdiff_t>(f * perField);
    std::copy(from, from + static_cast<std::ptrdiff_t>(perField), fields[f] + static_cast<std::size_t>(receiveFirst) * nx);
  }
}

namespace
{
/// The number of flags set among the owned particles of this rank.
int ownedFlags(const ClothState& local, const std::vector<std::uint8_t>& flags)
{
  if (flags.size() != local.size())
  {
    return 0;
  }
  return static_cast<int>(std::count_if(flags.begin() + static_cast<std::ptrdiff_t>(local.ownedBegin()),
    flags.begin() + static_cast<std::ptrdiff_t>(local.ownedEnd()), [](std::uint8_t f) { return f != 0; }));
}
} // namespace

bool HaloExchange::reduce(const ClothState& local, ForceSummary& summary, ContactField& contactField, bool stopRequested)
{
  ++Traffic.reductions;
  if (Piece.pieces == 1)
  {
    return stopRequested;
  }
  const int contacts = ownedFlags(local, contactField.contact);
  // Every bound of the step (AdaptiveTimeStep.h) reads one of these: a
  // maximum left out would let the ranks take different steps.
  double maxima[] = { summary.omegaSquaredMax, summary.speedMax, summary.accelerationMax, summary.dampingRateMax,
    summary.strainMax, summary.finite ? 0.0 : 1.0, stopRequested ? 1.0 : 0.0 };
  constexpr int MaximaCount = static_cast<int>(sizeof maxima / sizeof maxima[0]);
  Communicator->allReduceMax(maxima, MaximaCount);
  double sums[] = { summary.stretchEnergy, summary.bendingEnergy, summary.shearEnergy, summary.repulsionEnergy,
    summary.gravityEnergy, summary.kineticEnergy, static_cast<double>(contacts) };
  Communicator->allReduceSum(sums, 7);
  summary.omegaSquaredMax = maxima[0];
  summary.speedMax = maxima[1];
  summary.accelerationMax = maxima[2];
  summary.dampingRateMax = maxima[3];
  summary.strainMax = maxima[4];
  summary.finite = maxima[5] == 0.0;
  summary.stretchEnergy = sums[0];
  summary.bendingEnergy = sums[1];
  summary.shearEnergy = sums[2];
  summary.repulsionEnergy = sums[3];
  summary.gravityEnergy = sums[4];
  summary.kineticEnergy = sums[5];
  contactField.contacts = static_cast<int>(sums[6]);
  return maxima[6] != 0.0;
}

int HaloExchange::countOwned(const ClothState& local, const std::vector<std::uint8_t>& flags)
{
  double count = ownedFlags(local, flags);
  if (Piece.pieces > 1)
  {
    Communicator->allReduceSum(&count, 1);
  }
  return static_cast<int>(count);
}

double HaloExchange::maximum(double value)
{
  if (Piece.pieces > 1)
  {
    Communicator->allReduceMax(&value, 1);
  }
  return value;
}

} // namespace cloth
