#pragma once
// What ranks compare before a run spans them (docs/distributed.md): digests of text and of the
// running executable, so that a rank on another build or configuration is refused before work.
#include <string>

namespace sb::dist {

// 64-bit FNV-1a of bytes, as 16 hex digits (an identity check, not a cryptographic hash).
std::string Fnv1aHex(const std::string& bytes);
// The digest of this process's executable file (/proc/self/exe), with the version and build
// flavour; "unknown" when the file cannot be read.
std::string ExecutableDigest();

}  // namespace sb::dist
