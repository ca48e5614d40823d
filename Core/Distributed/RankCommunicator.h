// The communication a distributed cloth needs (HaloExchange.h), as an interface
// Core can be built without MPI or VTK against: the plugin implements it with
// ParaView's vtkMultiProcessController, the tests with threads of one process.
#pragma once

#include <vector>

namespace cloth
{

class RankCommunicator
{
public:
  virtual ~RankCommunicator() = default;

  /// This process's rank in [0, size()).
  virtual int rank() const = 0;
  /// How many ranks take part.
  virtual int size() const = 0;

  /// Sends `send` to rank `peer` and receives into `receive` (already sized)
  /// what that rank sends back in its matching call: the two ranks call it with
  /// each other, with equal sizes. Must not deadlock whichever of the two
  /// calls first.
  virtual void exchange(int peer, const std::vector<double>& send, std::vector<double>& receive) = 0;

  /// Element-wise maximum (sum) of `count` values over all ranks, in place;
  /// every rank gets the same result.
  virtual void allReduceMax(double* values, int count) = 0;
  virtual void allReduceSum(double* values, int count) = 0;
};

} // namespace cloth
