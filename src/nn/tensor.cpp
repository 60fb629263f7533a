#include "nn/tensor.hpp"

#include <cmath>

#include "nn/requantize.hpp"
#include "nn/status.hpp"

namespace uno::nn {

bool valid_quant(const QuantParams& q) {
  return std::isfinite(q.scale) && q.scale > 0.0f && q.zero_point >= -128 && q.zero_point <= 127;
}

ActivationRange activation_range(Activation act, const QuantParams& out) {
  ActivationRange r;
  if (act == Activation::kNone) return r;
  r.min = out.zero_point > -128 ? out.zero_point : -128;
  if (act == Activation::kRelu6) {
    // 6 / scale and round are exact IEEE operations: the same integer everywhere
    // (in double, so a tiny scale cannot overflow a 32-bit long on armhf).
    const double top = out.zero_point + std::round(6.0 / static_cast<double>(out.scale));
    r.max = top < 127.0 ? static_cast<std::int32_t>(top) : 127;
  }
  return r;
}

const char* error_kind_name(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kNone: return "ok";
    case ErrorKind::kCapacity: return "capacity exceeded";
    case ErrorKind::kBadShape: return "bad shape";
    case ErrorKind::kBadQuant: return "bad quantisation";
    case ErrorKind::kBadParams: return "bad layer parameters";
    case ErrorKind::kBadTensor: return "bad tensor index";
    case ErrorKind::kMissingWeights: return "missing weights";
    case ErrorKind::kNotConfigured: return "not configured";
    case ErrorKind::kTruncated: return "truncated";
    case ErrorKind::kBadMagic: return "bad magic";
    case ErrorKind::kBadVersion: return "unsupported version";
    case ErrorKind::kBadChecksum: return "checksum mismatch";
    case ErrorKind::kBadLayerKind: return "unknown layer kind";
    case ErrorKind::kTrailingBytes: return "trailing bytes";
  }
  return "unknown";
}

}  // namespace uno::nn
