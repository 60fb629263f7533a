#include <array>
#include <cstdlib>
#include <cstring>

#include "frontend/kernels/frontend_kernels.hpp"

#if UNO_FRONTEND_HAVE_NEON
#include <sys/auxv.h>

#include <asm/hwcap.h>
#endif

namespace uno::frontend_kernels {
namespace {

constexpr int kMaxSets = 2;

struct Sets {
  std::array<const KernelSet*, kMaxSets> set{};
  int count = 0;
};

Sets detect_sets() {
  Sets s;
  s.set[static_cast<std::size_t>(s.count++)] = &reference::kSet;
#if UNO_FRONTEND_HAVE_AVX2
  if (__builtin_cpu_supports("avx2")) s.set[static_cast<std::size_t>(s.count++)] = &avx2::kSet;
#endif
#if UNO_FRONTEND_HAVE_NEON
  if ((getauxval(AT_HWCAP) & HWCAP_NEON) != 0) s.set[static_cast<std::size_t>(s.count++)] = &neon::kSet;
#endif
  return s;
}

const Sets& sets() {
  // Once (a function-local static: no heap, thread-safe).
  static const Sets s = detect_sets();
  return s;
}

const KernelSet* choose() {
  const char* forced = std::getenv("UNO_FRONTEND_KERNELS");
  if (forced != nullptr && std::strcmp(forced, "reference") == 0) return &reference::kSet;
  return sets().set[static_cast<std::size_t>(sets().count - 1)];
}

}  // namespace

std::span<const KernelSet* const> available() { return {sets().set.data(), static_cast<std::size_t>(sets().count)}; }

const KernelSet& active() {
  static const KernelSet* const chosen = choose();
  return *chosen;
}

}  // namespace uno::frontend_kernels
