#include <cstdio>

int main() {
  std::printf("uno %s\n", "0.1.0");
  return 0;
}
