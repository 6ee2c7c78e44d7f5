#pragma once
// Config structs list their fields once, in `template <class V> void Visit(V& v)`, as
//   v("x_vel_reward", x_vel_reward, "weight of the clipped forward-speed term");
// That single list drives overrides (key = value, unknown keys are errors naming the key),
// descriptions (`skillbridge tasks --describe`) and the non-default dump of a run.
// Field types: double, int, bool.
#include <string>
#include <type_traits>
#include <vector>

#include "env/config_parse.h"

namespace sb::env {

// One field of a config, as text.
struct ConfigField {
  std::string name;
  std::string value;  // formatted with FormatConfigValue
  std::string doc;    // unit and meaning
};

namespace internal {

struct Describer {
  std::vector<ConfigField>* out;
  template <class T>
  void operator()(const char* name, T& field, const char* doc) {
    out->push_back({name, FormatConfigValue(field), doc});
  }
};

struct Assigner {
  const ConfigOverride* item;
  bool found = false;
  template <class T>
  void operator()(const char* name, T& field, const char* /*doc*/) {
    if (item->key != name) return;
    field = ParseConfigValue<T>(*item);
    found = true;
  }
};

}  // namespace internal

// Every field of `config` with its current value, in Visit order.
template <class Config>
std::vector<ConfigField> DescribeConfig(const Config& config) {
  std::vector<ConfigField> out;
  internal::Describer d{&out};
  const_cast<Config&>(config).Visit(d);  // Visit only reads through Describer
  return out;
}

// The fields whose value differs from a default-constructed Config.
template <class Config>
std::vector<ConfigField> NonDefaultFields(const Config& config) {
  const auto now = DescribeConfig(config);
  const auto def = DescribeConfig(Config{});
  std::vector<ConfigField> out;
  for (size_t i = 0; i < now.size(); ++i)
    if (now[i].value != def[i].value) out.push_back(now[i]);
  return out;
}

// Applies overrides in order. Throws InputError naming the source, line and key for an unknown
// key (listing the valid ones) or a value of the wrong type; `config` is unchanged then.
template <class Config>
void ApplyOverrides(const std::vector<ConfigOverride>& items, Config* config) {
  Config copy = *config;
  for (const auto& item : items) {
    internal::Assigner a{&item};
    copy.Visit(a);
    if (!a.found) {
      std::vector<std::string> names;
      for (const auto& f : DescribeConfig(copy)) names.push_back(f.name);
      ThrowUnknownKey(item, names);
    }
  }
  *config = copy;
}

}  // namespace sb::env
