// The preview cache: made once per key, shared while being made, evicted
// oldest first beyond its budget, bounded in previews made at once.
#include "vakhum/server/preview_cache.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

namespace vakhum::server {
namespace {

using namespace std::chrono_literals;

TEST(PreviewCache, makes_a_preview_once_however_many_ask_for_it_at_once) {
  PreviewCache cache(1 << 20, 4, 5000ms);
  std::atomic<int> made = 0;
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i) {
    threads.emplace_back([&] {
      const auto bytes = cache.get_or_make("k", [&] {
        ++made;
        std::this_thread::sleep_for(50ms);
        return std::string("glb");
      });
      EXPECT_EQ(*bytes, "glb");
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(made, 1);
  EXPECT_EQ(cache.misses(), 1u);
  EXPECT_EQ(cache.hits(), 7u);
}

TEST(PreviewCache, evicts_the_least_recently_used_beyond_its_budget) {
  PreviewCache cache(250, 1, 1000ms);
  int made = 0;
  auto make = [&] {
    ++made;
    return std::string(100, 'x');
  };
  cache.get_or_make("a", make);
  cache.get_or_make("b", make);
  cache.get_or_make("a", make);  // a is now the most recent
  cache.get_or_make("c", make);  // 300 bytes: b leaves
  EXPECT_EQ(made, 3);
  EXPECT_LE(cache.bytes(), 250u);
  cache.get_or_make("a", make);
  EXPECT_EQ(made, 3);
  cache.get_or_make("b", make);
  EXPECT_EQ(made, 4);
}

TEST(PreviewCache, caches_nothing_when_making_fails_and_gives_the_error_to_every_caller) {
  PreviewCache cache(1 << 20, 1, 1000ms);
  EXPECT_THROW(cache.get_or_make("k", []() -> std::string { throw std::runtime_error("bad mesh"); }),
               std::runtime_error);
  EXPECT_EQ(*cache.get_or_make("k", [] { return std::string("ok"); }), "ok");
}

TEST(PreviewCache, refuses_a_request_that_waited_too_long_for_a_slot) {
  PreviewCache cache(1 << 20, 1, 100ms);
  std::thread slow([&] {
    cache.get_or_make("slow", [] {
      std::this_thread::sleep_for(600ms);
      return std::string("s");
    });
  });
  std::this_thread::sleep_for(50ms);
  EXPECT_THROW(cache.get_or_make("other", [] { return std::string("o"); }), PreviewBusy);
  slow.join();
  EXPECT_EQ(*cache.get_or_make("other", [] { return std::string("o"); }), "o");  // the slot is free again
}

}  // namespace
}  // namespace vakhum::server
