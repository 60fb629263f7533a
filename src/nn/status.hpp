// nn::Status: the engine's error as a value. It owns no heap memory (the
// message is a string literal), so configure-time and load-time checks can
// report a failure without allocating, and invoke() can return one at all.
#pragma once

#include <cstdint>

namespace uno::nn {

enum class ErrorKind : std::uint8_t {
  kNone = 0,
  kCapacity,        // a fixed capacity (tensors, layers, inputs) is exceeded
  kBadShape,        // a shape is empty, negative or does not fit the layer
  kBadQuant,        // a scale is not positive and finite, or a zero point is out of range
  kBadParams,       // a layer parameter (kernel, stride, padding, window) is invalid
  kBadTensor,       // a tensor index does not name an existing tensor
  kMissingWeights,  // a layer that needs weights has none
  kNotConfigured,   // invoke() before a successful configure()
  kTruncated,       // the model file ends before a field it announces
  kBadMagic,        // the model file does not start with the model magic
  kBadVersion,      // the model file's format version is not this engine's
  kBadChecksum,     // the model file's CRC-32 does not match its bytes
  kBadLayerKind,    // the model file names a layer kind this engine does not know
  kTrailingBytes,   // the model file has bytes after its checksum
};

struct Status {
  ErrorKind kind = ErrorKind::kNone;
  const char* what = "";    // static text naming the failed check
  std::int32_t index = -1;  // the layer, tensor or byte offset concerned, -1 when none

  bool ok() const { return kind == ErrorKind::kNone; }
};

inline Status ok_status() { return {}; }
inline Status fail(ErrorKind kind, const char* what, std::int32_t index = -1) { return {kind, what, index}; }

const char* error_kind_name(ErrorKind kind);

}  // namespace uno::nn

// Returns the Status of expr from the calling function if it failed.
#define UNO_NN_TRY(expr)                             \
  do {                                               \
    const ::uno::nn::Status uno_nn_status_ = (expr); \
    if (!uno_nn_status_.ok()) return uno_nn_status_; \
  } while (0)
