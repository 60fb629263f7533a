// What the MoE's gate and graph did, beside loss.csv (--moe runs only):
//   moe.csv         step,tau,balance,kept_share,usage0..usageN (pairs per expert, 0 = geometric)
//   gate_pairs.csv  step,pair,expert,kept,rotation_deg,translation_per_depth
// one row per pair of the logged steps' batches, from which the experts'
// motion classes are read (rotation and translation of the chosen candidate,
// self-estimated). Appended at every log step, like timing.csv; a resumed
// run may repeat the rows logged after its last checkpoint.
#pragma once

#include <cstdint>
#include <string>

#include "train/trainer.hpp"
#include "uno/result.hpp"

namespace uno::train {

std::string moe_csv_path(const std::string& out_dir);
std::string gate_pairs_csv_path(const std::string& out_dir);

Status append_moe_log(const std::string& out_dir, std::int64_t step, int learned_experts, const MoeStats& stats);

}  // namespace uno::train
