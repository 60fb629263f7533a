#include "libcamera/completed_requests.hpp"

#include <gtest/gtest.h>

#include <array>
#include <thread>

namespace uno::platform {
namespace {

constexpr std::size_t kCapacity = 4;

TEST(CompletedRequests, IsAFifoOfFixedCapacity) {
  std::array<int, kCapacity + 1> items{};
  CompletedRequests<int, kCapacity> queue;
  EXPECT_EQ(queue.pop(), nullptr);
  for (std::size_t i = 0; i < kCapacity; ++i) EXPECT_TRUE(queue.push(&items[i]));
  EXPECT_FALSE(queue.push(&items[kCapacity]));  // full: refused, not grown
  EXPECT_EQ(queue.pop(), &items[0]);
  EXPECT_TRUE(queue.push(&items[kCapacity]));  // wraps around
  for (std::size_t i = 1; i <= kCapacity; ++i) EXPECT_EQ(queue.pop(), &items[i]);
  EXPECT_EQ(queue.pop(), nullptr);
}

TEST(CompletedRequests, HandsItemsFromOneThreadToAnotherInOrder) {
  constexpr int kItems = 10000;
  std::array<int, kCapacity> items{};
  CompletedRequests<int, kCapacity> queue;
  std::thread producer([&] {
    for (int i = 0; i < kItems; ++i) {
      int* item = &items[static_cast<std::size_t>(i) % kCapacity];
      while (!queue.push(item)) std::this_thread::yield();
    }
  });
  for (int i = 0; i < kItems; ++i) {
    int* item = nullptr;
    while ((item = queue.pop()) == nullptr) std::this_thread::yield();
    ASSERT_EQ(item, &items[static_cast<std::size_t>(i) % kCapacity]) << i;
  }
  producer.join();
}

}  // namespace
}  // namespace uno::platform
