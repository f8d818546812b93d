// The preview cache (see preview_cache.h).
#include "vakhum/server/preview_cache.h"

namespace vakhum::server {

PreviewCache::Bytes PreviewCache::get_or_make(const std::string& key, const std::function<std::string()>& make) {
  std::promise<Bytes> promise;
  std::unique_lock lock(mutex_);
  if (auto it = slots_.find(key); it != slots_.end()) {
    ++hits_;
    ages_.splice(ages_.begin(), ages_, it->second.age);
    const std::shared_future<Bytes> value = it->second.value;
    lock.unlock();
    return value.get();  // waits while another request makes it
  }
  ++misses_;
  ages_.push_front(key);
  slots_.emplace(key, Slot{promise.get_future().share(), ages_.begin(), 0});
  lock.unlock();
  try {
    auto bytes = std::make_shared<const std::string>(make());
    promise.set_value(bytes);
    lock.lock();
    auto it = slots_.find(key);
    if (it != slots_.end()) {
      it->second.bytes = bytes->size();
      bytes_ += bytes->size();
      evict_locked();
    }
    return bytes;
  } catch (...) {
    promise.set_exception(std::current_exception());
    lock.lock();
    auto it = slots_.find(key);
    if (it != slots_.end()) {
      ages_.erase(it->second.age);
      slots_.erase(it);
    }
    throw;
  }
}

void PreviewCache::evict_locked() {
  // The newest entry stays even when it alone exceeds the budget.
  while (bytes_ > budget_ && ages_.size() > 1) {
    const auto it = slots_.find(ages_.back());
    if (it->second.bytes == 0) break;  // the oldest is still being made
    bytes_ -= it->second.bytes;
    slots_.erase(it);
    ages_.pop_back();
  }
}

std::size_t PreviewCache::bytes() const {
  std::lock_guard lock(mutex_);
  return bytes_;
}
std::size_t PreviewCache::hits() const {
  std::lock_guard lock(mutex_);
  return hits_;
}
std::size_t PreviewCache::misses() const {
  std::lock_guard lock(mutex_);
  return misses_;
}

}  // namespace vakhum::server
