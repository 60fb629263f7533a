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
// at the last keyframe, or after this many frames if the camera has moved
// at least kKeyframeMinMotionDepthRatio of the median landmark depth since
// the last keyframe. A keyframe without baseline (hovering, a pan on the
// spot) adds no geometry but pushes the oldest keyframe, and its baseline,
// out of the fixed-size window: on the synthetic handheld's pans that let
// the window's scale slip (ATE 0.52 -> 0.33 mm with the motion test).
constexpr double kKeyframePointRatio = 0.7;
constexpr int kKeyframeMaxGap = 10;
constexpr double kKeyframeMinMotionDepthRatio = 0.01;

// Robust losses. The affine-refined tracks are good to a few hundredths
// of a pixel on clean images and a few tenths on KITTI, so both losses are
// Huber with a threshold well below a pixel: close to least absolute
// deviations, which the odd inlier that is off by a pixel cannot pull.
// PnP (every frame's pose) and the window BA each have their own. Measured
// (ATE m; PnP at the 2 px inlier threshold / BA at 0.5 px -> PnP 0.1 px /
// BA 0.2 px): dev_drone 0.00084 -> 0.00038, dev_handheld 0.00107 ->
// 0.00057, tsukuba 0.0050 -> 0.0043, tartanair 0.353 -> 0.261, synthetic
// drone 0.0032 -> 0.0014, handheld 0.00071 -> 0.00052, car 0.053 -> 0.033;
// kitti06 0.0309 -> 0.0337, kitti01 0.214 -> 0.228, dev_car 0.035 -> 0.071.
// Thresholds between 0.05 and 0.15 px (PnP) and 0.15 and 0.25 px (BA) all
// keep dev_drone within 0.00036-0.00044; a threshold at the track noise
// (1-2.5 x the median residual, per frame) was worse: 0.00058-0.00064.
constexpr double kPnpHuberPx = 0.1;
constexpr double kBundleHuberPx = 0.2;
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
