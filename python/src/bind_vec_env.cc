// skillbridge._core.VecEnv: numpy batches in and out of VecEnv, the GIL released while the
// sub-envs step on their threads. The output arrays are allocated here and filled in place.
#include <atomic>
#include <optional>

#include <pybind11/stl.h>

#include "bindings.h"
#include "common/error.h"
#include "vec_env.h"

namespace sb::py {
namespace {

class PyVecEnv {
 public:
  PyVecEnv(const std::string& task, int num_envs, int num_threads, const MakeOptions& options,
           AutoresetMode mode)
      : vec_(task, num_envs, num_threads, options, mode),
        actions_(static_cast<size_t>(num_envs) * vec_.spec().act_dim) {}

  pyb::dict spec() const { return SpecToDict(vec_.spec(), vec_.reward_term_names()); }
  int num_envs() const { return vec_.num_envs(); }
  int num_threads() const { return vec_.num_threads(); }

  // seeds: one per sub-env (None: its own stream).
  pyb::array_t<double> Reset(const std::vector<std::optional<uint64_t>>& seeds) {
    BusyGuard busy(&busy_, "vector env");
    if (static_cast<int>(seeds.size()) != vec_.num_envs())
      throw InputError("reset: " + std::to_string(seeds.size()) + " seeds for " +
                       std::to_string(vec_.num_envs()) + " sub-envs");
    pyb::array_t<double> obs({vec_.num_envs(), vec_.spec().obs_dim});
    double* data = obs.mutable_data();
    {
      pyb::gil_scoped_release release;
      vec_.Reset(seeds, data);
    }
    return obs;
  }

  // (obs, rewards, terminated, truncated, success, physics_diverged, reset, terms, final_obs);
  // final_obs is None in next-step mode
  pyb::tuple Step(pyb::handle actions) {
    BusyGuard busy(&busy_, "vector env");
    const int n = vec_.num_envs(), obs_dim = vec_.spec().obs_dim;
    const int k = static_cast<int>(vec_.reward_term_names().size());
    CopyFloatArray(actions, {n, vec_.spec().act_dim}, "actions", actions_.data());
    pyb::array_t<double> obs({n, obs_dim}), reward(n), terms({n, k});
    pyb::array_t<bool> terminated(n), truncated(n), success(n), diverged(n), reset(n);
    const bool same_step = vec_.autoreset_mode() == AutoresetMode::kSameStep;
    pyb::object final_obs = pyb::none();
    double* final_data = nullptr;
    if (same_step) {
      pyb::array_t<double> f({n, obs_dim});
      final_data = f.mutable_data();
      final_obs = f;
    }
    const VecStepOut out{
        obs.mutable_data(),       reward.mutable_data(),  terminated.mutable_data(),
        truncated.mutable_data(), success.mutable_data(), diverged.mutable_data(),
        reset.mutable_data(),     terms.mutable_data(),   final_data};
    {
      pyb::gil_scoped_release release;
      vec_.Step(actions_.data(), out);
    }
    return pyb::make_tuple(obs, reward, terminated, truncated, success, diverged, reset, terms,
                           final_obs);
  }

  // The seed of each sub-env's current episode.
  pyb::array_t<uint64_t> EpisodeSeeds() const {
    pyb::array_t<uint64_t> out(vec_.num_envs());
    for (int i = 0; i < vec_.num_envs(); ++i) out.mutable_data()[i] = vec_.episode_seed(i);
    return out;
  }

  void Close() {
    BusyGuard busy(&busy_, "vector env");
    vec_.Close();
  }
  bool closed() const { return vec_.closed(); }

 private:
  VecEnv vec_;
  std::vector<double> actions_;
  std::atomic<bool> busy_{false};
};

}  // namespace

void BindVecEnv(pyb::module_& m) {
  pyb::class_<PyVecEnv>(m, "VecEnv")
      .def(pyb::init([](const std::string& task, int num_envs, int num_threads,
                        const std::string& reward,
                        const std::vector<std::pair<std::string, std::string>>& config,
                        bool randomize, const std::string& autoreset_mode) {
             AutoresetMode mode = AutoresetMode::kNextStep;
             if (autoreset_mode == "same_step")
               mode = AutoresetMode::kSameStep;
             else if (autoreset_mode != "next_step")
               throw InputError("autoreset_mode: value '" + autoreset_mode +
                                "': expected 'next_step' or 'same_step'");
             return std::make_unique<PyVecEnv>(task, num_envs, num_threads,
                                               MakeOptions{reward, config, randomize}, mode);
           }),
           pyb::arg("task"), pyb::arg("num_envs"), pyb::arg("num_threads") = 1,
           pyb::arg("reward") = "sparse",
           pyb::arg("config") = std::vector<std::pair<std::string, std::string>>{},
           pyb::arg("randomize") = true, pyb::arg("autoreset_mode") = "next_step")
      .def_property_readonly("spec", &PyVecEnv::spec)
      .def_property_readonly("num_envs", &PyVecEnv::num_envs)
      .def_property_readonly("num_threads", &PyVecEnv::num_threads)
      .def("reset", &PyVecEnv::Reset, pyb::arg("seeds"))
      .def("step", &PyVecEnv::Step, pyb::arg("actions"))
      .def("episode_seeds", &PyVecEnv::EpisodeSeeds)
      .def("close", &PyVecEnv::Close)
      .def_property_readonly("closed", &PyVecEnv::closed);
}

}  // namespace sb::py
