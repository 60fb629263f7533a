// Short runs of the long scenarios: with UNO_TEST_MAX_FRAMES=N in the
// environment (CI's sanitizer stage, .ci/test) the VO tests over whole
// synthetic profiles and shared sequences run their first N frames only.
// The sanitizers need every code path (initialisation, tracking, keyframes,
// the window solve, marginalisation), not every frame, and a frame costs
// several times more under them. Bounds still apply to the first frames
// (a pose for every frame, counts, equal bits, an ATE under a fraction of
// the path or under the sequence's target); what holds only over a whole
// sequence (one configuration beating another: the BA's gain, the depth
// prior's) is reported as not judged.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include <gtest/gtest.h>

namespace uno::test {

// N, or nullopt when the scenarios run in full (unset or empty). Anything
// but a positive count fails the test rather than silently running it in
// full or not at all.
inline std::optional<int> max_test_frames() {
  const char* env = std::getenv("UNO_TEST_MAX_FRAMES");
  if (env == nullptr || *env == '\0') return std::nullopt;
  char* end = nullptr;
  const long frames = std::strtol(env, &end, 10);
  if (*end != '\0' || frames <= 0 || frames > 1'000'000) {
    ADD_FAILURE() << "UNO_TEST_MAX_FRAMES='" << env << "' is not a positive frame count";
    return std::nullopt;
  }
  return static_cast<int>(frames);
}

inline bool short_run() { return max_test_frames().has_value(); }

// The frames a scenario of `full_frames` runs.
inline int scenario_frames(int full_frames) { return std::min(full_frames, max_test_frames().value_or(full_frames)); }

// True when `what` (a judgement that needs the whole sequence) is to be
// checked; in a short run says that it is not, and why, and returns false.
inline bool judged_in_full(const std::string& what) {
  const std::optional<int> frames = max_test_frames();
  if (!frames) return true;
  std::printf("[ short run ] UNO_TEST_MAX_FRAMES=%d: %s holds over the whole sequence only; not judged\n", *frames,
              what.c_str());
  return false;
}

}  // namespace uno::test
