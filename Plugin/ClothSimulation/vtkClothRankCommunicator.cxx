// Halo exchange and reductions of a distributed cloth through vtkMultiProcessController.
#include "vtkClothRankCommunicator.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"

#include <stdexcept>
#include <string>

vtkClothRankCommunicator::vtkClothRankCommunicator(vtkMultiProcessController* controller)
  : Controller(controller)
{
  if (!controller)
  {
    throw std::invalid_argument("a distributed cloth needs ParaView's process controller (none is set)");
  }
}

int vtkClothRankCommunicator::rank() const
{
  return this->Controller->GetLocalProcessId();
}

int vtkClothRankCommunicator::size() const
{
  return this->Controller->GetNumberOfProcesses();
}

void vtkClothRankCommunicator::exchange(int peer, const std::vector<double>& send, std::vector<double>& receive)
{
  // Send is blocking (MPI_Send may wait for its receive): the lower rank of
  // the pair sends first, the higher receives first, so the pair never waits
  // on each other.
  const vtkIdType count = static_cast<vtkIdType>(send.size());
  auto sendAll = [&] {
    if (!this->Controller->Send(send.data(), count, peer, HaloTag))
    {
      throw std::runtime_error("sending the cloth's halo rows to rank " + std::to_string(peer) + " failed");
    }
  };
  auto receiveAll = [&] {
    if (!this->Controller->Receive(receive.data(), static_cast<vtkIdType>(receive.size()), peer, HaloTag))
    {
      throw std::runtime_error("receiving the cloth's halo rows from rank " + std::to_string(peer) + " failed");
    }
  };
  if (this->rank() < peer)
  {
    sendAll();
    receiveAll();
  }
  else
  {
    receiveAll();
    sendAll();
  }
}

void vtkClothRankCommunicator::allReduceMax(double* values, int count)
{
  std::vector<double> mine(values, values + count);
  this->Controller->AllReduce(mine.data(), values, count, vtkCommunicator::MAX_OP);
}

void vtkClothRankCommunicator::allReduceSum(double* values, int count)
{
  std::vector<double> mine(values, values + count);
  this->Controller->AllReduce(mine.data(), values, count, vtkCommunicator::SUM_OP);
}
