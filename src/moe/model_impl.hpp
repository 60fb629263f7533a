// The inside of uno::Model: the loaded bundle and the name it came from.
#pragma once

#include <string>

#include "nn/networks/model_bundle.hpp"
#include "uno/model.hpp"

namespace uno {

class Model::Impl {
 public:
  nn::ModelBundle bundle;
  std::string name;  // the file, or what the caller called the bytes
};

namespace moe {

// The bytes of the default model embedded at build time; empty when none.
std::span<const std::uint8_t> embedded_default_model();

}  // namespace moe
}  // namespace uno
