#pragma once
// Text form of config values, shared by every config's Visit-driven text round trip
// (TrainerConfig, HrlConfig): exact for doubles (%.17g), strict on parse.
#include <charconv>
#include <cstdio>
#include <string>
#include <type_traits>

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

}  // namespace sb::rl
