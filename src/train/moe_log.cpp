#include "train/moe_log.hpp"

#include <cstdio>
#include <filesystem>
#include <vector>

namespace uno::train {
namespace {

// Opens for appending; writes `header` first when the file is new.
std::FILE* open_log(const std::string& path, const std::string& header) {
  const bool fresh = !std::filesystem::exists(path);
  std::FILE* f = std::fopen(path.c_str(), "a");
  if (f != nullptr && fresh) std::fputs(header.c_str(), f);
  return f;
}

}  // namespace

std::string moe_csv_path(const std::string& out_dir) { return out_dir + "/moe.csv"; }
std::string gate_pairs_csv_path(const std::string& out_dir) { return out_dir + "/gate_pairs.csv"; }

Status append_moe_log(const std::string& out_dir, std::int64_t step, int learned_experts, const MoeStats& stats) {
  std::string header = "step,tau,balance,kept_share";
  for (int k = 0; k <= learned_experts; ++k) header += ",usage" + std::to_string(k);
  std::FILE* moe = open_log(moe_csv_path(out_dir), header + "\n");
  std::FILE* pairs = open_log(gate_pairs_csv_path(out_dir),
                              "step,pair,expert,kept,rotation_deg,translation_per_depth\n");
  const bool ok = moe != nullptr && pairs != nullptr;
  if (ok) {
    std::vector<int> usage(static_cast<std::size_t>(learned_experts) + 1, 0);
    for (const int k : stats.chosen) {
      if (k >= 0 && k <= learned_experts) ++usage[static_cast<std::size_t>(k)];
    }
    std::fprintf(moe, "%lld,%.6g,%.6g,%.6g", static_cast<long long>(step), stats.tau, stats.balance, stats.kept_share);
    for (const int u : usage) std::fprintf(moe, ",%d", u);
    std::fputc('\n', moe);
    for (std::size_t i = 0; i < stats.chosen.size(); ++i) {
      std::fprintf(pairs, "%lld,%zu,%d,%d,%.6g,%.6g\n", static_cast<long long>(step), i, stats.chosen[i], stats.kept[i],
                   stats.rotation_deg[i], stats.translation_per_depth[i]);
    }
  }
  if (moe != nullptr) std::fclose(moe);
  if (pairs != nullptr) std::fclose(pairs);
  return ok ? ok_status() : runtime_error("cannot append to the MoE logs in '" + out_dir + "'");
}

}  // namespace uno::train
