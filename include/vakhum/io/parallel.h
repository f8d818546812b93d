#pragma once
// The one thread layer of vakhum (docs/threads.md): a fixed pool of threads
// over an index range. Thread t runs work(index, t) for the indices it takes
// from a shared counter, in increasing order, so a slow item does not hold
// the others up. The first exception thrown by `work` stops the pool (the
// indices not yet taken are skipped) and is rethrown to the caller once
// every thread has finished.
//
// How many threads, most specific first:
//   1. a non-zero `threads` argument (a library option, e.g. IsosurfaceOptions::threads);
//   2. set_default_thread_count(n), n > 0: the CLI's global `--threads N`;
//   3. the environment variable VAKHUM_THREADS (a whole number; 0 or unset: next rule);
//   4. std::thread::hardware_concurrency(), at least 1.
// Rules 2-4 make default_thread_count(), which a `threads` of 0 stands for.

#include <cstddef>
#include <functional>

namespace vakhum {

/// The number of threads that a `threads` of 0 means (rules 2-4 above).
/// Throws InputError (io/parse_error.h) if VAKHUM_THREADS is set to
/// something other than a whole number.
std::size_t default_thread_count();

/// Sets rule 2 above for the whole process (0 clears it). The CLI calls it
/// for `vakhum --threads N`; safe to call while other threads read it.
void set_default_thread_count(std::size_t threads);

/// Runs work(index, thread) for every index in [0, count) on min(threads, count)
/// threads (threads 0: default_thread_count()), the calling thread being
/// thread 0; thread is in [0, thread count).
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
