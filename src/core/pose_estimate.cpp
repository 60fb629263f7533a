#include "uno/pose_estimate.hpp"

namespace uno {

const char* to_string(TrackingState state) {
  switch (state) {
    case TrackingState::kNoEstimate: return "none";
    case TrackingState::kInitialising: return "initialising";
    case TrackingState::kTracking: return "tracking";
    case TrackingState::kRecovered: return "recovered";
    case TrackingState::kPredicted: return "predicted";
  }
  return "?";
}

}  // namespace uno
