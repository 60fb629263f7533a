#include <fstream>
#include <iterator>
#include <vector>

#include "moe/model_impl.hpp"

namespace uno::embedded {
std::span<const std::uint8_t> default_model();  // generated (cmake/uno_embed.cmake)
}  // namespace uno::embedded

namespace uno {
namespace moe {

std::span<const std::uint8_t> embedded_default_model() { return embedded::default_model(); }

}  // namespace moe

namespace {

std::string describe_failure(const std::string& name, const nn::BundleStatus& s) {
  std::string text = "model " + name + ": ";
  if (*s.network != '\0') text += std::string("network '") + s.network + "': ";
  if (*s.layer != '\0') text += std::string("layer '") + s.layer + "': ";
  text += s.status.what;
  text += std::string(" (") + nn::error_kind_name(s.status.kind);
  if (s.status.index >= 0) text += ", at " + std::to_string(s.status.index);
  return text + ")";
}

}  // namespace

Model::Model(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Model::~Model() = default;

Result<std::unique_ptr<Model>> Model::from_bytes(std::span<const std::uint8_t> bytes, const std::string& name) {
  auto impl = std::make_unique<Impl>();
  impl->name = name;
  const nn::BundleStatus s = nn::load_model_bundle(bytes, impl->bundle);
  if (!s.ok()) return usage_error(describe_failure(name, s));
  return std::unique_ptr<Model>(new Model(std::move(impl)));
}

Result<std::unique_ptr<Model>> Model::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return usage_error("model " + path + ": cannot open the file");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return usage_error("model " + path + ": read error");
  return from_bytes(bytes, path);
}

Result<std::unique_ptr<Model>> Model::embedded() {
  const std::span<const std::uint8_t> bytes = moe::embedded_default_model();
  if (bytes.empty()) return std::unique_ptr<Model>();
  return from_bytes(bytes, "(embedded default)");
}

int Model::learned_experts() const { return impl_->bundle.learned_experts(); }

bool Model::has(const std::string& network) const {
  const std::int32_t slot = nn::bundle_slot(network);
  return slot >= 0 && impl_->bundle.has(slot);
}

std::string Model::describe() const {
  std::string text = impl_->name + " (" + std::to_string(learned_experts()) + " learned experts:";
  for (std::int32_t slot = 0; slot < nn::kBundleSlots; ++slot) {
    if (impl_->bundle.has(slot)) text += std::string(" ") + nn::bundle_slot_name(slot);
  }
  return text + ")";
}

}  // namespace uno
