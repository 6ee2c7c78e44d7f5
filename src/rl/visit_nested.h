#pragma once
// The rl configs list their fields in Visit, calling a visitor as v(name, field); a config nested
// in another (Adam's in PPO's, PPO's in the trainer's) is visited through it, each name prefixed
// ("vf_adam." + "beta1").
#include <string>

namespace sb::rl {

template <class V, class C>
void VisitNested(V& v, const std::string& prefix, C& nested) {
  auto prefixed = [&](const std::string& name, auto& field) { v(prefix + name, field); };
  nested.Visit(prefixed);
}

}  // namespace sb::rl
