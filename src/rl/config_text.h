#pragma once
// Text form of config values, and the Visit-driven text round trip of a whole config, shared by
// TrainerConfig and HrlConfig: exact for doubles (%.17g), strict on parse.
#include <charconv>
#include <cstdio>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/error.h"

namespace sb::rl {

template <class T>
std::string ConfigValueToText(const T& value) {
  if constexpr (std::is_same_v<T, std::string>) {
    return value;
  } else if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_floating_point_v<T>) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.17g", value);
    return buf;
  } else {
    return std::to_string(value);
  }
}

// Parses the whole text into value; returns false (value untouched) otherwise.
template <class T>
bool ConfigValueFromText(const std::string& text, T* value) {
  if constexpr (std::is_same_v<T, std::string>) {
    *value = text;
    return true;
  } else if constexpr (std::is_same_v<T, bool>) {
    if (text != "true" && text != "false") return false;
    *value = text == "true";
    return true;
  } else {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, *value);
    return ec == std::errc() && ptr == end && !text.empty();
  }
}

// Every field of `config` as (name, text), in Visit order.
template <class Config>
std::vector<std::pair<std::string, std::string>> ConfigFieldsToText(const Config& config) {
  std::vector<std::pair<std::string, std::string>> out;
  Config copy = config;  // Visit takes its fields by reference
  auto visitor = [&](const std::string& name, auto& field) {
    out.emplace_back(name, ConfigValueToText(field));
  };
  copy.Visit(visitor);
  return out;
}

// Whether field `name` of Config holds text (config files quote it, even when empty).
template <class Config>
bool IsTextField(const std::string& name) {
  bool text = false;
  Config probe;
  auto visitor = [&](const std::string& field_name, auto& field) {
    if (field_name == name) text = std::is_same_v<std::decay_t<decltype(field)>, std::string>;
  };
  probe.Visit(visitor);
  return text;
}

// Sets field `name` of `config` from text; InputError "<source>: field '<name>': ..." for an
// unknown name or a text that is not a value of the field's type.
template <class Config>
void SetConfigFieldFromText(const std::string& source, const std::string& name,
                            const std::string& text, Config* config) {
  bool found = false;
  auto visitor = [&](const std::string& field_name, auto& field) {
    if (field_name != name) return;
    found = true;
    using T = std::decay_t<decltype(field)>;
    if (!ConfigValueFromText(text, &field))
      throw InputError(source + ": field '" + name + "': value '" + text + "': not a valid " +
                       (std::is_same_v<T, bool>       ? "boolean (true|false)"
                        : std::is_floating_point_v<T> ? "number"
                                                      : "integer"));
  };
  config->Visit(visitor);
  if (!found) throw InputError(source + ": field '" + name + "': unknown setting");
}

}  // namespace sb::rl
