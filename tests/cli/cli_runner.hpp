// Runs the built `uno` binary as a user would, for the CLI tests.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "support/build_paths.hpp"

// The cross build's emulator before the binary ("qemu-aarch64 -L / "; see
// tests/cli/CMakeLists.txt); empty everywhere else.
#ifndef UNO_CLI_LAUNCHER
#define UNO_CLI_LAUNCHER ""
#endif

namespace uno::test {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line, stdout and stderr together.
inline CommandResult run_shell(const std::string& command) {
  CommandResult result;
  std::FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) result.output += buffer;
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline CommandResult run_uno(const std::string& args) {
  return run_shell(std::string(UNO_CLI_LAUNCHER) + cli_path() + " " + args);
}

// `uno ARGS`, sent SIGINT (Ctrl-C) after `seconds` by coreutils' timeout;
// --preserve-status: the exit code is uno's own.
inline CommandResult run_uno_interrupted(int seconds, const std::string& args) {
  return run_shell("timeout --preserve-status -s INT " + std::to_string(seconds) + " " + UNO_CLI_LAUNCHER + cli_path() +
                   " " + args);
}

// `uno ARGS`, sent SIGINT once `partial` (the run's OUT.partial, flushed
// line by line) holds `lines` lines: the run is then under way whatever
// the machine's speed, where a fixed delay let a fast run end first. The
// exit code is uno's own.
inline CommandResult run_uno_interrupted_after_lines(const std::filesystem::path& partial, int lines,
                                                     const std::string& args) {
  const std::string count = "$(cat '" + partial.string() + "' 2>/dev/null | wc -l)";
  return run_shell(std::string(UNO_CLI_LAUNCHER) + cli_path() + " " + args +
                   " 2>&1 & pid=$!; while kill -0 $pid 2>/dev/null && [ " + count + " -lt " + std::to_string(lines) +
                   " ]; do sleep 0.01; done; kill -INT $pid 2>/dev/null; wait $pid");
}

// The counts of the run summary's "frames N  with pose M" (found = false
// when the output has no such line; stderr may come before it).
struct SummaryCounts {
  bool found = false;
  unsigned long long frames = 0;
  unsigned long long with_pose = 0;
};

inline SummaryCounts summary_counts(const std::string& output) {
  SummaryCounts counts;
  for (auto at = output.find("frames "); at != std::string::npos && !counts.found; at = output.find("frames ", at + 1)) {
    counts.found = std::sscanf(output.c_str() + at, "frames %llu with pose %llu", &counts.frames, &counts.with_pose) == 2;
  }
  return counts;
}

inline std::size_t line_count(const std::string& text) {
  std::size_t lines = 0;
  for (char c : text) lines += c == '\n' ? 1 : 0;
  return lines;
}

inline std::string last_line(const std::string& text) {
  std::string trimmed = text;
  while (!trimmed.empty() && trimmed.back() == '\n') trimmed.pop_back();
  const auto pos = trimmed.rfind('\n');
  return pos == std::string::npos ? trimmed : trimmed.substr(pos + 1);
}

inline void write_file(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace uno::test
