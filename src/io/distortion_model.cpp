#include "io/distortion_model.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>

#include "io/parsed_calibration.hpp"

namespace uno::io {
namespace {

constexpr std::array<std::pair<std::string_view, DistortionFamily>, 9> kNames = {{
    {"none", DistortionFamily::kNone},
    {"radtan", DistortionFamily::kRadTan},
    {"radial-tangential", DistortionFamily::kRadTan},
    {"plumb_bob", DistortionFamily::kRadTan},
    {"rational_polynomial", DistortionFamily::kRadTan},
    {"equidistant", DistortionFamily::kEquidistant},
    {"equi", DistortionFamily::kEquidistant},
    {"fisheye", DistortionFamily::kEquidistant},
    {"kannala_brandt", DistortionFamily::kEquidistant},
}};

constexpr std::size_t kRadTanCoeffs = 5;       // k1 k2 p1 p2 k3
constexpr std::size_t kEquidistantCoeffs = 4;  // k1 k2 k3 k4
// OpenCV's vector lengths: plumb bob without / with k3, rational (k4..k6),
// thin prism (s1..s4), tilted sensor (tx, ty).
constexpr std::array<std::size_t, 5> kOpenCvRadTanLengths = {4, 5, 8, 12, 14};

bool all_zero(const std::vector<double>& values, std::size_t from) {
  return std::all_of(values.begin() + static_cast<std::ptrdiff_t>(std::min(from, values.size())), values.end(),
                     [](double v) { return v == 0.0; });
}

std::string count_text(std::size_t count) { return std::to_string(count) + (count == 1 ? " value" : " values"); }

}  // namespace

std::optional<DistortionFamily> distortion_family_from_name(std::string_view name) {
  for (const auto& [known, family] : kNames) {
    if (name == known) return family;
  }
  return std::nullopt;
}


bool assign_distortion(DistortionFamily family, const std::vector<double>& coeffs, CameraIntrinsics* k,
                       std::string* problem) {
  k->dist.fill(0.0);
  switch (family) {
    case DistortionFamily::kNone:
      if (!all_zero(coeffs, 0)) {
        *problem = "distortion model 'none' with non-zero coefficients";
        return false;
      }
      k->type = CameraModelType::kPinhole;
      return true;
    case DistortionFamily::kRadTan: {
      const bool known_length =
          std::find(kOpenCvRadTanLengths.begin(), kOpenCvRadTanLengths.end(), coeffs.size()) != kOpenCvRadTanLengths.end();
      if (!known_length) {
        *problem = "radial-tangential needs k1 k2 p1 p2 [k3] (4 or 5 values; OpenCV's 8, 12 or 14 with zero extra terms), got " +
                   count_text(coeffs.size());
        return false;
      }
      if (!all_zero(coeffs, kRadTanCoeffs)) {
        *problem = "distortion terms past k3 (rational, thin prism, tilt) are not supported; they must be zero";
        return false;
      }
      std::copy_n(coeffs.begin(), std::min(coeffs.size(), kRadTanCoeffs), k->dist.begin());
      k->type = radtan_or_pinhole(*k);
      return true;
    }
    case DistortionFamily::kEquidistant:
      if (coeffs.size() != kEquidistantCoeffs) {
        *problem = "equidistant (Kannala-Brandt) needs k1 k2 k3 k4, got " + count_text(coeffs.size());
        return false;
      }
      std::copy_n(coeffs.begin(), kEquidistantCoeffs, k->dist.begin());
      k->type = CameraModelType::kKannalaBrandt;
      return true;
  }
  *problem = "unknown distortion family";
  return false;
}

}  // namespace uno::io
