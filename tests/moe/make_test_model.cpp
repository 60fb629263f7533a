// Writes the constructed model the embedding test expects (argv[1]): run at
// build time, so the embedding mechanism is exercised on every build.
#include <cstdio>

#include "support/constructed_model.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const auto bytes = uno::nn::test::ConstructedModel({.learned_experts = 2, .forced_expert = 1}).bytes();
  std::FILE* f = std::fopen(argv[1], "wb");
  if (f == nullptr) return 1;
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  return std::fclose(f) == 0 && ok && !bytes.empty() ? 0 : 1;
}
