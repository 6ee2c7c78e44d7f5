#pragma once
// Helpers for tests that write files or run commands: a scratch directory, a directory's
// listing, a command's output and ffprobe's description of a video.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

namespace sb::testing {

// A fresh directory, removed when the test ends: <temp>/<prefix><name>_<pid>, or, when the
// environment variable `keep_env` is set, <that>/<name>, kept for inspection.
class ScratchDir {
 public:
  ScratchDir(const std::string& name, const char* keep_env, const std::string& prefix) {
    namespace fs = std::filesystem;
    const char* keep = std::getenv(keep_env);
    keep_ = keep != nullptr;
    path = (keep_ ? fs::path(keep) / name
                  : fs::temp_directory_path() / (prefix + name + "_" + std::to_string(::getpid())))
               .string();
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    if (!keep_) std::filesystem::remove_all(path, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string path;

 private:
  bool keep_ = false;
};

// Names of the files in dir.
inline std::vector<std::string> Listing(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  return names;
}

// A command's standard output.
inline std::string RunCommand(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) out.append(buffer, n);
  ::pclose(pipe);
  return out;
}

// ffprobe's key=value description of the first video stream, frames counted by decoding.
inline std::map<std::string, std::string> Probe(const std::string& path) {
  const std::string out = RunCommand(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,pix_fmt,width,height,nb_read_frames,duration -of default=nw=1 '" +
      path + "'");
  std::map<std::string, std::string> fields;
  std::stringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    const size_t eq = line.find('=');
    if (eq != std::string::npos) fields[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return fields;
}

}  // namespace sb::testing
