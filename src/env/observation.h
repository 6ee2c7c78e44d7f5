#pragma once
// Named observation groups laid out in a flat vector (algorithms.md 0.1): groups are appended in
// the environment's raw order and tile [0, obs_dim). Networks later walk them alphabetically.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/error.h"
#include "env/env.h"

namespace sb::env {

// Builds the group table of an EnvSpec.
class ObsLayout {
 public:
  ObsLayout& Add(const std::string& name, int size) {
    SB_CHECK(size > 0, "group '" << name << "' size " << size);
    for (const auto& g : groups_) SB_CHECK(g.name != name, "duplicate group '" << name << "'");
    groups_.push_back({name, dim_, size});
    dim_ += size;
    return *this;
  }
  int dim() const { return dim_; }
  const std::vector<ObsGroup>& groups() const { return groups_; }
  void WriteTo(EnvSpec* spec) const {
    spec->obs_dim = dim_;
    spec->obs_groups = groups_;
  }

 private:
  std::vector<ObsGroup> groups_;
  int dim_ = 0;
};

// The slice of `obs` belonging to `group` (a view; valid while obs lives).
inline Eigen::Ref<const Eigen::VectorXd> GroupSlice(const Eigen::VectorXd& obs,
                                                    const ObsGroup& group) {
  SB_CHECK(group.start + group.size <= obs.size(),
           "group '" << group.name << "' [" << group.start << ", " << group.start + group.size
                     << ") outside obs of size " << obs.size());
  return obs.segment(group.start, group.size);
}

// Throws LogicError unless the groups tile [0, obs_dim) in order.
inline void CheckGroupsTile(const EnvSpec& spec) {
  int next = 0;
  for (const auto& g : spec.obs_groups) {
    SB_CHECK(g.start == next, spec.task << ": group '" << g.name << "' starts at " << g.start
                                        << ", expected " << next);
    next += g.size;
  }
  SB_CHECK(next == spec.obs_dim, spec.task << ": groups cover " << next << " of " << spec.obs_dim);
}

}  // namespace sb::env
