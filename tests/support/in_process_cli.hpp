// Runs one of the CLI's commands (uno_cli_commands) in the test's own
// process rather than as a child: under qemu-user no second emulator has to
// start, and a counter interposed on malloc sees everything the command
// does. Output goes to /dev/null; the exit code is what the test checks.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace uno::test {

using CliCommand = int (*)(int argc, const char* const* argv, std::FILE* out, std::FILE* err);

inline int run_cli(CliCommand command, const std::vector<std::string>& args) {
  std::vector<const char*> argv;
  argv.reserve(args.size());
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::FILE* discard = std::fopen("/dev/null", "w");
  if (discard == nullptr) return -1;
  const int rc = command(static_cast<int>(argv.size()), argv.data(), discard, discard);
  std::fclose(discard);
  return rc;
}

}  // namespace uno::test
