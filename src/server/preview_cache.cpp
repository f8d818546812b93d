// The preview cache (see preview_cache.h).
#include "vakhum/server/preview_cache.h"

namespace vakhum::server {

PreviewCache::Bytes PreviewCache::get_or_make(const std::string& key, const std::function<std::string()>& make) {
  std::unique_lock lock(mutex_);
  if (auto it = slots_.find(key); it != slots_.end()) {
    ++hits_;
    ages_.splice(ages_.begin(), ages_, it->second.age);
    const std::shared_future<Bytes> value = it->second.value;
    lock.unlock();
    return value.get();  // waits while another request makes it
  }
  if (!slot_freed_.wait_for(lock, wait_, [this] { return slots_free_ > 0; })) {
    throw PreviewBusy("every preview slot is busy; try again in a few seconds");
  }
  --slots_free_;
  ++misses_;
  std::promise<Bytes> promise;
  ages_.push_front(key);
  slots_.emplace(key, Slot{promise.get_future().share(), ages_.begin(), 0});
  lock.unlock();

  Bytes bytes;
  std::exception_ptr error;
  try {
    bytes = std::make_shared<const std::string>(make());
  } catch (...) {
    error = std::current_exception();
  }
  lock.lock();
  ++slots_free_;
  slot_freed_.notify_one();
  const auto it = slots_.find(key);
  if (error) {
    if (it != slots_.end()) {
      ages_.erase(it->second.age);
      slots_.erase(it);
    }
    lock.unlock();
    promise.set_exception(error);
    std::rethrow_exception(error);
  }
  if (it != slots_.end()) {
    it->second.bytes = bytes->size();
    bytes_ += bytes->size();
    evict_locked();
  }
  lock.unlock();
  promise.set_value(bytes);
  return bytes;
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
