// Ranks of a distributed run as threads of one process, for the Core tests of
// the distributed cloth (HaloExchange.h): a RankCommunicator over shared
// mailboxes, and runOnRanks, which runs a body once per rank and rethrows the
// first rank's failure (the other ranks, blocked on it, are released).
#pragma once

#include "RankCommunicator.h"

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace cloth
{
namespace fixtures
{

/// What a rank released by another's failure throws.
constexpr const char* AbortEcho = "another rank failed";

/// What the ranks share: a mailbox per (sender, receiver), and the slots of
/// the reductions with a barrier.
class InProcessWorld
{
public:
  explicit InProcessWorld(int ranks)
    : Ranks(ranks)
    , Slots(static_cast<std::size_t>(ranks))
  {
  }

  int size() const { return Ranks; }

  void send(int from, int to, std::vector<double> values)
  {
    std::lock_guard<std::mutex> lock(Mutex);
    Mail[{ from, to }].push_back(std::move(values));
    Changed.notify_all();
  }

  std::vector<double> receive(int from, int to)
  {
    std::unique_lock<std::mutex> lock(Mutex);
    auto& box = Mail[{ from, to }];
    Changed.wait(lock, [&] { return Aborted || !box.empty(); });
    throwIfAborted();
    std::vector<double> values = std::move(box.front());
    box.pop_front();
    return values;
  }

  /// Element-wise reduction in rank order (the same result on every rank).
  void allReduce(int rank, double* values, int count, bool maximum)
  {
    std::unique_lock<std::mutex> lock(Mutex);
    Slots[static_cast<std::size_t>(rank)].assign(values, values + count);
    waitForAll(lock);
    for (int k = 0; k < count; ++k)
    {
      double result = Slots[0][static_cast<std::size_t>(k)];
      for (int r = 1; r < Ranks; ++r)
      {
        const double v = Slots[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)];
        result = maximum ? (v > result ? v : result) : result + v;
      }
      values[k] = result;
    }
    waitForAll(lock); // nobody overwrites a slot before all have read
  }

  /// Releases every rank waiting here (a rank failed).
  void abort()
  {
    std::lock_guard<std::mutex> lock(Mutex);
    Aborted = true;
    Changed.notify_all();
  }

private:
  void waitForAll(std::unique_lock<std::mutex>& lock)
  {
    const long long generation = Generation;
    if (++Arrived == Ranks)
    {
      Arrived = 0;
      ++Generation;
      Changed.notify_all();
    }
    else
    {
      Changed.wait(lock, [&] { return Aborted || Generation != generation; });
    }
    throwIfAborted();
  }

  void throwIfAborted() const
  {
    if (Aborted)
    {
      throw std::runtime_error(AbortEcho);
    }
  }

  const int Ranks;
  std::mutex Mutex;
  std::condition_variable Changed;
  std::map<std::pair<int, int>, std::deque<std::vector<double>>> Mail;
  std::vector<std::vector<double>> Slots;
  int Arrived = 0;
  long long Generation = 0;
  bool Aborted = false;
};

/// One rank's view of the world. Sends never block, so an exchange cannot
/// deadlock.
class InProcessCommunicator : public RankCommunicator
{
public:
  InProcessCommunicator(std::shared_ptr<InProcessWorld> world, int rank)
    : World(std::move(world))
    , Rank(rank)
  {
  }

  int rank() const override { return Rank; }
  int size() const override { return World->size(); }

  void exchange(int peer, const std::vector<double>& send, std::vector<double>& receive) override
  {
    World->send(Rank, peer, send);
    std::vector<double> got = World->receive(peer, Rank);
    if (got.size() != receive.size())
    {
      throw std::runtime_error("an exchange of unequal sizes");
    }
    receive = std::move(got);
  }
  void allReduceMax(double* values, int count) override { World->allReduce(Rank, values, count, true); }
  void allReduceSum(double* values, int count) override { World->allReduce(Rank, values, count, false); }

private:
  std::shared_ptr<InProcessWorld> World;
  int Rank;
};

/// body(communicator) on `ranks` threads, one per rank; rethrows the first
/// exception a rank threw.
inline void runOnRanks(int ranks, const std::function<void(std::shared_ptr<RankCommunicator>)>& body,
  const std::function<std::shared_ptr<RankCommunicator>(std::shared_ptr<RankCommunicator>)>& wrap = {})
{
  auto world = std::make_shared<InProcessWorld>(ranks);
  std::vector<std::exception_ptr> failures(static_cast<std::size_t>(ranks));
  std::vector<std::thread> threads;
  for (int r = 0; r < ranks; ++r)
  {
    threads.emplace_back([&, r] {
      try
      {
        std::shared_ptr<RankCommunicator> communicator = std::make_shared<InProcessCommunicator>(world, r);
        body(wrap ? wrap(communicator) : communicator);
      }
      catch (...)
      {
        failures[static_cast<std::size_t>(r)] = std::current_exception();
        world->abort();
      }
    });
  }
  for (auto& t : threads)
  {
    t.join();
  }
  // A rank's own failure, before the echoes of the ranks it released.
  auto echo = [](const std::exception_ptr& failure) {
    try
    {
      std::rethrow_exception(failure);
    }
    catch (const std::runtime_error& e)
    {
      return std::string(e.what()) == AbortEcho;
    }
    catch (...)
    {
      return false;
    }
  };
  for (int pass = 0; pass < 2; ++pass)
  {
    for (const auto& failure : failures)
    {
      if (failure && (pass == 1 || !echo(failure)))
      {
        std::rethrow_exception(failure);
      }
    }
  }
}

} // namespace fixtures
} // namespace cloth
