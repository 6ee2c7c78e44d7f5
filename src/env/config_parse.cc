#include "env/config_parse.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "common/error.h"
#include "env/closest_names.h"

namespace sb::env {

namespace {

std::string_view Trim(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

bool IsKeyChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.';
}

// Parses one "key = value" item; `where` prefixes error messages.
ConfigOverride ParseItem(std::string_view item, const std::string& source, int line,
                         const std::string& where) {
  const size_t eq = item.find('=');
  if (eq == std::string_view::npos)
    throw InputError(where + ": expected 'key = value', got '" + std::string(item) + "'");
  const std::string_view key = Trim(item.substr(0, eq));
  std::string_view value = Trim(item.substr(eq + 1));
  if (key.empty()) throw InputError(where + ": missing key before '='");
  for (char c : key)
    if (!IsKeyChar(c))
      throw InputError(where + ": key '" + std::string(key) + "': invalid character '" +
                       std::string(1, c) + "'");
  if (value.empty()) throw InputError(where + ": key '" + std::string(key) + "': missing value");
  if (value.front() == '[' || value.front() == '{')
    throw InputError(where + ": key '" + std::string(key) +
                     "': arrays and inline tables are not supported");
  if (value.front() == '"' || value.front() == '\'') {
    if (value.size() < 2 || value.back() != value.front())
      throw InputError(where + ": key '" + std::string(key) + "': unterminated string");
    value = value.substr(1, value.size() - 2);
  }
  return {std::string(key), std::string(value), source, line};
}

}  // namespace

std::vector<ConfigOverride> ParseConfigText(std::string_view text, const std::string& source) {
  std::vector<ConfigOverride> out;
  int line_no = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    const size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    ++line_no;
    pos = end + 1;
    // strip a comment that is not inside quotes
    bool in_quote = false;
    char quote = 0;
    for (size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (in_quote) {
        if (c == quote) in_quote = false;
      } else if (c == '"' || c == '\'') {
        in_quote = true;
        quote = c;
      } else if (c == '#') {
        line = line.substr(0, i);
        break;
      }
    }
    line = Trim(line);
    if (line.empty()) {
      if (end == text.size()) break;
      continue;
    }
    const std::string where = source + ":" + std::to_string(line_no);
    if (line.front() == '[') throw InputError(where + ": sections are not supported");
    out.push_back(ParseItem(line, source, line_no, where));
    if (end == text.size()) break;
  }
  return out;
}

std::vector<ConfigOverride> ParseConfigList(std::string_view text, const std::string& source) {
  std::vector<ConfigOverride> out;
  size_t pos = 0;
  while (pos <= text.size()) {
    const size_t end = std::min(text.find(',', pos), text.size());
    const std::string_view item = Trim(text.substr(pos, end - pos));
    if (!item.empty())
      out.push_back(ParseItem(item, source, 0, source + " '" + std::string(item) + "'"));
    if (end == text.size()) break;
    pos = end + 1;
  }
  return out;
}

std::string OverrideLocation(const ConfigOverride& item) {
  return item.line > 0 ? item.source + ":" + std::to_string(item.line) : item.source;
}

namespace {
[[noreturn]] void ThrowBadValue(const ConfigOverride& item, const std::string& what) {
  throw InputError(OverrideLocation(item) + ": key '" + item.key + "': value '" + item.value +
                   "': " + what);
}

// The whole value as a T by std::from_chars; else an InputError saying it is `not_a`.
template <class T>
T ParseWhole(const ConfigOverride& item, const char* not_a) {
  T v = 0;
  const char* b = item.value.data();
  const char* e = b + item.value.size();
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || ptr != e) ThrowBadValue(item, not_a);
  return v;
}
}  // namespace

template <>
double ParseConfigValue<double>(const ConfigOverride& item) {
  const double v = ParseWhole<double>(item, "not a number");
  if (!std::isfinite(v)) ThrowBadValue(item, "not finite");
  return v;
}

template <>
int ParseConfigValue<int>(const ConfigOverride& item) {
  return ParseWhole<int>(item, "not an integer");
}

template <>
bool ParseConfigValue<bool>(const ConfigOverride& item) {
  if (item.value == "true" || item.value == "1") return true;
  if (item.value == "false" || item.value == "0") return false;
  ThrowBadValue(item, "not a boolean (true, false, 1, 0)");
}

std::string FormatConfigValue(double value) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), value);
  return std::string(buf, ptr);
}
std::string FormatConfigValue(int value) { return std::to_string(value); }
std::string FormatConfigValue(bool value) { return value ? "true" : "false"; }

void ThrowUnknownKey(const ConfigOverride& item, const std::vector<std::string>& valid) {
  throw InputError(OverrideLocation(item) + ": unknown key '" + item.key +
                   "' (closest: " + JoinNames(ClosestNames(item.key, valid)) +
                   "; valid keys: " + JoinNames(valid) + ")");
}

}  // namespace sb::env
