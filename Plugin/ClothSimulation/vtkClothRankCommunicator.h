// The communication of a distributed cloth (Core's RankCommunicator.h) over
// ParaView's MPI controller, vtkMultiProcessController: the halo rows as
// Send/Receive pairs, the reductions as AllReduce. Not wrapped.
#ifndef vtkClothRankCommunicator_h
#define vtkClothRankCommunicator_h

#include "RankCommunicator.h"

#include "vtkSmartPointer.h"

class vtkMultiProcessController;

class vtkClothRankCommunicator : public cloth::RankCommunicator
{
public:
  /// Every process of `controller` takes part (each must build one).
  explicit vtkClothRankCommunicator(vtkMultiProcessController* controller);

  int rank() const override;
  int size() const override;
  void exchange(int peer, const std::vector<double>& send, std::vector<double>& receive) override;
  void allReduceMax(double* values, int count) override;
  void allReduceSum(double* values, int count) override;

  /// The tag of the halo messages, apart from ParaView's own.
  static constexpr int HaloTag = 17170;

private:
  vtkSmartPointer<vtkMultiProcessController> Controller;
};

#endif
