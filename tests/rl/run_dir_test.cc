// rl/run_dir.h: trimming progress.csv on resume, and refusing a corrupt one with file and line.
#include "rl/run_dir.h"

#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "common/atomic_file.h"
#include "common/error.h"

namespace sb::rl {
namespace {

struct TempCsv {
  std::string path = (std::filesystem::temp_directory_path() /
                      ("sb_run_dir_test_" + std::to_string(::getpid()) + ".csv"))
                         .string();
  ~TempCsv() { std::filesystem::remove(path); }
};

TEST_CASE("TrimProgressCsv keeps the header and the checkpoint's iterations") {
  const TempCsv csv;
  WriteFileAtomic(csv.path, "iteration,reward\n1,0.5\n2,0.6\n\n3,0.7\n");
  TrimProgressCsv(csv.path, 2);
  CHECK(ReadFile(csv.path) == "iteration,reward\n1,0.5\n2,0.6\n");
  TrimProgressCsv(csv.path + ".absent", 2);  // no file: nothing to do
  CHECK(!std::filesystem::exists(csv.path + ".absent"));
}

TEST_CASE("a corrupt progress.csv is an InputError naming the file and line, file untouched") {
  const TempCsv csv;
  for (const std::string bad : {"x1", "", "2.5", "3abc", "99999999999999999999"}) {
    CAPTURE(bad);
    const std::string text = "iteration,reward\n1,0.5\n" + bad + ",0.6\n";
    WriteFileAtomic(csv.path, text);
    const std::string where = csv.path + ":3: field 'iteration': value '" + bad + "'";
    CHECK_THROWS_WITH_AS(TrimProgressCsv(csv.path, 5), doctest::Contains(where.c_str()),
                         InputError);
    CHECK(ReadFile(csv.path) == text);
  }
}

}  // namespace
}  // namespace sb::rl
