#include "train/export_model.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>

#include "core/prng.hpp"
#include "nn/networks/encoder.hpp"
#include "nn/networks/frame_encoder.hpp"
#include "nn/networks/model_bundle.hpp"
#include "train/quant_report.hpp"
#include "train/quantise_network.hpp"
#include "train/trainer_impl.hpp"

namespace uno::train {
namespace {

// Seeds of the calibration and held batches: apart from training's (seed, step).
constexpr std::uint64_t kCalibrationSalt = 0xCA11B4A7E;
constexpr std::uint64_t kHeldSalt = 0x4E1DF4A3E;
// Items of each held call run layer by layer in int8 (the per-layer table).
constexpr std::int64_t kLayerItemsPerCall = 4;

struct Networks {
  std::vector<std::string> order;  // for_each_module's
  FloatModules modules;
};

Networks float_networks(Trainer& trainer) {
  Networks n;
  trainer.impl().for_each_module([&](const char* name, torch::nn::Module& m) {
    n.order.emplace_back(name);
    n.modules[name] = dynamic_cast<SpecModuleImpl*>(&m);
  });
  return n;
}

void set_observers(Networks& n, const SpecModuleImpl::Observer& observer) {
  for (auto& [name, m] : n.modules) m->set_observer(observer);
}

const char* error_of(const nn::Status& s) { return s.ok() ? "" : s.what; }

// The quantisation of network `name`'s inputs that another network fixes
// (networks/README.md): the image, and data copied between networks.
Result<InputQuants> fixed_inputs(const std::string& name,
                                 const std::map<std::string, std::unique_ptr<QuantisedNetwork>>& done) {
  InputQuants q;
  const auto output_of = [&](const char* producer, std::int32_t output) -> Result<nn::QuantParams> {
    const auto it = done.find(producer);
    if (it == done.end()) return runtime_error("export: network '" + name + "' needs '" + producer + "' first");
    const QuantisedNetwork& p = *it->second;
    return p.tensor_quant[static_cast<std::size_t>(p.spec.outputs[static_cast<std::size_t>(output)])];
  };
  if (name == "encoder" || name == "depth") q[0] = nn::kImageInputQuant;
  if (name == "pair" || name == "graph") {
    const auto from = name == "pair" ? nn::networks::kEncoderFeatureOutput : nn::networks::kEncoderDescriptorOutput;
    auto f = output_of("encoder", from);
    if (!f) return f.error();
    q[0] = q[1] = *f;
  }
  if (name == "gate" || name.rfind("expert", 0) == 0) {
    auto v = output_of("pair", 0);
    if (!v) return v.error();
    q[0] = *v;
  }
  return q;
}

Status write_file(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) return runtime_error("export: cannot write '" + temp + "'");
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) return runtime_error("export: cannot rename '" + temp + "' to '" + path + "': " + ec.message());
  return ok_status();
}

Result<std::vector<std::uint8_t>> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return input_error("export: cannot read back '" + path + "'");
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Every network of the trainer, quantised in dependency order (the
// trainer's module order puts producers first).
Result<std::vector<std::uint8_t>> quantised_file(const Networks& n, const ActivationRecorder& recorder,
                                                 RangeStatistic statistic) {
  std::map<std::string, std::unique_ptr<QuantisedNetwork>> done;
  std::vector<nn::BundleNetwork> list;
  std::int32_t experts = 0;
  for (const std::string& name : n.order) {
    if (!recorder.has(name)) return runtime_error("export: network '" + name + "' never ran on the calibration");
    auto inputs = fixed_inputs(name, done);
    if (!inputs) return inputs.error();
    auto q = quantise_network(*n.modules.at(name), recorder, statistic, *inputs);
    list.push_back({&q->spec, &q->values});
    experts += name.rfind("expert", 0) == 0 ? 1 : 0;
    done[name] = std::move(q);
  }
  std::vector<std::uint8_t> bytes;
  const nn::BundleStatus s = nn::write_model_bundle(experts, list, bytes);
  if (!s.ok()) {
    return runtime_error(std::string("export: the model writer rejects network '") + s.network + "' (layer '" +
                         s.layer + "'): " + error_of(s.status));
  }
  return bytes;
}

struct Call {
  std::string network;
  std::vector<torch::Tensor> values;
};

Status report_errors(Trainer& trainer, Networks& n, const std::vector<SequenceFrames>& sequences,
                     const ExportOptions& o, const nn::ModelBundle& model, std::FILE* report) {
  std::vector<Call> calls;
  bool recording = false;  // measure_outputs runs the float modules too: not a call of the pipeline
  set_observers(n, [&](const nn::NetworkSpec& spec, const std::vector<torch::Tensor>& v) {
    if (recording) calls.push_back({spec.name, v});
  });
  LayerErrorMeter layers(model);
  OutputErrors outputs;
  Status status = ok_status();
  for (int i = 0; i < o.held_batches && status; ++i) {
    const TripletBatch batch = sample_batch(sequences, Prng::mix(o.seed, kHeldSalt), i, o.batch);
    calls.clear();
    recording = true;
    (void)trainer.evaluate(batch);
    recording = false;
    for (const Call& c : calls) {
      const nn::Status s = layers.add(n.modules.at(c.network)->spec(), c.values, kLayerItemsPerCall);
      if (!s.ok()) status = runtime_error("export: int8 run of '" + c.network + "': " + s.what);
    }
    if (const nn::Status s = measure_outputs(model, n.modules, batch, outputs); status && !s.ok()) {
      status = runtime_error(std::string("export: int8 outputs: ") + s.what);
    }
  }
  set_observers(n, {});
  if (!status) return status;
  layers.print(report);
  outputs.print(report);
  return ok_status();
}

}  // namespace

Status export_model(Trainer& trainer, const std::vector<SequenceFrames>& sequences, const ExportOptions& o,
                    std::FILE* report) {
  Networks n = float_networks(trainer);
  ActivationRecorder recorder;
  set_observers(n,
                [&](const nn::NetworkSpec& spec, const std::vector<torch::Tensor>& v) { recorder.observe(spec, v); });
  for (int i = 0; i < o.calibration_batches; ++i) {
    (void)trainer.evaluate(sample_batch(sequences, Prng::mix(o.seed, kCalibrationSalt), i, o.batch));
  }
  set_observers(n, {});
  auto bytes = quantised_file(n, recorder, o.statistic);
  if (!bytes) return bytes.error();
  UNO_TRY(write_file(o.path, *bytes));
  auto back = read_file(o.path);
  if (!back) return back.error();
  nn::ModelBundle model;
  if (const nn::BundleStatus s = nn::load_model_bundle(*back, model); !s.ok()) {
    return runtime_error("export: the runtime's loader rejects '" + o.path + "': " + error_of(s.status));
  }
  std::fprintf(
      report, "uno-train: wrote %s (%zu bytes, %d networks, %d learned experts), calibrated on %d x %d triplets (%s)\n",
      o.path.c_str(), back->size(), model.network_count(), model.learned_experts(), o.calibration_batches, o.batch,
      o.statistic == RangeStatistic::kMinMax ? "min/max" : "99.99 % quantiles");
  return report_errors(trainer, n, sequences, o, model, report);
}

}  // namespace uno::train
