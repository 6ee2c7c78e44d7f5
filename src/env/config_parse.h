#pragma once
// A TOML subset for config overrides: one `key = value` per line (or several separated by ',' on
// the command line), '#' starts a comment, values are numbers, true/false, or quoted strings
// (quotes are stripped). Sections, arrays and tables are rejected with the line named.
#include <string>
#include <string_view>
#include <vector>

namespace sb::env {

struct ConfigOverride {
  std::string key;
  std::string value;   // raw text, quotes stripped
  std::string source;  // file name or "--set"
  int line = 0;        // 1-based line in source; 0 for command-line items
};

// Parses a file's text. Throws InputError "source:line: ..." on malformed lines.
std::vector<ConfigOverride> ParseConfigText(std::string_view text, const std::string& source);

// Parses "k1=v1,k2=v2" (a command-line --set value). Throws InputError naming the item.
std::vector<ConfigOverride> ParseConfigList(std::string_view text, const std::string& source);

// Typed value parsing (std::from_chars, whole string); throws InputError naming key and value.
template <class T>
T ParseConfigValue(const ConfigOverride& item);
template <>
double ParseConfigValue<double>(const ConfigOverride& item);
template <>
int ParseConfigValue<int>(const ConfigOverride& item);
template <>
bool ParseConfigValue<bool>(const ConfigOverride& item);

std::string FormatConfigValue(double value);  // shortest round-trip form
std::string FormatConfigValue(int value);
std::string FormatConfigValue(bool value);

[[noreturn]] void ThrowUnknownKey(const ConfigOverride& item,
                                  const std::vector<std::string>& valid);

// Where an override came from, for messages: "file.toml:3" or "--set".
std::string OverrideLocation(const ConfigOverride& item);

}  // namespace sb::env
