// The threads of Core: a small persistent pool behind parallelFor and
// parallelReduce, in place of OpenMP.
//
// Why not OpenMP: libgomp's threads spin for about 300 000 pause instructions
// (milliseconds) at every barrier and after every parallel region before they
// sleep. When two runs share the cores, a thread that spins holds a core that
// the other run's thread needs, and every step of both crosses several
// barriers: a 33 x 33 run took 70x longer beside another run. Here:
//   - the caller takes part and work is claimed in chunks, so a helper that is
//     not scheduled simply does no chunk: the caller never waits for a thread
//     that has not started, only for a chunk that is being worked on;
//   - helpers spin only briefly (about 50 us) and then block on a condition
//     variable, so an idle pool gives its cores back at once.
// Chunks are fixed by the range and the grain, never by the thread count, and
// parallelReduce combines the chunks' results in chunk order: results are
// bit-identical for any number of threads.
#pragma once

#include <vector>

namespace cloth
{

/// The most threads Core's loops accept: far beyond any core count a run
/// gains from, short of what starting them would exhaust (each helper reserves
/// a stack; 100000 of them failed to start).
constexpr int MaxThreads = 1024;

/// Sets how many threads Core's loops use (the caller and threads - 1 helpers),
/// 1 .. MaxThreads (std::invalid_argument beyond). The default is the
/// OMP_NUM_THREADS environment variable if it is a positive number (capped at
/// MaxThreads), else the number of cores. Where the system refuses to start
/// a helper, the loops run on those that started.
void setThreadCount(int threads);
int threadCount();

/// Indices per chunk of the loops over particles: enough work (microseconds)
/// to outweigh claiming the chunk, few enough chunks per loop to share out.
constexpr long long ParticleGrain = 1024;

namespace detail
{
/// Runs call(body, chunk) for chunk in [0, chunks) on the pool; returns when all
/// have run. Serial when the pool has one thread, when called from inside a
/// chunk, or while another caller holds the pool.
void runChunks(long long chunks, void (*call)(void*, long long), void* body);
} // namespace detail

/// body(i) for every i in [begin, end), in chunks of `grain` consecutive indices
/// that run in parallel. body must not write memory another index writes.
template <class Body>
void parallelFor(long long begin, long long end, Body&& body, long long grain = 1)
{
  if (end <= begin)
  {
    return;
  }
  grain = grain < 1 ? 1 : grain;
  struct Range
  {
    Body* body;
    long long begin, end, grain;
  } range{ &body, begin, end, grain };
  const long long chunks = (end - begin + grain - 1) / grain;
  detail::runChunks(chunks,
    [](void* r, long long chunk) {
      const Range& range = *static_cast<Range*>(r);
      const long long first = range.begin + chunk * range.grain;
      const long long last = first + range.grain < range.end ? first + range.grain : range.end;
      for (long long i = first; i < last; ++i)
      {
        (*range.body)(i);
      }
    },
    &range);
}

/// body(first, last) -> T for each chunk [first, last) of `grain` indices of
/// [begin, end), in parallel; the chunks' values are then folded with
/// combine(T, T) in chunk order, starting from `identity`.
template <class T, class Body, class Combine>
T parallelReduce(long long begin, long long end, long long grain, T identity, Body&& body, Combine&& combine)
{
  if (end <= begin)
  {
    return identity;
  }
  grain = grain < 1 ? 1 : grain;
  const long long chunks = (end - begin + grain - 1) / grain;
  std::vector<T> partial(static_cast<std::size_t>(chunks), identity);
  parallelFor(0, chunks, [&](long long chunk) {
    const long long first = begin + chunk * grain;
    const long long last = first + grain < end ? first + grain : end;
    partial[static_cast<std::size_t>(chunk)] = body(first, last);
  });
  T result = identity;
  for (const T& value : partial)
  {
    result = combine(result, value);
  }
  return result;
}

} // namespace cloth
