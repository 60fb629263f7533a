#include "capture/stop_signals.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace uno::platform {
namespace {

// In a test binary's main thread, before any thread: install() may block.
TEST(StopSignals, ASignalBecomesDataOnTheFdInsteadOfKillingTheProcess) {
  auto stop = StopSignals::install();
  ASSERT_TRUE(stop.ok()) << stop.error().message;
  EXPECT_FALSE((*stop)->take());
  std::raise(SIGINT);
  EXPECT_TRUE((*stop)->take());
  EXPECT_FALSE((*stop)->take());
  std::raise(SIGTERM);  // pending at destruction: dropped, not fatal
}

}  // namespace
}  // namespace uno::platform
