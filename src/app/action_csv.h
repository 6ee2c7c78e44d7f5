#pragma once
// The action CSV of `skillbridge replay`: one row of act_dim numbers per step. Its own file so
// that the parser can be tested and fuzzed without a task (tests/fuzz/action_csv_fuzz.cc).
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace sb::app {

// Rows of exactly `dim` finite numbers, separated by commas (blanks around a field ignored);
// blank lines and '#' comments are skipped, and a first row whose first field is not a number is
// taken as a header. `path` only names the file in errors. Throws InputError naming
// path:line, the column and the value, or "no action rows" when nothing is left.
std::vector<Eigen::VectorXd> ParseActionCsv(std::string_view text, const std::string& path,
                                            int dim);

// ParseActionCsv of the file at `path` (InputError if it cannot be read).
std::vector<Eigen::VectorXd> ReadActionCsv(const std::string& path, int dim);

}  // namespace sb::app
