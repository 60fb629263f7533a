// uno-train: self-supervised training of UNO's networks (train_run.hpp).
#include <csignal>
#include <cstdio>
#include <cstdlib>

#include "train/train_options.hpp"
#include "train/train_run.hpp"

namespace {

volatile std::sig_atomic_t g_interrupted = 0;

// The loop finishes its step, writes a checkpoint and exits; a second
// Ctrl-C kills at once (the last checkpoint stays intact: they are renamed
// into place).
void on_sigint(int) {
  if (g_interrupted != 0) std::_Exit(uno::train::kExitInterrupted);
  g_interrupted = 1;
}

}  // namespace

int main(int argc, char** argv) {
  auto options = uno::train::parse_train_options(argc, argv);
  if (!options) {
    std::fprintf(stderr, "uno-train: %s\n", options.error().message.c_str());
    return static_cast<int>(options.error().code);
  }
  if (options->help) {
    std::fputs(uno::train::train_usage(), stdout);
    return 0;
  }
  std::signal(SIGINT, on_sigint);
  std::signal(SIGTERM, on_sigint);
  return uno::train::run_training(*options, &g_interrupted);
}
