// The network definitions: shapes for the cameras uno meets, the input
// geometry and its intrinsics, spec -> graph -> check round trips and
// mismatches that name the layer, parameter budgets, and the two layers the
// networks added to the engine (2x upsampling, the grid mean) against
// their float references.
#include <cstring>

#include <gtest/gtest.h>

#include "constant_network.hpp"
#include "nn/networks/depth_prior.hpp"
#include "nn/networks/encoder.hpp"
#include "nn/networks/gate.hpp"
#include "nn/networks/graph_scorer.hpp"
#include "nn/networks/input_geometry.hpp"
#include "nn/networks/pair_correlation.hpp"
#include "nn/networks/pose_expert.hpp"
#include "random_model.hpp"

namespace uno::nn {
namespace {

using networks::choose_input_geometry;

std::int64_t parameters(const NetworkSpec& spec) {
  std::int64_t n = 0;
  for (const SpecLayer& l : spec.layer_list()) {
    const Shape in = spec.tensor_shape(l.inputs[0]);
    const std::int64_t k2 = std::int64_t{l.kernel} * l.kernel;
    if (l.kind == LayerKind::kConv2d) n += l.output.c * (k2 * in.c + 1);
    if (l.kind == LayerKind::kDepthwiseConv2d) n += in.c * (k2 + 1);
    if (l.kind == LayerKind::kLinear) n += l.output.c * (in.elements() + 1);
    if (l.kind == LayerKind::kGru) n += 3 * l.output.c * (in.elements() + l.output.c + 2);
  }
  return n;
}

TEST(InputGeometry, FactorAndCropForTheShippedCameras) {
  const auto vga = choose_input_geometry(640, 480, networks::kEncoderTargetPixels, 8);
  EXPECT_EQ(vga.factor, 5);
  EXPECT_EQ(vga.width, 128);
  EXPECT_EQ(vga.height, 96);
  EXPECT_EQ(vga.crop_x, 0);
  const auto kitti = choose_input_geometry(1241, 376, networks::kEncoderTargetPixels, 8);
  EXPECT_EQ(kitti.factor, 6);
  EXPECT_EQ(kitti.width, 200);  // 206 floored to a multiple of 8, centred
  EXPECT_EQ(kitti.height, 56);
  EXPECT_EQ(kitti.crop_x, 3);
  EXPECT_EQ(kitti.crop_y, 3);
  const auto euroc = choose_input_geometry(752, 480, networks::kEncoderTargetPixels, 8);
  EXPECT_EQ(euroc.factor, 5);
  EXPECT_EQ(euroc.width, 144);
  const auto depth = choose_input_geometry(640, 480, networks::kDepthTargetPixels, 8);
  EXPECT_EQ(depth.factor, 4);
  EXPECT_EQ(depth.width, 160);
  EXPECT_EQ(depth.height, 120);
}

TEST(InputGeometry, IntrinsicsMapFramePointsOntoTheirInputPixels) {
  const auto g = choose_input_geometry(1241, 376, networks::kEncoderTargetPixels, 8);
  const networks::InputIntrinsics frame{718.856, 718.856, 607.19, 185.22};
  const auto in = networks::scale_intrinsics(g, frame);
  // The centre of input pixel (u', v') is frame point f (u' + crop) + (f - 1) / 2.
  for (const double u_in : {0.0, 17.0, 199.0}) {
    const double u_frame = g.factor * (u_in + g.crop_x) + (g.factor - 1) / 2.0;
    const double x = (u_frame - frame.cx) / frame.fx;  // the same ray
    EXPECT_NEAR(in.fx * x + in.cx, u_in, 1e-9);
  }
  EXPECT_NEAR(in.fy, frame.fy / 6.0, 1e-12);
}

TEST(NetworkSpecs, ShapesOnEveryCameraAndBudgets) {
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1241, 376}, std::pair{752, 480}}) {
    const auto g = choose_input_geometry(w, h, networks::kEncoderTargetPixels, 8);
    const NetworkSpec enc = networks::encoder_spec(g.height, g.width);
    ASSERT_TRUE(enc.status.ok()) << enc.status.what << " " << w;
    const Shape f = enc.tensor_shape(enc.outputs[networks::kEncoderFeatureOutput]);
    EXPECT_EQ(f, (Shape{g.height / 8, g.width / 8, networks::kFeatureChannels}));
    EXPECT_EQ(enc.tensor_shape(enc.outputs[networks::kEncoderDescriptorOutput]), (Shape{3, 4, 32}));
    const NetworkSpec pair = networks::pair_correlation_spec(f.h, f.w);
    const NetworkSpec expert = networks::pose_expert_spec(3, f.h, f.w);
    const NetworkSpec gate = networks::gate_spec(5, f.h, f.w);
    for (const NetworkSpec* s : {&pair, &expert, &gate}) EXPECT_TRUE(s->status.ok()) << s->name << " " << w;
    EXPECT_EQ(expert.tensor_shape(expert.outputs[0]), (Shape{1, 1, networks::kPoseOutputs}));
    EXPECT_EQ(gate.tensor_shape(gate.outputs[0]), (Shape{1, 1, 6}));
    EXPECT_STREQ(expert.name, "expert3");
    // The weights do not depend on the camera: same parameter count everywhere.
    EXPECT_EQ(parameters(expert), parameters(networks::pose_expert_spec(3, 12, 16)));
    EXPECT_LE(parameters(expert), 50000);
  }
  const NetworkSpec graph = networks::graph_scorer_spec();
  ASSERT_TRUE(graph.status.ok());
  EXPECT_EQ(graph.tensor_shape(graph.outputs[0]), (Shape{1, 1, 1}));
  const NetworkSpec depth = networks::depth_prior_spec(240, 320);
  ASSERT_TRUE(depth.status.ok()) << depth.status.what;
  EXPECT_EQ(depth.tensor_shape(depth.outputs[0]), (Shape{120, 160, 1}));
}

TEST(NetworkSpecs, BuildThenCheckRoundTripsAndMismatchesNameTheLayer) {
  const NetworkSpec spec = networks::encoder_spec(96, 128);
  test::ConstantNetwork values(spec, QuantParams{0.05f, 0});
  Graph g;
  ASSERT_TRUE(build_graph(spec, values.values(), g).ok()) << g.status().what;
  EXPECT_TRUE(check_graph(spec, g).status.ok());
  // The same weights at another size (a KITTI frame): the same structure.
  Graph wide;
  ASSERT_TRUE(build_graph(networks::encoder_spec(56, 200), values_of(g), wide).ok());
  EXPECT_TRUE(check_graph(networks::encoder_spec(56, 200), wide).status.ok());

  const SpecMismatch size = check_graph(networks::encoder_spec(96, 136), g);
  EXPECT_FALSE(size.status.ok());
  EXPECT_STREQ(size.layer, "image");
  NetworkSpec other = spec;
  other.layers[2].activation = Activation::kRelu6;
  Graph g2;
  ASSERT_TRUE(build_graph(other, values.values(), g2).ok());
  const SpecMismatch act = check_graph(spec, g2);
  EXPECT_EQ(act.status.kind, ErrorKind::kBadShape);
  EXPECT_STREQ(act.layer, "conv3");
  EXPECT_EQ(act.status.index, 2);
  const SpecMismatch count = check_graph(networks::graph_scorer_spec(), g);
  EXPECT_FALSE(count.status.ok());
}

TEST(NetworkSpecs, BuilderRejectsABadDefinition) {
  NetworkSpecBuilder b("bad");
  const auto x = b.input("x", Shape{2, 2, 4});
  (void)b.grid_pool("grid", x, 3, 4);  // larger than the map
  EXPECT_EQ(b.spec().status.kind, ErrorKind::kBadShape);
  EXPECT_EQ(b.linear("after", x, 3, Activation::kNone), -1);
}

// The engine layers the networks added, against their float references.
TEST(ResampleLayers, UpsampleCopiesAndGridMeanMatchesFloat) {
  Prng prng(11);
  for (const Shape in : {Shape{7, 25, 3}, Shape{12, 16, 5}, Shape{5, 9, 2}}) {
    Graph g;
    const auto x = g.add_input(in, QuantParams{0.03f, -7});
    const auto grid = g.add_grid_pool(x, 3, 4);
    g.mark_output(grid);
    const auto s = test::int8_vs_float(g, prng);
    EXPECT_LE(s.max_lsb, 0.5 + 1e-4) << in.h << "x" << in.w;  // one rounding of an exact mean

    Graph u;
    const auto y = u.add_input(in, QuantParams{0.03f, -7});
    u.mark_output(u.add_upsample2x(y));
    Interpreter interp;
    ASSERT_TRUE(interp.configure(u).ok());
    test::fill_random(interp.tensor(y), prng);
    std::vector<std::int8_t> src(interp.tensor(y).begin(), interp.tensor(y).end());
    ASSERT_TRUE(interp.invoke().ok());
    const auto out = interp.tensor(u.outputs()[0]);
    for (std::int32_t r = 0; r < 2 * in.h; ++r) {
      for (std::int32_t c = 0; c < 2 * in.w; ++c) {
        for (std::int32_t ch = 0; ch < in.c; ++ch) {
          ASSERT_EQ(out[static_cast<std::size_t>((r * 2 * in.w + c) * in.c + ch)],
                    src[static_cast<std::size_t>(((r / 2) * in.w + c / 2) * in.c + ch)]);
        }
      }
    }
    EXPECT_LE(test::int8_vs_float(u, prng).max_lsb, 1e-4);  // a copy: float rounding only
  }
}

TEST(ResampleLayers, GridCellsAreAdaptiveAvgPoolsCells) {
  // A 1 x 7 row into 3 cells: [0, 3), [2, 5), [4, 7), as AdaptiveAvgPool2d.
  Graph g;
  const auto x = g.add_input(Shape{1, 7, 1}, QuantParams{1.0f, 0});
  g.mark_output(g.add_grid_pool(x, 1, 3));
  Interpreter interp;
  ASSERT_TRUE(interp.configure(g).ok());
  const std::int8_t row[] = {3, 6, 9, 30, 60, -90, 0};
  std::memcpy(interp.tensor(x).data(), row, sizeof(row));
  ASSERT_TRUE(interp.invoke().ok());
  const auto out = interp.tensor(g.outputs()[0]);
  EXPECT_EQ(out[0], 6);    // (3 + 6 + 9) / 3
  EXPECT_EQ(out[1], 33);   // (9 + 30 + 60) / 3
  EXPECT_EQ(out[2], -10);  // (60 - 90 + 0) / 3
}

}  // namespace
}  // namespace uno::nn
