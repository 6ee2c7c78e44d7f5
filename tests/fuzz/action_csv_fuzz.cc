// libFuzzer harness: replay's action CSV parser (app::ParseActionCsv). The first byte picks the
// action dimension (1 + byte % 12: walker2d's 6 and Jaco's 9 among them), the rest is the file.
// Any input must give rows of exactly that many finite numbers or throw InputError; anything
// else (a crash, a sanitizer report, another exception, a hang) is a bug.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "app/action_csv.h"
#include "fuzz/fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const int dim = 1 + data[0] % 12;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  sb::fuzz::ReadOrRefuse([&] {
    for (const Eigen::VectorXd& row : sb::app::ParseActionCsv(text, "fuzz.csv", dim)) {
      if (row.size() != dim || !row.allFinite()) std::abort();
    }
  });
  return 0;
}
