// The thread pool behind parallelFor (Parallel.h): helpers that spin briefly,
// then sleep; chunks claimed from an atomic counter by whoever is running.
#include "Parallel.h"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace cloth
{

namespace
{

inline void cpuRelax()
{
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

/// How long an idle helper keeps polling for the next job before it sleeps:
/// long enough to catch the next loop of the same step (microseconds apart),
/// short enough that an idle pool does not hold a core someone else needs.
constexpr std::chrono::microseconds HelperSpin{ 50 };

int defaultThreadCount()
{
  if (const char* env = std::getenv("OMP_NUM_THREADS"))
  {
    char* end = nullptr;
    const long value = std::strtol(env, &end, 10);
    if (end != env && value > 0)
    {
      return static_cast<int>(value < MaxThreads ? value : MaxThreads);
    }
  }
  // The cores this process may run on (a container's or taskset's limit).
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof(set), &set) == 0 && CPU_COUNT(&set) > 0)
  {
    return CPU_COUNT(&set);
  }
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? static_cast<int>(cores) : 1;
}

struct Job
{
  void (*call)(void*, long long) = nullptr;
  void* body = nullptr;
  long long chunks = 0;
  int helpers = 0; // helpers 0 .. helpers - 1 take part
  std::atomic<long long> next{ 0 };
  std::atomic<long long> done{ 0 };
  std::mutex errorMutex;
  std::exception_ptr error;
};

thread_local bool insideChunk = false;

/// Claims and runs chunks of `job` until none is left.
void work(Job& job)
{
  insideChunk = true;
  for (;;)
  {
    const long long chunk = job.next.fetch_add(1, std::memory_order_relaxed);
    if (chunk >= job.chunks)
    {
      break;
    }
    try
    {
      job.call(job.body, chunk);
    }
    catch (...)
    {
      std::lock_guard<std::mutex> lock(job.errorMutex);
      if (!job.error)
      {
        job.error = std::current_exception();
      }
    }
    job.done.fetch_add(1, std::memory_order_release);
  }
  insideChunk = false;
}

class Pool
{
public:
  static Pool& instance()
  {
    static Pool pool;
    return pool;
  }

  ~Pool()
  {
    {
      std::lock_guard<std::mutex> lock(Mutex);
      Stopping = true;
      Generation.fetch_add(1);
    }
    Wake.notify_all();
    for (std::thread& helper : Helpers)
    {
      helper.join();
    }
  }

  void setThreads(int threads) { Threads.store(threads < 1 ? 1 : threads); }
  int threads() const { return Threads.load(); }

  void run(long long chunks, void (*call)(void*, long long), void* body)
  {
    const int threads = Threads.load();
    std::unique_lock<std::mutex> caller(CallerMutex, std::defer_lock);
    if (threads <= 1 || chunks <= 1 || insideChunk || !caller.try_lock())
    {
      for (long long chunk = 0; chunk < chunks; ++chunk)
      {
        call(body, chunk);
      }
      return;
    }
    auto job = std::make_shared<Job>();
    job->call = call;
    job->body = body;
    job->chunks = chunks;
    job->helpers = threads - 1;
    bool notify = false;
    {
      std::lock_guard<std::mutex> lock(Mutex);
      startHelpers(job->helpers);
      job->helpers = std::min(job->helpers, static_cast<int>(Helpers.size()));
      Current = job;
      Generation.fetch_add(1, std::memory_order_release);
      notify = Sleepers > 0;
    }
    if (notify)
    {
      Wake.notify_all();
    }
    work(*job);
    // Only chunks that a running thread has claimed are left: wait for them,
    // giving the core away in case that thread is waiting for it.
    for (int spin = 0; job->done.load(std::memory_order_acquire) < chunks; ++spin)
    {
      if (spin < 256)
      {
        cpuRelax();
      }
      else
      {
        std::this_thread::yield();
      }
    }
    {
      std::lock_guard<std::mutex> lock(Mutex);
      Current.reset();
    }
    if (job->error)
    {
      std::rethrow_exception(job->error);
    }
  }

private:
  Pool() { Threads.store(defaultThreadCount()); }

  /// Starts helpers until there are `wanted` (Mutex held). When the system
  /// refuses a thread (its limit on threads or memory), the pool keeps those
  /// it has: a run on fewer threads gives the same result.
  void startHelpers(int wanted)
  {
    while (static_cast<int>(Helpers.size()) < wanted)
    {
      const int index = static_cast<int>(Helpers.size());
      try
      {
        Helpers.emplace_back([this, index] { helperLoop(index); });
      }
      catch (const std::system_error&)
      {
        return;
      }
    }
  }

  void helperLoop(int index)
  {
    unsigned long long seen = 0;
    for (;;)
    {
      const auto start = std::chrono::steady_clock::now();
      for (int spin = 0; Generation.load(std::memory_order_acquire) == seen; ++spin)
      {
        cpuRelax();
        if ((spin & 63) == 63 && std::chrono::steady_clock::now() - start > HelperSpin)
        {
          break;
        }
      }
      std::shared_ptr<Job> job;
      {
        std::unique_lock<std::mutex> lock(Mutex);
        if (Generation.load() == seen && !Stopping)
        {
          ++Sleepers;
          Wake.wait(lock, [&] { return Generation.load() != seen || Stopping; });
          --Sleepers;
        }
        if (Stopping)
        {
          return;
        }
        seen = Generation.load();
        job = Current;
      }
      if (job && index < job->helpers)
      {
        work(*job);
      }
    }
  }

  std::atomic<int> Threads{ 1 };
  std::mutex CallerMutex; // one caller uses the pool at a time; others run serially
  std::mutex Mutex;       // guards Helpers, Current, Sleepers, Stopping
  std::condition_variable Wake;
  std::vector<std::thread> Helpers;
  std::shared_ptr<Job> Current;
  std::atomic<unsigned long long> Generation{ 0 };
  int Sleepers = 0;
  bool Stopping = false;
};

} // namespace

void setThreadCount(int threads)
{
  if (threads < 1 || threads > MaxThreads)
  {
    throw std::invalid_argument("the thread count must be between 1 and " + std::to_string(MaxThreads) +
      " (got " + std::to_string(threads) + "; this machine has " +
      std::to_string(std::thread::hardware_concurrency()) + " cores)");
  }
  Pool::instance().setThreads(threads);
}

int threadCount()
{
  return Pool::instance().threads();
}

namespace detail
{
void runChunks(long long chunks, void (*call)(void*, long long), void* body)
{
  Pool::instance().run(chunks, call, body);
}
} // namespace detail

} // namespace cloth
