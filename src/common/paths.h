#pragma once
// Where the repository's data (robots/, docs/) lives: $SKILLBRIDGE_ROOT if set, else the source
// tree the binary was built from.
#include <cstdlib>
#include <filesystem>
#include <string>

#include "build_info.h"
#include "common/error.h"

namespace sb {

inline std::string RepoRoot() {
  if (const char* root = std::getenv("SKILLBRIDGE_ROOT"); root && *root) return root;
  return kSourceRoot;
}

inline std::string RepoPath(const std::string& relative) { return RepoRoot() + "/" + relative; }

// RepoPath(relative) of a file the program cannot do without; an InputError naming it (`what`)
// and SKILLBRIDGE_ROOT when it is missing.
inline std::string RequiredRepoFile(const std::string& relative, const std::string& what) {
  const std::string path = RepoPath(relative);
  if (!std::filesystem::exists(path))
    throw InputError(path + ": " + what + " not found (set SKILLBRIDGE_ROOT to the repository)");
  return path;
}

// How files the project writes for others name a path: relative to the repository when it lies
// inside it (robots/walker2d/skills), absolute otherwise. FromStoredPath undoes it.
inline std::string ToStoredPath(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path absolute = fs::absolute(path).lexically_normal();
  const fs::path root = fs::absolute(RepoRoot()).lexically_normal();
  const fs::path relative = absolute.lexically_relative(root);
  if (relative.empty() || *relative.begin() == "..") return absolute.string();
  return relative.string();
}
inline std::string FromStoredPath(const std::string& stored) {
  namespace fs = std::filesystem;
  const fs::path p(stored);
  return (p.is_absolute() ? p : fs::path(RepoRoot()) / p).lexically_normal().string();
}

}  // namespace sb
