// Model: UNO's learned networks (the frame encoder, the pose experts, the
// gate, the graph scorer, the depth prior; any subset), loaded once from a
// model file or from bytes and checked completely (format, CRC, every
// network against its definition). Hand it to Odometry::create to run the
// mixture of experts; without one the odometry is the geometric pipeline.
//
// Ownership: the Model owns its weights. An Odometry created with it
// borrows them, so the Model must outlive every Odometry using it; one Model
// may serve several Odometry objects (it is read-only after loading).
//
//   auto model = uno::Model::load("robot.unomodel");   // or Model::embedded()
//   if (!model) return model.error();                  // the message names the file and what is wrong
//   auto odo = uno::Odometry::create(camera, config, nullptr, nullptr, model->get());
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "uno/result.hpp"

namespace uno {

class Model {
 public:
  // A model file (format: src/nn/README.md). kUsage naming the file and the
  // problem (truncated, bad CRC, wrong version, a network that differs from
  // its definition, naming the network and layer).
  static Result<std::unique_ptr<Model>> load(const std::string& path);
  // The same from bytes (copied; `name` stands for the file in messages).
  static Result<std::unique_ptr<Model>> from_bytes(std::span<const std::uint8_t> bytes, const std::string& name);
  // The default model this binary was built with (src/nn/models/default.unomodel
  // at build time); nullptr when the build had none.
  static Result<std::unique_ptr<Model>> embedded();

  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  // N, the learned experts the model was trained with.
  int learned_experts() const;
  // Whether the model holds the named network ("encoder", "gate", "expert2", ...).
  bool has(const std::string& network) const;
  // "NAME (N learned experts: encoder pair gate expert1 ...)".
  std::string describe() const;

  class Impl;
  const Impl& impl() const { return *impl_; }

 private:
  explicit Model(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace uno
