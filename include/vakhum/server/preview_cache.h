#pragma once
// The website's cache of generated previews (a mesh's .glb, a CT slice's
// PNG, a trial's animation): bytes keyed by the entry's sha256 and the
// preview's parameters, so that a preview is made once per content, never
// once per request. Least recently used entries leave first when the cache
// holds more than its byte budget. Thread-safe; a preview that several
// requests ask for at once is made by the first of them while the others
// wait for it (no stampede).
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <future>
#include <list>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace vakhum::server {

/// Thrown when no slot to make a preview freed up in time.
class PreviewBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class PreviewCache {
 public:
  using Bytes = std::shared_ptr<const std::string>;

  PreviewCache(std::size_t budget_bytes, std::size_t slots, std::chrono::milliseconds wait)
      : budget_(budget_bytes), slots_free_(slots), wait_(wait) {}

  /// The cached bytes of `key`, made by `make` if absent. An exception of
  /// `make` reaches every waiting caller and nothing is cached.
  Bytes get_or_make(const std::string& key, const std::function<std::string()>& make);

  std::size_t bytes() const;
  std::size_t hits() const;
  std::size_t misses() const;

 private:
  struct Slot {
    std::shared_future<Bytes> value;
    std::list<std::string>::iterator age;
    std::size_t bytes = 0;
  };
  void evict_locked();

  const std::size_t budget_;
  std::size_t slots_free_;
  const std::chrono::milliseconds wait_;
  std::condition_variable slot_freed_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, Slot> slots_;
  std::list<std::string> ages_;  // most recently used first
  std::size_t bytes_ = 0, hits_ = 0, misses_ = 0;
};

}  // namespace vakhum::server
