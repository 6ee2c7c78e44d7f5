#pragma once
// Where the repository's data (robots/, docs/) lives: $SKILLBRIDGE_ROOT if set, else the source
// tree the binary was built from.
#include <cstdlib>
#include <string>

#include "build_info.h"

namespace sb {

inline std::string RepoRoot() {
  if (const char* root = std::getenv("SKILLBRIDGE_ROOT"); root && *root) return root;
  return kSourceRoot;
}

inline std::string RepoPath(const std::string& relative) { return RepoRoot() + "/" + relative; }

}  // namespace sb
