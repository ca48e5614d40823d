// A distributed cloth (explicit integrators): the grid's rows split across the
// ranks (RowPartition.h), each rank holding its own rows and ForceStencilRows of
// each neighbour's, a halo whose positions and velocities are copied from their
// owners whenever the forces are about to be evaluated. The assembly gathers
// (ForceAssembly.h), so with those copies the forces on a rank's own particles,
// and every hysteresis branch within one row of them, are bit for bit those of
// a single process; the step bound is a maximum over the ranks (exact), so all
// ranks take the serial run's steps. Energies are sums over the ranks: equal to
// the serial run's within round-off.
#pragma once

#include "ClothState.h"
#include "ForceAssembly.h"
#include "ObstacleContact.h"
#include "RankCommunicator.h"
#include "RowPartition.h"

#include <memory>
#include <vector>

namespace cloth
{

/// What the exchanges cost: counted on each rank for what it sends.
struct HaloTraffic
{
  long long bytesSent = 0;     // halo rows sent to the neighbours
  long long messages = 0;      // halo messages sent
  long long haloExchanges = 0; // calls of exchangeMotion
  long long reductions = 0;    // calls of reduce
};

class HaloExchange
{
public:
  /// Rank communicator.rank() of communicator.size() on a grid of nx x ny
  /// particles (std::invalid_argument as clothPiece when it cannot be split).
  HaloExchange(std::shared_ptr<RankCommunicator> communicator, int nx, int ny, int halo = ForceStencilRows);

  const ClothPiece& piece() const { return Piece; }
  int rank() const { return Piece.piece; }
  int ranks() const { return Piece.pieces; }

  /// This rank's rows (ClothPiece::local) of the whole cloth's state, its own
  /// marked (ClothState::ownedRowFirst), with the time and counters.
  ClothState localState(const ClothState& whole) const;

  /// The halo rows' positions and velocities from their owners.
  void exchangeMotion(ClothState& local);

  /// The halo rows of per-particle arrays of the local rows (each
  /// localParticles() long) from their owners.
  void exchangeRows(const std::vector<double*>& fields);

  /// The halo rows of what a front end outputs per particle from their owners:
  /// velocities, forces, strains, curvatures, shear angles and contact flags
  /// (the step needs none of them, and leaves them incomplete in the halo).
  void exchangeResults(ClothState& local, ForceField& forces, ContactField& contacts);

  /// The summary of the owned rows and the count of owned particles in
  /// contact, into those of the whole cloth, the same on every rank: maxima
  /// exact, sums (energies) within round-off of a single process's.
  /// stopRequested: this rank's vote to stop; returns whether any rank voted.
  bool reduce(const ClothState& local, ForceSummary& summary, ContactField& contacts, bool stopRequested = false);

  /// The number of flags set among the owned particles, summed over the ranks.
  int countOwned(const ClothState& local, const std::vector<std::uint8_t>& flags);

  /// The largest of the ranks' values.
  double maximum(double value);

  const HaloTraffic& traffic() const { return Traffic; }

private:
  std::size_t localParticles() const;
  /// With the rank below (-1) or above (+1), when there is one: sends the
  /// owned rows next to it, receives its rows into the halo on that side.
  void exchangeSide(int side, const std::vector<double*>& fields);

  std::shared_ptr<RankCommunicator> Communicator;
  ClothPiece Piece;
  std::vector<double> SendBuffer, ReceiveBuffer;
  HaloTraffic Traffic;
};

} // namespace cloth
