// A main() for a harness without libFuzzer, to profile it (perf, valgrind) or to compare builds:
// runs LLVMFuzzerTestOneInput on each FILE, ROUNDS times over, and prints the executions and
// their wall time. Usage: <harness built with this> ROUNDS FILE...
// (docs/reliability.md, "Speed", gives the build line.)
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) __attribute__((weak));

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s ROUNDS FILE...\n", argv[0]);
    return 2;
  }
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  const int rounds = std::atoi(argv[1]);
  std::vector<std::string> inputs;
  for (int i = 2; i < argc; ++i) {
    std::ifstream f(argv[i], std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    inputs.push_back(s.str());
  }
  const auto start = std::chrono::steady_clock::now();
  long executions = 0;
  for (int r = 0; r < rounds; ++r) {
    for (const std::string& in : inputs) {
      LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(in.data()), in.size());
      ++executions;
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%ld executions in %.2f s wall\n", executions, s);
  return 0;
}
