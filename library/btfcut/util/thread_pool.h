// Worker threads that stay up for the whole run, for loops that are called thousands of times a
// second with a few milliseconds of work each (the Compressor's comparisons and descriptors):
// starting threads per call would cost as much as the work.
//
// Determinism is the caller's part: body(begin, end) must give every index the same result
// whatever range it comes in, so that the output never depends on the thread count.
#pragma once

#include <cstddef>
#include <functional>

namespace btf::util {

class ThreadPool {
 public:
  // `threads` counts the calling thread: 1 runs everything inline, 0 means one per core the
  // process may run on (its CPU affinity: a Slurm job's cores, not the node's).
  explicit ThreadPool(unsigned threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  unsigned Threads() const { return threads_; }
  // Runs body(begin, end) over [0, count) in contiguous pieces on the workers and the caller,
  // and returns when all are done; the first exception of any piece is rethrown here. A call
  // from inside a piece (nested), a count of 1 or a pool of one thread runs inline.
  void ParallelFor(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body);

 private:
  struct Shared;
  unsigned threads_;
  Shared* shared_;
};

// The process-wide pool: SetThreads before the first use (e.g. from --threads); later calls
// replace the pool. ParallelFor is a shortcut for Pool().ParallelFor.
void SetThreads(unsigned threads);
ThreadPool& Pool();
void ParallelFor(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body);

}  // namespace btf::util
