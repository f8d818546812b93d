#pragma once
// A fixed pool of threads over an index range: thread t runs work(index, t)
// for the indices it takes from a shared counter, so a slow file does not
// hold the others up. The first exception thrown by `work` stops the pool
// (the indices not yet taken are skipped) and is rethrown to the caller.

#include <cstddef>
#include <functional>

namespace vakhum {

/// The number of threads parallel_for uses when `threads` is 0:
/// std::thread::hardware_concurrency(), at least 1.
std::size_t default_thread_count();

/// Runs work(index, thread) for every index in [0, count) on min(threads, count)
/// threads (threads 0: default_thread_count()); thread is in [0, thread count).
/// `progress`, if set, is called from one thread at a time with (done, count).
void parallel_for(std::size_t count, std::size_t threads, const std::function<void(std::size_t, std::size_t)>& work,
                  const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace vakhum
