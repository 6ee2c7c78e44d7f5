#include "rl/run_dir.h"

#include <cstdio>
#include <filesystem>

#include "common/error.h"

namespace sb::rl {

std::ofstream OpenProgressCsv(const std::string& dir, const std::string& header) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw InputError(dir + ": cannot create the output directory");
  const std::string path = dir + "/progress.csv";
  const bool fresh = !fs::exists(path) || fs::file_size(path) == 0;
  if (!fresh) {
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    if (first != header)
      throw InputError(path + ": its header is not this run's (" + first.substr(0, 60) +
                       "...); a different kind of run or an older column layout");
  }
  std::ofstream csv(path, std::ios::app);
  if (!csv) throw InputError(path + ": cannot open for appending");
  if (fresh) csv << header << "\n" << std::flush;
  return csv;
}

std::string NumberedCheckpointPath(const std::string& dir, int iteration) {
  char name[64];
  std::snprintf(name, sizeof(name), "/checkpoint_%05d.sbck", iteration);
  return dir + name;
}

}  // namespace sb::rl
