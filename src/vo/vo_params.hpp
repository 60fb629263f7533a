// Tuning constants of the monocular front-end, named and in one place.
// Pixel thresholds are converted to normalised units with the focal length.
#pragma once

namespace uno::vo_params {

// Initialisation: two views with enough parallax and enough inliers.
constexpr double kInitMinParallaxDeg = 1.5;
// ... or this much once fewer than kInitFadingSurvival of the reference's
// tracks are left: under fast forward motion (a highway) the reference
// leaves the view before it gives 1.5 deg, and the best baseline it will
// ever give is the one it has now.
constexpr double kInitMinParallaxFadingDeg = 0.8;
constexpr double kInitFadingSurvival = 0.5;
constexpr int kInitMinInliers = 40;
constexpr int kInitMinPoints = 30;
// The reference is restarted once fewer tracks survive than the expert
// needs inliers: before that it can still initialise. (A higher bar, 50,
// restarted TartanAir's low-texture corridor 6 times in its first 16
// frames, which then had only their rotations: ATE 0.32 -> 0.24 m.)
constexpr int kInitMinTracks = kInitMinInliers;
// Tracks surviving from the reference below this fraction: restart from the current frame.
constexpr double kInitMinSurvival = 0.15;

// Geometric expert and PnP inlier thresholds.
constexpr double kRelativePoseThresholdPx = 1.0;
constexpr double kPnpThresholdPx = 2.0;
constexpr int kPnpMinInliers = 12;

// Landmarks are triangulated from a track's first sighting once the
// ray angle exceeds this; smaller angles give depths too noisy for scale.
constexpr double kTriangulationMinParallaxDeg = 2.0;
constexpr double kTriangulationMaxReprojPx = 2.0;
constexpr double kRetriangulationGain = 1.5;

// Keyframes: when the tracked landmarks fall below this fraction of those
// at the last keyframe, or after this many frames.
constexpr double kKeyframePointRatio = 0.7;
constexpr int kKeyframeMaxGap = 10;

// Bundle adjustment: Huber threshold on the reprojection error. KLT tracks
// are good to a few tenths of a pixel, so errors beyond half a pixel are
// down-weighted. Measured (ATE m, 1.0 px -> 0.5 px): kitti06 0.075 -> 0.068,
// kitti01 0.332 -> 0.304, tartanair 0.620 -> 0.420, tsukuba 0.0054 ->
// 0.0048, dev_drone 0.00154 -> 0.00141, dev_handheld 0.0055 -> 0.0051;
// dev_car 0.027 -> 0.029 and the synthetic ones within 15 % either way.
// (0.3 px helps kitti06 further, 0.062, but costs synthetic drone 75 %.)
constexpr double kBundleHuberPx = 0.5;
// Image noise the depth prior's weight is balanced against (window_bundle.hpp).
constexpr double kPriorPixelSigmaPx = 1.0;
// depth_prior_one_map: keyframes after (re-)initialisation before the run's
// affine map is fitted and held (measured on the synthetic sequences with
// an affine-corrupted ground-truth prior, weight 0.1: skipping 0 biased the
// drone's scale, 6 left too long a stretch unanchored; 3 helped all three).
constexpr int kHeldMapSkipKeyframes = 3;

// Top up with new corners when tracks fall below this fraction of the capacity.
constexpr double kRedetectRatio = 0.8;

}  // namespace uno::vo_params
