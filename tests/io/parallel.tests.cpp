#include "vakhum/io/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// Sets VAKHUM_THREADS (or unsets it, for null) and the CLI's default for one
// test, and puts both back as they were.
class ThreadSettings {
 public:
  ThreadSettings(const char* environment, std::size_t chosen) {
    if (const char* old = std::getenv("VAKHUM_THREADS")) saved_ = old, had_ = true;
    environment ? ::setenv("VAKHUM_THREADS", environment, 1) : ::unsetenv("VAKHUM_THREADS");
    set_default_thread_count(chosen);
  }
  ~ThreadSettings() {
    had_ ? ::setenv("VAKHUM_THREADS", saved_.c_str(), 1) : ::unsetenv("VAKHUM_THREADS");
    set_default_thread_count(0);
  }

 private:
  std::string saved_;
  bool had_ = false;
};

// A short, index-dependent pause, so that the threads finish out of order.
void jitter(std::size_t index) { std::this_thread::sleep_for(std::chrono::microseconds((index * 7919) % 300)); }

TEST(ParallelFor, runs_every_index_once_on_at_most_the_threads_asked_for) {
  std::vector<std::atomic<int>> runs(1000);
  std::atomic<std::size_t> highest_thread{0};
  parallel_for(runs.size(), 3, [&](std::size_t index, std::size_t thread) {
    ++runs[index];
    std::size_t seen = highest_thread;
    while (thread > seen && !highest_thread.compare_exchange_weak(seen, thread)) {
    }
  });
  for (const auto& n : runs) EXPECT_EQ(n, 1);
  EXPECT_LT(highest_thread, 3u);
}

TEST(ParallelFor, the_exception_of_one_index_reaches_the_caller_and_stops_the_rest) {
  std::atomic<std::size_t> ran{0};
  try {
    parallel_for(100000, 4, [&](std::size_t index, std::size_t) {
      if (index == 37) throw std::out_of_range("index 37 is bad");
      // Work that takes time, so that "stopped" does not depend on how long
      // the failing thread takes to unwind (under load, long enough for
      // trivial work to finish every index).
      std::this_thread::sleep_for(std::chrono::microseconds(100));
      ++ran;
    });
    FAIL() << "no exception";
  } catch (const std::out_of_range& error) {
    EXPECT_STREQ(error.what(), "index 37 is bad");
  }
  EXPECT_LT(ran, 99999u);  // the indices not yet taken were skipped
}

TEST(ParallelFor, an_exception_in_progress_reaches_the_caller_too) {
  EXPECT_THROW(parallel_for(
                   1000, 4, [](std::size_t index, std::size_t) { jitter(index); },
                   [](std::size_t done, std::size_t) {
                     if (done == 10) throw std::runtime_error("cancelled");
                   }),
               std::runtime_error);
}

TEST(ParallelFor, progress_counts_up_to_the_total_one_call_at_a_time) {
  std::size_t last = 0, calls = 0;
  std::atomic<int> inside{0};
  parallel_for(
      500, 4, [](std::size_t index, std::size_t) { jitter(index); },
      [&](std::size_t done, std::size_t total) {
        EXPECT_EQ(++inside, 1);
        EXPECT_EQ(total, 500u);
        EXPECT_EQ(done, last + 1);
        last = done;
        ++calls;
        --inside;
      });
  EXPECT_EQ(last, 500u);
  EXPECT_EQ(calls, 500u);
}

TEST(ParallelOrdered, consumes_in_index_order_one_at_a_time_on_the_thread_that_computed) {
  constexpr std::size_t count = 400, threads = 4;
  std::vector<std::size_t> computed_by(count), buffer(threads);
  std::vector<std::size_t> order;
  std::atomic<int> inside{0};
  parallel_ordered(
      count, threads,
      [&](std::size_t index, std::size_t thread) {
        jitter(index);
        computed_by[index] = thread;
        buffer[thread] = 3 * index;  // a per-thread buffer, reused
      },
      [&](std::size_t index, std::size_t thread) {
        EXPECT_EQ(++inside, 1);
        EXPECT_EQ(thread, computed_by[index]);
        EXPECT_EQ(buffer[thread], 3 * index);  // not yet overwritten by the thread's next index
        order.push_back(index);
        --inside;
      });
  ASSERT_EQ(order.size(), count);
  for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(order[i], i);
}

TEST(ParallelOrdered, an_exception_in_compute_reaches_the_caller_and_nothing_after_it_is_consumed) {
  std::vector<std::size_t> order;
  EXPECT_THROW(parallel_ordered(
                   1000, 4,
                   [](std::size_t index, std::size_t) {
                     jitter(index);
                     if (index == 50) throw InputError("frame 51 is bad");
                   },
                   [&](std::size_t index, std::size_t) { order.push_back(index); }),
               InputError);
  ASSERT_LE(order.size(), 50u);
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], i);
}

TEST(ParallelOrdered, an_exception_in_consume_reaches_the_caller_and_stops_the_others) {
  std::atomic<std::size_t> computed{0};
  std::vector<std::size_t> order;
  EXPECT_THROW(parallel_ordered(
                   100000, 4,
                   [&](std::size_t, std::size_t) {
                     std::this_thread::sleep_for(std::chrono::microseconds(100));  // as in ParallelFor's test
                     ++computed;
                   },
                   [&](std::size_t index, std::size_t) {
                     if (index == 20) throw std::runtime_error("disk full");
                     order.push_back(index);
                   }),
               std::runtime_error);
  EXPECT_EQ(order.size(), 20u);
  EXPECT_LT(computed, 100u);  // at most one index per thread beyond the failure
}

TEST(ParallelOrdered, with_one_thread_is_a_plain_loop) {
  std::vector<std::size_t> events;
  parallel_ordered(
      3, 1, [&](std::size_t index, std::size_t) { events.push_back(10 + index); },
      [&](std::size_t index, std::size_t) { events.push_back(20 + index); });
  EXPECT_EQ(events, (std::vector<std::size_t>{10, 20, 11, 21, 12, 22}));
}

TEST(DefaultThreadCount, the_cli_choice_beats_the_environment_which_beats_the_core_count) {
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  {
    const ThreadSettings settings(nullptr, 0);
    EXPECT_EQ(default_thread_count(), cores);
  }
  {
    const ThreadSettings settings("0", 0);
    EXPECT_EQ(default_thread_count(), cores);
  }
  {
    const ThreadSettings settings("5", 0);
    EXPECT_EQ(default_thread_count(), 5u);
  }
  {
    const ThreadSettings settings("5", 3);
    EXPECT_EQ(default_thread_count(), 3u);
  }
}

TEST(DefaultThreadCount, an_explicit_argument_beats_the_default) {
  const ThreadSettings settings("6", 5);
  std::atomic<std::size_t> highest_thread{0};
  parallel_for(1000, 2, [&](std::size_t index, std::size_t thread) {
    jitter(index % 10);
    std::size_t seen = highest_thread;
    while (thread > seen && !highest_thread.compare_exchange_weak(seen, thread)) {
    }
  });
  EXPECT_LT(highest_thread, 2u);
}

TEST(DefaultThreadCount, a_malformed_environment_value_is_an_input_error_that_names_it) {
  for (const char* bad : {"four", "-2", "3x", " 3"}) {
    const ThreadSettings settings(bad, 0);
    try {
      default_thread_count();
      ADD_FAILURE() << bad << ": no exception";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("VAKHUM_THREADS"), std::string::npos) << error.what();
    }
  }
}

}  // namespace
}  // namespace vakhum
