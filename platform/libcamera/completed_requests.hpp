// The hand-over from libcamera's thread to the capture thread: completed
// requests in a fixed-capacity FIFO (no allocation, ever: its capacity is
// the number of requests in flight, so a push cannot find it full unless a
// pipeline completes a request twice). A mutex rather than a lock-free ring
// because the critical section is two index updates and the producer is
// libcamera's single camera-manager thread, which must never be blocked
// long: neither side does anything else under the lock.
#pragma once

#include <array>
#include <cstddef>
#include <mutex>

namespace uno::platform {

template <typename T, std::size_t Capacity>
class CompletedRequests {
 public:
  // False when full (the item is then not taken).
  bool push(T* item) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (count_ == Capacity) return false;
    items_[(head_ + count_) % Capacity] = item;
    ++count_;
    return true;
  }
  // The oldest item, or nullptr when empty.
  T* pop() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (count_ == 0) return nullptr;
    T* item = items_[head_];
    head_ = (head_ + 1) % Capacity;
    --count_;
    return item;
  }
  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }

 private:
  mutable std::mutex mutex_;
  std::array<T*, Capacity> items_{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
};

}  // namespace uno::platform
