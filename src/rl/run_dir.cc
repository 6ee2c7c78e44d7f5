#include "rl/run_dir.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "common/atomic_file.h"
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

void TrimProgressCsv(const std::string& path, int iterations) {
  if (!std::filesystem::exists(path)) return;
  std::istringstream in(ReadFile(path));
  std::string line, out;
  for (int number = 1; std::getline(in, line); ++number) {
    if (number == 1) {  // the header
      out += line + "\n";
      continue;
    }
    if (line.empty()) continue;
    const std::string field = line.substr(0, line.find(','));
    long long iteration = 0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), iteration);
    if (ec != std::errc() || end != field.data() + field.size())
      throw InputError(path + ":" + std::to_string(number) + ": field 'iteration': value '" +
                       field.substr(0, 40) + "': not an integer (a corrupt progress.csv)");
    if (iteration <= iterations) out += line + "\n";
  }
  WriteFileAtomic(path, out);
}

std::string NumberedCheckpointPath(const std::string& dir, int iteration) {
  char name[64];
  std::snprintf(name, sizeof(name), "/checkpoint_%05d.sbck", iteration);
  return dir + name;
}

}  // namespace sb::rl
