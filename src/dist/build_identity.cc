#include "dist/build_identity.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <vector>

#include "build_info.h"

namespace sb::dist {

namespace {

constexpr uint64_t kFnvOffset = 14695981039346656037ull;
constexpr uint64_t kFnvPrime = 1099511628211ull;

uint64_t Fnv1a(const char* data, size_t n, uint64_t h) {
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= kFnvPrime;
  }
  return h;
}

std::string Hex(uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

std::string Fnv1aHex(const std::string& bytes) {
  return Hex(Fnv1a(bytes.data(), bytes.size(), kFnvOffset));
}

std::string ExecutableDigest() {
  std::ifstream in("/proc/self/exe", std::ios::binary);
  if (!in) return "unknown";
  uint64_t h = kFnvOffset;
  std::vector<char> buf(1 << 20);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h = Fnv1a(buf.data(), static_cast<size_t>(in.gcount()), h);
  }
  const std::string tag = std::string(kVersion) + "/" + kBuildFlavor;
  return Hex(Fnv1a(tag.data(), tag.size(), h));
}

}  // namespace sb::dist
