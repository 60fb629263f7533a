// The geometric expert's answer for every consecutive training pair,
// computed once when the frames are loaded, with the runtime's own
// front-end pieces (corners, fixed-point KLT) and its GeometricExpert
// (five-point / homography RANSAC, GRIC). The MoE's slot 0 is this answer:
// not learned, but a candidate the gate can pick, and the gate reads its
// confidence exactly as at run time (gate_runner.hpp's encode_geometric).
// No ground truth: only the two images and the camera.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "nn/networks/gate.hpp"
#include "uno/camera/camera.hpp"
#include "uno/image_view.hpp"
#include "uno/result.hpp"

namespace uno::train {

struct GeometricPair {
  // T_older_newer (p_older = R p_newer + t), R row-major, t unit or zero.
  std::array<float, 9> R_older_newer{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<float, 3> t_older_newer_unit{};
  bool answered = false;                                                // a pose or a rotation-only answer
  bool has_translation = false;                                         // a pose with a translation direction
  std::array<float, nn::networks::kGeometricFeatures> gate_features{};  // the gate's geometric input
};

// Feeds the frames of one sequence in order; each frame after the first
// yields the pair (previous, this one).
class PairGeometry {
 public:
  PairGeometry();
  ~PairGeometry();
  PairGeometry(const PairGeometry&) = delete;
  PairGeometry& operator=(const PairGeometry&) = delete;

  Status configure(const Camera& camera);
  // False for the first frame (no pair yet); `pair` is then untouched.
  bool add_frame(const ImageView& image, GeometricPair* pair);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace uno::train
