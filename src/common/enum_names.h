#pragma once
// An enum's names as one table, read both ways: NameOf to print a value, ValueOf to parse one,
// NameList for the error that lists what a parser accepts. One table per enum keeps the
// printed names, the parsed names and the error's list from drifting apart.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace sb {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

// The name of `value`, or `unknown` when the table lacks it.
template <class E, std::size_t N>
constexpr const char* NameOf(const EnumName<E> (&table)[N], E value, const char* unknown = "?") {
  for (const EnumName<E>& e : table)
    if (e.value == value) return e.name;
  return unknown;
}

// The value named `name`, or nullopt.
template <class E, std::size_t N>
std::optional<E> ValueOf(const EnumName<E> (&table)[N], std::string_view name) {
  for (const EnumName<E>& e : table)
    if (name == e.name) return e.value;
  return std::nullopt;
}

// "a, b, c": the names in table order.
template <class E, std::size_t N>
std::string NameList(const EnumName<E> (&table)[N]) {
  std::string all;
  for (const EnumName<E>& e : table) all += (all.empty() ? "" : ", ") + std::string(e.name);
  return all;
}

}  // namespace sb
