#include "app/action_csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "common/atomic_file.h"
#include "common/error.h"

namespace sb::app {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> SplitCommas(std::string_view line) {
  std::vector<std::string_view> out;
  size_t pos = 0;
  while (true) {
    const size_t comma = line.find(',', pos);
    out.push_back(Trim(
        line.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos)));
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  return out;
}

bool ParseDouble(std::string_view s, double* v) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), *v);
  return ec == std::errc() && ptr == s.data() + s.size();
}

}  // namespace

std::vector<Eigen::VectorXd> ParseActionCsv(std::string_view text, const std::string& path,
                                            int dim) {
  std::vector<Eigen::VectorXd> rows;
  int line_no = 0;
  bool first = true;
  // lines end at '\n', as std::getline splits them; a last line without one still counts
  for (size_t start = 0; start < text.size();) {
    const size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_no;
    const std::string_view trimmed = Trim(line);
    if (trimmed.empty() || trimmed.front() == '#') continue;
    const auto fields = SplitCommas(trimmed);
    double probe = 0.0;
    if (first && !ParseDouble(fields[0], &probe)) {
      first = false;
      continue;  // a header
    }
    first = false;
    const std::string where = path + ":" + std::to_string(line_no);
    if (static_cast<int>(fields.size()) != dim)
      throw InputError(where + ": expected " + std::to_string(dim) + " action values, got " +
                       std::to_string(fields.size()));
    Eigen::VectorXd a(dim);
    for (int c = 0; c < dim; ++c) {
      const std::string col =
          where + ": column " + std::to_string(c + 1) + ": value '" + std::string(fields[c]) + "'";
      if (!ParseDouble(fields[c], &a[c])) throw InputError(col + ": not a number");
      if (!std::isfinite(a[c])) throw InputError(col + ": not finite");
    }
    rows.push_back(std::move(a));
  }
  if (rows.empty()) throw InputError(path + ": no action rows");
  return rows;
}

std::vector<Eigen::VectorXd> ReadActionCsv(const std::string& path, int dim) {
  return ParseActionCsv(ReadFile(path), path, dim);
}

}  // namespace sb::app
