#include "io/live_frame_json.hpp"

#include <cstdio>
#include <cstring>

#include "io/base64.hpp"

namespace uno::io {
namespace {

#define UNO_LIVE_TIME R"({"type":"object","properties":{"sec":{"type":"integer"},"nsec":{"type":"integer"}}})"
#define UNO_LIVE_COLOR                                                             \
  R"({"type":"object","properties":{"r":{"type":"number"},"g":{"type":"number"},)" \
  R"("b":{"type":"number"},"a":{"type":"number"}}})"
#define UNO_LIVE_NUMBERS R"({"type":"array","items":{"type":"number"}})"

constexpr unsigned long long sec_of(std::uint64_t t_ns) { return t_ns / 1'000'000'000; }
constexpr unsigned long long nsec_of(std::uint64_t t_ns) { return t_ns % 1'000'000'000; }

// Appends snprintf's text at *at; false (and *at past capacity) when it does not fit.
template <typename... Args>
bool append(char* out, std::size_t capacity, std::size_t* at, const char* format, Args... args) {
  if (*at >= capacity) return false;
  const int n = std::snprintf(out + *at, capacity - *at, format, args...);
  if (n < 0 || static_cast<std::size_t>(n) >= capacity - *at) {
    *at = capacity;
    return false;
  }
  *at += static_cast<std::size_t>(n);
  return true;
}

// Plain text: through "%s", never as a format (a '%' in it would be read as one).
bool append(char* out, std::size_t capacity, std::size_t* at, const char* text) {
  return append(out, capacity, at, "%s", text);
}

bool append_numbers(char* out, std::size_t capacity, std::size_t* at, const double* values, std::size_t count) {
  bool ok = append(out, capacity, at, "[");
  for (std::size_t i = 0; i < count && ok; ++i) ok = append(out, capacity, at, "%s%.9g", i > 0 ? "," : "", values[i]);
  return ok && append(out, capacity, at, "]");
}

// One foxglove.PointsAnnotation (type 1: POINTS) of the features whose has_landmark is `landmarks`.
bool append_points(char* out, std::size_t capacity, std::size_t* at, std::uint64_t t_ns,
                   std::span<const TrackedFeature> features, double sx, double sy, bool landmarks) {
  const char* color = landmarks ? R"({"r":0.1,"g":0.9,"b":0.2,"a":1})" : R"({"r":1,"g":0.6,"b":0,"a":1})";
  bool ok = append(out, capacity, at,
                   R"({"timestamp":{"sec":%llu,"nsec":%llu},"type":1,"outline_color":%s,"outline_colors":[],)"
                   R"("fill_color":%s,"thickness":3,"points":[)",
                   sec_of(t_ns), nsec_of(t_ns), color, color);
  bool first = true;
  for (const TrackedFeature& f : features) {
    if (f.has_landmark != landmarks || !ok) continue;
    // Pixel centres at integers in both images: centre-to-centre scaling.
    ok = append(out, capacity, at, R"(%s{"x":%.2f,"y":%.2f})", first ? "" : ",", (f.u_px + 0.5) * sx - 0.5,
                (f.v_px + 0.5) * sy - 0.5);
    first = false;
  }
  return ok && append(out, capacity, at, "]}");
}

// Appends the closing text; the length, or 0 if anything did not fit.
std::size_t close(bool ok, char* out, std::size_t capacity, std::size_t* at, const char* text) {
  return ok && append(out, capacity, at, "%s", text) ? *at : 0;
}

}  // namespace

const std::string_view kRawImageSchema =
    R"({"title":"foxglove.RawImage","type":"object","properties":{"timestamp":)" UNO_LIVE_TIME
    R"(,"frame_id":{"type":"string"},"width":{"type":"integer"},"height":{"type":"integer"},)"
    R"("encoding":{"type":"string"},"step":{"type":"integer"},"data":{"type":"string","contentEncoding":"base64"}}})";

const std::string_view kImageAnnotationsSchema =
    R"({"title":"foxglove.ImageAnnotations","type":"object","properties":{)"
    R"("circles":{"type":"array","items":{"type":"object"}},"texts":{"type":"array","items":{"type":"object"}},)"
    R"("points":{"type":"array","items":{"type":"object","properties":{"timestamp":)" UNO_LIVE_TIME
    R"(,"type":{"type":"integer","enum":[0,1,2,3,4]},)"
    R"("points":{"type":"array","items":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"}}}},)"
    R"("outline_color":)" UNO_LIVE_COLOR R"(,"outline_colors":{"type":"array","items":)" UNO_LIVE_COLOR
    R"(},"fill_color":)" UNO_LIVE_COLOR R"(,"thickness":{"type":"number"}}}}}})";

const std::string_view kCameraCalibrationSchema =
    R"({"title":"foxglove.CameraCalibration","type":"object","properties":{"timestamp":)" UNO_LIVE_TIME
    R"(,"frame_id":{"type":"string"},"width":{"type":"integer"},"height":{"type":"integer"},)"
    R"("distortion_model":{"type":"string"},"D":)" UNO_LIVE_NUMBERS R"(,"K":)" UNO_LIVE_NUMBERS
    R"(,"R":)" UNO_LIVE_NUMBERS R"(,"P":)" UNO_LIVE_NUMBERS "}}";

const std::string_view kStageTimesSchema =
    R"({"title":"uno.StageTimes","type":"object","properties":{"timestamp":)" UNO_LIVE_TIME
    R"(,"index":{"type":"integer"},"frames":{"type":"integer"},"tracked":{"type":"integer"},)"
    R"("landmarks":{"type":"integer"},"ms_per_frame":{"type":"object","additionalProperties":{"type":"number"}}}})";

#undef UNO_LIVE_TIME
#undef UNO_LIVE_COLOR
#undef UNO_LIVE_NUMBERS

LiveCalibration scaled_calibration(const CameraIntrinsics& camera, LiveImageSize image) {
  LiveCalibration c;
  c.width = image.width;
  c.height = image.height;
  const double sx = static_cast<double>(image.width) / camera.width;
  const double sy = static_cast<double>(image.height) / camera.height;
  c.fx = camera.fx * sx;
  c.fy = camera.fy * sy;
  c.cx = (camera.cx + 0.5) * sx - 0.5;
  c.cy = (camera.cy + 0.5) * sy - 0.5;
  // Distortion acts on normalised coordinates: scaling the image leaves it as it is.
  if (camera.type == CameraModelType::kKannalaBrandt) {
    c.distortion_model = "kannala_brandt";
    c.d_count = 4;
  }
  if (camera.type != CameraModelType::kPinhole) c.d = camera.dist;
  return c;
}

std::size_t format_raw_image(std::uint64_t t_ns, LiveImageSize size, std::span<const std::uint8_t> pixels, char* out,
                             std::size_t capacity) {
  std::size_t at = 0;
  bool ok = append(out, capacity, &at,
                   R"({"timestamp":{"sec":%llu,"nsec":%llu},"frame_id":"%.*s","width":%d,"height":%d,)"
                   R"("encoding":"mono8","step":%d,"data":")",
                   sec_of(t_ns), nsec_of(t_ns), static_cast<int>(kCameraFrameId.size()), kCameraFrameId.data(),
                   size.width, size.height, size.width);
  const std::size_t bytes = static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height);
  if (!ok || pixels.size() < bytes || at + base64_length(bytes) + 3 > capacity) return 0;
  at += base64_encode(pixels.first(bytes), out + at);
  return close(true, out, capacity, &at, "\"}");
}

std::size_t format_image_annotations(std::uint64_t t_ns, std::span<const TrackedFeature> features, double scale_x,
                                     double scale_y, char* out, std::size_t capacity) {
  std::size_t at = 0;
  bool ok = append(out, capacity, &at, R"({"circles":[],"texts":[],"points":[)");
  ok = ok && append_points(out, capacity, &at, t_ns, features, scale_x, scale_y, true);
  ok = ok && append(out, capacity, &at, ",");
  ok = ok && append_points(out, capacity, &at, t_ns, features, scale_x, scale_y, false);
  return close(ok, out, capacity, &at, "]}");
}

std::size_t format_camera_calibration(std::uint64_t t_ns, const LiveCalibration& c, char* out, std::size_t capacity) {
  std::size_t at = 0;
  const double k[9] = {c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1};
  const double r[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double p[12] = {c.fx, 0, c.cx, 0, 0, c.fy, c.cy, 0, 0, 0, 1, 0};
  bool ok = append(out, capacity, &at,
                   R"({"timestamp":{"sec":%llu,"nsec":%llu},"frame_id":"%.*s","width":%d,"height":%d,)"
                   R"("distortion_model":"%s","D":)",
                   sec_of(t_ns), nsec_of(t_ns), static_cast<int>(kCameraFrameId.size()), kCameraFrameId.data(), c.width,
                   c.height, c.distortion_model);
  ok = ok && append_numbers(out, capacity, &at, c.d.data(), c.d_count);
  ok = ok && append(out, capacity, &at, R"(,"K":)") && append_numbers(out, capacity, &at, k, 9);
  ok = ok && append(out, capacity, &at, R"(,"R":)") && append_numbers(out, capacity, &at, r, 9);
  ok = ok && append(out, capacity, &at, R"(,"P":)") && append_numbers(out, capacity, &at, p, 12);
  return close(ok, out, capacity, &at, "}");
}

StageTimesSample stage_times_since(const StageProfile& before, std::uint64_t frames_before, const LiveFrame& frame) {
  StageTimesSample s;
  s.t_ns = static_cast<std::uint64_t>(frame.t_ns < 0 ? 0 : frame.t_ns);
  s.index = frame.index;
  s.frames = frame.frames > frames_before ? frame.frames - frames_before : 0;
  for (std::size_t i = 0; i < frame.feature_count; ++i) {
    ++s.tracked;
    if (frame.features[i].has_landmark) ++s.landmarks;
  }
  for (std::size_t i = 0; i < s.ms_per_frame.size(); ++i) {
    const double ms = frame.stages[i].total_ms - before[i].total_ms;
    s.ms_per_frame[i] = s.frames > 0 ? ms / static_cast<double>(s.frames) : 0.0;
  }
  return s;
}

std::size_t format_stage_times(const StageTimesSample& s, char* out, std::size_t capacity) {
  std::size_t at = 0;
  bool ok = append(out, capacity, &at,
                   R"({"timestamp":{"sec":%llu,"nsec":%llu},"index":%llu,"frames":%llu,"tracked":%zu,"landmarks":%zu,)"
                   R"("ms_per_frame":{)",
                   sec_of(s.t_ns), nsec_of(s.t_ns), static_cast<unsigned long long>(s.index),
                   static_cast<unsigned long long>(s.frames), s.tracked, s.landmarks);
  double total_ms = 0;
  for (int i = 0; i < kVoStageCount && ok; ++i) {
    const double ms = s.ms_per_frame[static_cast<std::size_t>(i)];
    total_ms += ms;
    ok = append(out, capacity, &at, R"("%s":%.4g,)", to_string(static_cast<VoStage>(i)), ms);
  }
  ok = ok && append(out, capacity, &at, R"("total":%.4g)", total_ms);
  return close(ok, out, capacity, &at, "}}");
}

}  // namespace uno::io
