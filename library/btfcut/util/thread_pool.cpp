// One job at a time: the caller publishes it under the mutex, workers and caller take pieces from
// an atomic counter (so a slow core does not hold the others up), the last piece wakes the caller.
#include "btfcut/util/thread_pool.h"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace btf::util {
namespace {

thread_local bool insidePiece = false;

// The processors this process may run on (a Slurm job's or taskset's share), not the machine's:
// hardware_concurrency counts every core of the node.
unsigned UsableCores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return static_cast<unsigned>(CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace

struct ThreadPool::Shared {
  std::mutex callMutex;  // one ParallelFor at a time from outside the pool
  std::mutex mutex;
  std::condition_variable work, done;
  std::uint64_t generation = 0;
  bool stopping = false;
  const std::function<void(std::size_t, std::size_t)>* body = nullptr;
  std::size_t count = 0, pieces = 0;
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;  // under mutex
  std::exception_ptr failure;
  std::vector<std::thread> workers;

  // Takes pieces until none is left; returns how many this thread finished.
  std::size_t RunPieces() {
    std::size_t ran = 0;
    for (std::size_t p; (p = next.fetch_add(1)) < pieces; ++ran) {
      const std::size_t begin = count * p / pieces, end = count * (p + 1) / pieces;
      insidePiece = true;
      try {
        (*body)(begin, end);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
      }
      insidePiece = false;
    }
    return ran;
  }

  void Worker() {
    std::uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock lock(mutex);
        work.wait(lock, [&] { return stopping || generation != seen; });
        if (stopping) return;
        seen = generation;
      }
      const std::size_t ran = RunPieces();
      std::lock_guard lock(mutex);
      finished += ran;
      if (finished == pieces) done.notify_one();
    }
  }
};

ThreadPool::ThreadPool(unsigned threads) : threads_(threads ? threads : UsableCores()), shared_(new Shared) {
  for (unsigned t = 1; t < threads_; ++t) shared_->workers.emplace_back([s = shared_] { s->Worker(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(shared_->mutex);
    shared_->stopping = true;
  }
  shared_->work.notify_all();
  for (std::thread& t : shared_->workers) t.join();
  delete shared_;
}

void ThreadPool::ParallelFor(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body) {
  if (count == 0) return;
  if (threads_ == 1 || count == 1 || insidePiece) {
    body(0, count);
    return;
  }
  Shared& s = *shared_;
  std::lock_guard call(s.callMutex);
  {
    std::lock_guard lock(s.mutex);
    s.body = &body;
    s.count = count;
    s.pieces = std::min<std::size_t>(count, std::size_t{threads_} * 4);
    s.next = 0;
    s.finished = 0;
    s.failure = nullptr;
    ++s.generation;
  }
  s.work.notify_all();
  const std::size_t ran = s.RunPieces();
  std::exception_ptr failure;
  {
    std::unique_lock lock(s.mutex);
    s.finished += ran;
    s.done.wait(lock, [&] { return s.finished == s.pieces; });
    failure = s.failure;
    s.body = nullptr;
  }
  if (failure) std::rethrow_exception(failure);
}

namespace {

std::mutex poolMutex;
std::unique_ptr<ThreadPool> pool;

}  // namespace

void SetThreads(unsigned threads) {
  std::lock_guard lock(poolMutex);
  pool = std::make_unique<ThreadPool>(threads);
}

ThreadPool& Pool() {
  std::lock_guard lock(poolMutex);
  if (!pool) pool = std::make_unique<ThreadPool>(0);
  return *pool;
}

void ParallelFor(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body) {
  Pool().ParallelFor(count, body);
}

}  // namespace btf::util
