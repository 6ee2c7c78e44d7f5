// skillbridge._core.Policy: a trained skill (a train-skill run directory or a skills-library
// entry) acting on numpy observations with the same code, and so the same bits, as `eval`.
#include <optional>

#include <pybind11/stl.h>

#include "bindings.h"
#include "common/error.h"
#include "common/rng.h"
#include "hrl/skill_library.h"
#include "rl/trainer.h"
#include "tasks/registry.h"

namespace sb::py {
namespace {

class PyPolicy {
 public:
  PyPolicy(const std::string& dir, const std::string& checkpoint, uint64_t seed) : rng_(seed) {
    const std::string kind = hrl::ReadRunKind(dir);
    if (kind != hrl::kSkillKind)
      throw InputError(dir + "/" + hrl::kRunConfigFile + ": key 'kind': value '" + kind +
                       "': load_policy reads skill runs (train-skill, robots/<robot>/skills)");
    config_ = hrl::ReadRunConfig(dir);
    tasks::TaskOptions options;
    options.dense_reward = config_.reward == "dense";
    options.overrides = config_.task_overrides;
    spec_ = tasks::FindTask(config_.task).spec(options);  // no physics built
    checkpoint_ = checkpoint.empty() ? dir + "/" + hrl::kLatestCheckpointFile : checkpoint;
    policy_ = checkpoint.empty() ? hrl::LoadSkillFromDir(dir, spec_).policy
                                 : rl::Trainer::LoadPolicy(checkpoint, spec_);
    action_.resize(policy_.act_dim());
    obs_.resize(policy_.obs_dim());
  }

  // obs: (obs_dim,) -> (act_dim,), or (n, obs_dim) -> (n, act_dim), row by row in order.
  // Sampling draws from rng if given (a skillbridge.Rng, as eval's shared stream), else from
  // this policy's own.
  pyb::array_t<double> Act(pyb::handle obs, bool deterministic, Rng* rng) {
    Rng* r = rng != nullptr ? rng : &rng_;
    pyb::array a = pyb::array::ensure(obs);
    const int obs_dim = policy_.obs_dim(), act_dim = policy_.act_dim();
    if (a && a.ndim() == 2) {
      const pyb::ssize_t n = a.shape(0);
      std::vector<double> batch(static_cast<size_t>(n) * obs_dim);
      CopyFloatArray(a, {n, obs_dim}, "obs", batch.data());
      CheckFinite(batch.data(), batch.size());
      pyb::array_t<double> out({static_cast<int>(n), act_dim});
      double* o = out.mutable_data();
      for (pyb::ssize_t i = 0; i < n; ++i) {
        obs_ = Eigen::Map<const Eigen::VectorXd>(batch.data() + i * obs_dim, obs_dim);
        policy_.Act(obs_, deterministic, r, &ws_, action_);
        std::copy(action_.data(), action_.data() + act_dim, o + i * act_dim);
      }
      return out;
    }
    CopyFloatArray(obs, {obs_dim}, "obs", obs_.data());
    CheckFinite(obs_.data(), obs_dim);
    policy_.Act(obs_, deterministic, r, &ws_, action_);
    return ToNumpy(action_);
  }

  double Value(pyb::handle obs) {
    CopyFloatArray(obs, {policy_.obs_dim()}, "obs", obs_.data());
    CheckFinite(obs_.data(), policy_.obs_dim());
    return policy_.Value(obs_, &ws_);
  }

  pyb::dict Info() const {
    pyb::dict d;
    d["task"] = config_.task;
    d["reward"] = config_.reward;
    pyb::list overrides;
    for (const auto& o : config_.task_overrides) overrides.append(pyb::make_tuple(o.key, o.value));
    d["task_config"] = overrides;
    d["checkpoint"] = checkpoint_;
    d["obs_dim"] = policy_.obs_dim();
    d["act_dim"] = policy_.act_dim();
    d["input_groups"] = policy_.input_groups();
    d["spec"] = SpecToDict(spec_, {});
    return d;
  }

  void Seed(uint64_t seed) { rng_.Seed(seed); }

 private:
  static void CheckFinite(const double* x, size_t n) {
    for (size_t i = 0; i < n; ++i)
      if (!std::isfinite(x[i]))
        throw InputError("obs: element " + std::to_string(i) + " is not finite");
  }

  hrl::RunConfig config_;
  env::EnvSpec spec_;
  std::string checkpoint_;
  rl::ActorCritic policy_;
  rl::ActorCritic::ActWorkspace ws_;
  Rng rng_;
  Eigen::VectorXd obs_, action_;
};

}  // namespace

void BindPolicy(pyb::module_& m) {
  pyb::class_<PyPolicy>(m, "Policy")
      .def(pyb::init<const std::string&, const std::string&, uint64_t>(), pyb::arg("dir"),
           pyb::arg("checkpoint") = "", pyb::arg("seed") = 0)
      .def("act", &PyPolicy::Act, pyb::arg("obs"), pyb::arg("deterministic") = true,
           pyb::arg("rng") = nullptr)
      .def("value", &PyPolicy::Value, pyb::arg("obs"))
      .def("seed", &PyPolicy::Seed, pyb::arg("seed"))
      .def_property_readonly("info", &PyPolicy::Info);
}

}  // namespace sb::py
