#include "vakhum/io/parallel.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <string_view>
#include <thread>
#include <vector>

#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

std::atomic<std::size_t> chosen_thread_count{0};  // set_default_thread_count; 0: not set

// VAKHUM_THREADS as a count; 0 if unset, empty or 0.
std::size_t environment_thread_count() {
  const char* text = std::getenv("VAKHUM_THREADS");
  if (text == nullptr) return 0;
  const std::string_view value(text);
  std::size_t count = 0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), count);
  if (!value.empty() && (error != std::errc() || end != value.data() + value.size())) {
    throw InputError("VAKHUM_THREADS='" + std::string(value) +
                     "': expected a whole number of threads (0 or unset: one per core)");
  }
  return count;
}

}  // namespace

std::size_t default_thread_count() {
  if (const std::size_t chosen = chosen_thread_count.load(std::memory_order_relaxed); chosen > 0) return chosen;
  if (const std::size_t environment = environment_thread_count(); environment > 0) return environment;
  return std::max(1u, std::thread::hardware_concurrency());
}

void set_default_thread_count(std::size_t threads) { chosen_thread_count.store(threads, std::memory_order_relaxed); }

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
        if (progress) {
          const std::lock_guard lock(mutex);
          progress(++done, count);
        }
      } catch (...) {  // from work or progress
        failed = true;  // first, so that the others stop taking indices at once
        const std::lock_guard lock(mutex);
        if (!first_error) first_error = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  std::vector<std::thread> workers;
  workers.reserve(pool - 1);
  try {
    for (std::size_t t = 1; t < pool; ++t) workers.emplace_back(body, t);
  } catch (...) {  // no thread to be had: stop the ones started, and say why
    failed = true;
    for (auto& worker : workers) worker.join();
    throw;
  }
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
  // Set under the mutex (for `turn`), read without it: once a compute or
  // consume has thrown, the indices still handed out until parallel_for sees
  // the exception are skipped, not computed.
  std::atomic<bool> failed{false};
  // parallel_for hands out the indices in increasing order, so the one
  // whose turn it is has always been taken and is never waiting: no deadlock.
  parallel_for(count, threads, [&](std::size_t index, std::size_t thread) {
    if (failed) return;
    try {
      compute(index, thread);
      std::unique_lock lock(mutex);
      turn.wait(lock, [&] { return next_to_consume == index || failed; });
      if (failed) return;
      lock.unlock();  // the other threads only wait for next_to_consume to change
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
