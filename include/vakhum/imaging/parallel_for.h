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

/// Compute in parallel, consume in order: parallel_for over [0, count) where
/// each index runs compute(index, thread) and then, once consume(index - 1, .)
/// has returned, consume(index, thread) on the same thread. Consumes never
/// overlap and run in index order, so a writer sees the blocks as a
/// sequential loop would; a thread takes its next index only after its
/// consume, so per-thread buffers (indexed by `thread`) can be reused and at
/// most min(threads, count) items are in flight. An exception in either
/// function stops both and reaches the caller as in parallel_for.
void parallel_ordered(std::size_t count, std::size_t threads,
                      const std::function<void(std::size_t, std::size_t)>& compute,
                      const std::function<void(std::size_t, std::size_t)>& consume);

}  // namespace vakhum
