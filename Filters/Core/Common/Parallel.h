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
#include <condition_variable>
#include <exception>
#include <mutex>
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

namespace detail
{
// How many threads `tasks` independent tasks get: the cores shared among the computations side by side.
inline int ThreadsFor(int tasks)
{
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::min(tasks, std::max(1, cores / std::max(1, SideBySideComputations.load())));
}

// Runs work(worker) for worker in [0, threads), the first on this thread, and rethrows the first exception that
// a worker caught and stored in errors[worker] once all have finished.
template <typename Work>
void RunWorkers(int threads, std::vector<std::exception_ptr>& errors, const Work& work)
{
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
} // namespace detail

/// Calls task(i) for i in [0, n), on up to std::thread::hardware_concurrency() threads (shared, see CoreShare),
/// and rethrows the first exception a task threw once all have finished.
template <typename Task>
void ParallelFor(int n, const Task& task)
{
  const int threads = detail::ThreadsFor(n);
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
  detail::RunWorkers(threads, errors, [&](int worker) {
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
  });
}

/// Calls task(step, i) for every chain i in [0, n) and step in [0, steps), each step of a chain after the one
/// before it, on up to std::thread::hardware_concurrency() threads (shared, see CoreShare); rethrows the first
/// exception a task threw once all have finished. The steps of different chains interleave: three chains of two
/// steps keep two cores busy, where three whole chains would leave one core alone with the third.
template <typename Task>
void ParallelChains(int n, int steps, const Task& task)
{
  const int total = n * steps;
  const int threads = detail::ThreadsFor(total);
  if (threads <= 1)
  {
    for (int k = 0; k < total; ++k)
    {
      task(k / n, k % n);
    }
    return;
  }
  // Tasks are handed out step by step (k = step · n + i), so the step a task waits for was handed out before it:
  // to a thread that is running it, or waiting for one handed out earlier still.
  std::atomic<int> next(0);
  std::mutex mutex;
  std::condition_variable stepDone;
  std::vector<int> stepsDone(n, 0);
  bool failed = false;
  std::vector<std::exception_ptr> errors(threads);
  detail::RunWorkers(threads, errors, [&](int worker) {
    try
    {
      for (int k = next++; k < total; k = next++)
      {
        const int step = k / n, chain = k % n;
        {
          std::unique_lock<std::mutex> lock(mutex);
          stepDone.wait(lock, [&]() { return failed || stepsDone[chain] >= step; });
          if (failed)
          {
            return;
          }
        }
        task(step, chain);
        {
          std::lock_guard<std::mutex> lock(mutex);
          stepsDone[chain] = step + 1;
        }
        stepDone.notify_all();
      }
    }
    catch (...)
    {
      errors[worker] = std::current_exception();
      next = total;
      {
        std::lock_guard<std::mutex> lock(mutex);
        failed = true;
      }
      stepDone.notify_all();
    }
  });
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
