/**
 * @file Parallel.h
 * @brief Independent tasks on the machine's cores (std::thread; the core stays free of VTK's SMP back ends).
 *
 * Determinism is the caller's: each task must write only its own results, so that the outcome does not depend
 * on which thread ran it or when.
 */
#ifndef PolycubeHex_Parallel_h
#define PolycubeHex_Parallel_h

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace polycubehex
{

namespace detail
{
// How many computations of this process run side by side (CoreShare), each calling ParallelFor.
inline std::atomic<int> SideBySideComputations{ 0 };
} // namespace detail

/// Held by each of several computations that run at once on their own threads (the polycube's two passes):
/// while k of them hold one, each ParallelFor gets 1/k of the cores, since more threads than cores would only
/// take turns on them. Results never depend on it (see above), only the time does.
class CoreShare
{
public:
  CoreShare() { ++detail::SideBySideComputations; }
  ~CoreShare() { --detail::SideBySideComputations; }
  CoreShare(const CoreShare&) = delete;
  CoreShare& operator=(const CoreShare&) = delete;
};

/// Calls task(i) for i in [0, n), on up to std::thread::hardware_concurrency() threads (shared, see CoreShare),
/// and rethrows the first exception a task threw once all have finished.
template <typename Task>
void ParallelFor(int n, const Task& task)
{
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = std::min(n, std::max(1, cores / std::max(1, detail::SideBySideComputations.load())));
  if (threads <= 1)
  {
    for (int i = 0; i < n; ++i)
    {
      task(i);
    }
    return;
  }
  std::atomic<int> next(0);
  std::vector<std::exception_ptr> errors(threads);
  auto work = [&](int worker) {
    try
    {
      for (int i = next++; i < n; i = next++)
      {
        task(i);
      }
    }
    catch (...)
    {
      errors[worker] = std::current_exception();
      next = n;
    }
  };
  std::vector<std::thread> pool;
  for (int worker = 1; worker < threads; ++worker)
  {
    pool.emplace_back(work, worker);
  }
  work(0);
  for (std::thread& thread : pool)
  {
    thread.join();
  }
  for (const std::exception_ptr& error : errors)
  {
    if (error)
    {
      std::rethrow_exception(error);
    }
  }
}

/// Calls task(i) for i in [0, n) in chunks of `chunkSize` consecutive indices, the chunks in parallel. The
/// chunking depends on n only, not on the number of threads, so per-chunk partial results combined in chunk
/// order are the same on any machine.
template <typename Task>
void ParallelForChunks(int n, int chunkSize, const Task& task)
{
  ParallelFor((n + chunkSize - 1) / chunkSize, [&](int chunk) {
    const int end = std::min(n, (chunk + 1) * chunkSize);
    for (int i = chunk * chunkSize; i < end; ++i)
    {
      task(i);
    }
  });
}

} // namespace polycubehex

#endif
