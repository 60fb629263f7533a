// Compile-time capacities of the sliding-window bundle adjustment. Every
// buffer of the back-end is sized by these, so a solve never touches the
// heap and its worst-case memory is known when the binary is linked.
#pragma once

namespace uno {

// Keyframes in the window (UNO's default window K = 7).
constexpr int kMaxWindowKeyframes = 7;
// Landmarks (inverse-depth points hosted by a keyframe) in the window.
constexpr int kMaxWindowLandmarks = 512;
// Reprojection observations of landmarks in non-host keyframes.
constexpr int kMaxWindowObservations = 4096;
// Photometric points (pixels with gradient, each hosted by a keyframe with
// its own inverse depth) in the window: the budget of the direct term.
constexpr int kMaxPhotometricPoints = 256;
// Pyramid levels the photometric term runs on, coarse to fine.
constexpr int kMaxPhotometricLevels = 3;
// Relative-pose (pose-graph) edges: every ordered pair of keyframes once.
constexpr int kMaxRelativePoseEdges = kMaxWindowKeyframes * (kMaxWindowKeyframes - 1) / 2;

// Unknowns of one keyframe in the reduced camera system.
constexpr int kPoseDof = 6;    // left perturbation xi = (rho, phi) of T_cam_world
constexpr int kAffineDof = 2;  // depth-prior scale A and shift B
constexpr int kBrightnessDof = 2;  // photometric exposure a (log gain) and offset b
constexpr int kKeyframeDof = kPoseDof + kAffineDof + kBrightnessDof;
// Largest reduced camera system (7 * 10 = 70 unknowns): solved densely.
constexpr int kMaxReducedDof = kMaxWindowKeyframes * kKeyframeDof;

}  // namespace uno
