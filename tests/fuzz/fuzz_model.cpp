// The model-file loader (src/nn/model_loader.cpp) and the version-2 bundle
// reader (nn/networks/model_bundle): a model from another version, a file
// cut short or edited. The first input byte chooses how the rest is read:
// as a whole file, or as a payload that gets a valid envelope and CRC
// (version 1 or 2) so that mutations reach the records behind the checksum.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "nn/model.hpp"
#include "nn/networks/model_bundle.hpp"

namespace {

enum class Mode : std::uint8_t { kFile, kVersion1Payload, kVersion2Payload, kGraphBody, kCount };

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto mode = static_cast<Mode>(data[0] % static_cast<std::uint8_t>(Mode::kCount));
  const std::span<const std::uint8_t> rest(data + 1, size - 1);
  // Static: the loader replaces what a previous input left in them.
  static uno::nn::Model model;
  static uno::nn::ModelBundle bundle;
  switch (mode) {
    case Mode::kFile:
      (void)uno::nn::load_model(rest, model);
      (void)uno::nn::load_model_bundle(rest, bundle);
      break;
    case Mode::kVersion1Payload: (void)uno::nn::load_model(uno::nn::wrap_model_payload(1, rest), model); break;
    case Mode::kVersion2Payload:
      (void)uno::nn::load_model_bundle(uno::nn::wrap_model_payload(uno::nn::kModelBundleVersion, rest), bundle);
      break;
    case Mode::kGraphBody: (void)uno::nn::load_graph_body(rest, 0, model); break;
    default: break;
  }
  return 0;
}
