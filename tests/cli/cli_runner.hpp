// Runs the built `uno` binary as a user would, for the CLI tests.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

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

inline CommandResult run_uno(const std::string& args) {
  const std::string command = std::string(UNO_CLI_LAUNCHER) + UNO_CLI_PATH + " " + args + " 2>&1";
  CommandResult result;
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) result.output += buffer;
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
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
