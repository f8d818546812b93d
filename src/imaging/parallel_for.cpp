#include "vakhum/imaging/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace vakhum {

std::size_t default_thread_count() { return std::max(1u, std::thread::hardware_concurrency()); }

void parallel_for(std::size_t count, std::size_t threads, const std::function<void(std::size_t, std::size_t)>& work,
                  const std::function<void(std::size_t, std::size_t)>& progress) {
  if (count == 0) return;
  const std::size_t pool = std::min(threads == 0 ? default_thread_count() : threads, count);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // guards first_error, done and progress
  std::exception_ptr first_error;
  std::size_t done = 0;
  const auto body = [&](std::size_t thread) {
    for (std::size_t index = next++; index < count && !failed; index = next++) {
      try {
        work(index, thread);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!first_error) first_error = std::current_exception();
        failed = true;
        return;
      }
      if (progress) {
        const std::lock_guard lock(mutex);
        progress(++done, count);
      }
    }
  };
  std::vector<std::thread> workers;
  workers.reserve(pool - 1);
  for (std::size_t t = 1; t < pool; ++t) workers.emplace_back(body, t);
  body(0);
  for (auto& worker : workers) worker.join();
  if (first_error) std::rethrow_exception(first_error);
}

void parallel_ordered(std::size_t count, std::size_t threads,
                      const std::function<void(std::size_t, std::size_t)>& compute,
                      const std::function<void(std::size_t, std::size_t)>& consume) {
  std::mutex mutex;
  std::condition_variable turn;
  std::size_t next_to_consume = 0;
  bool failed = false;
  // parallel_for takes the indices in increasing order, so the one whose
  // turn it is has been taken by a thread that is not waiting: no deadlock.
  parallel_for(count, threads, [&](std::size_t index, std::size_t thread) {
    try {
      compute(index, thread);
      std::unique_lock lock(mutex);
      turn.wait(lock, [&] { return next_to_consume == index || failed; });
      if (failed) return;
      lock.unlock();
      consume(index, thread);
      lock.lock();
      ++next_to_consume;
      lock.unlock();
      turn.notify_all();
    } catch (...) {
      {
        const std::lock_guard lock(mutex);
        failed = true;
      }
      turn.notify_all();
      throw;
    }
  });
}

}  // namespace vakhum
