#include "vakhum/imaging/parallel_for.h"

#include <algorithm>
#include <atomic>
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

}  // namespace vakhum
