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
// needs inliers: before that it can still initialise, while a higher bar
// restarts low-texture scenes over and over, leaving their frames with
// rotations only (bench/experiments/2026-12-18-tartanair-reinitialisation.md).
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
// out of the fixed-size window, which lets the window's scale slip
// (bench/experiments/2026-12-19-keyframes-wait.md).
constexpr double kKeyframePointRatio = 0.7;
constexpr int kKeyframeMaxGap = 10;
constexpr double kKeyframeMinMotionDepthRatio = 0.01;

// Robust losses. The affine-refined tracks are good to a few hundredths
// of a pixel on clean images and a few tenths on KITTI, so both losses are
// Huber with a threshold well below a pixel: close to least absolute
// deviations, which the odd inlier that is off by a pixel cannot pull.
// PnP (every frame's pose) and the window BA each have their own. The
// values are the middle of a flat range; a threshold that follows the
// per-frame residuals was worse, as the residuals are heavy-tailed
// (bench/experiments/2026-12-18-accuracy.md).
constexpr double kPnpHuberPx = 0.1;
constexpr double kBundleHuberPx = 0.2;
// Image noise the depth prior's weight is balanced against (window_bundle.hpp).
constexpr double kPriorPixelSigmaPx = 1.0;
// depth_prior_one_map: keyframes after (re-)initialisation before the run's
// affine map is fitted and held: the first keyframes triangulate from the
// shortest baselines and bias a map held from them, while waiting longer
// leaves the start unanchored (bench/experiments/2026-12-18-depth-prior.md).
constexpr int kHeldMapSkipKeyframes = 3;

// The pair graph's relative-pose edges (vo/pair_edges.hpp): their balanced
// information is multiplied by this, since it counts once more the tracks
// the landmarks' reprojection terms already hold.
constexpr double kPairEdgeWeight = 0.1;
// Photometric term of the window BA: the intensity error (u8 / 255) that
// weighs as much as kPhotometricPixelSigmaPx of reprojection error at
// photometric_weight = 1. 8 grey levels: what u8 noise, interpolation and
// the patch's unmodelled deformation between keyframes leave on textured
// pixels; the Huber threshold (backend) sits at the same value.
constexpr double kPhotometricSigma = 8.0 / 255.0;
constexpr double kPhotometricPixelSigmaPx = 1.0;
// The brightness prior weighs as much as this many pattern pixels at (a, b)
// = 1: enough to hold a keyframe that few points see, too little to bias
// one that many see.
constexpr double kBrightnessPriorPixels = 1.0;

// Top up with new corners when tracks fall below this fraction of the
// tracks the image can hold (KeyframePolicy::configure).
constexpr double kRedetectRatio = 0.8;
// What the image can hold: the detector adds at most one corner per grid
// cell, yet tracks drift into cells that hold one already; 4 tracks for
// every 3 cells is the density max_features = 400 gives at 640x480 (300
// cells of 32 px), where the defaults were tuned. On a smaller grid (320x240:
// 80 cells) the capacity is out of reach and the trigger would hold on every
// tracked frame (bench/experiments/2026-12-24-soak-keyframes.md).
constexpr int kHeldTracksPerGridCells = 4;
constexpr int kGridCellsPerHeldTracks = 3;

// Tracking through bad frames (issue 30): at most this many frames in a
// row get a motion-model pose while the tracks wait at the last tracked
// frame (10 black or fogged frames at 30 Hz is a third of a second of
// constant velocity); then the odometry re-initialises.
constexpr int kMaxPredictedFrames = 12;
// Usable frames in a row whose PnP fails before the odometry gives up on
// the tracks and re-initialises (one is a glitch, more is a lost map).
constexpr int kMaxFailedFrames = 2;
// Re-localisation after a gap: the tracks of the last tracked frame are
// searched again around the prediction moved by one common image shift,
// searched within this radius (level-0 pixels), widened per frame of the
// gap: the prediction's miss grows with the time it extrapolates.
constexpr int kRelocSearchBasePx = 32;
constexpr int kRelocSearchPerFramePx = 16;

}  // namespace uno::vo_params
