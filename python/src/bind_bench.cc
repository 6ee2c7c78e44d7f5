// skillbridge._core._time_cpp_loop: the loop of `skillbridge bench env` (cmd_bench_env.cc,
// TimeSteps) in C++, inside the module, on actions the caller gives. scripts/bench_python.sh
// times the same loop from Python on the same actions and seeds (so both do the very same
// episodes), and the difference is the binding's cost per step.
#include <chrono>

#include <pybind11/stl.h>

#include "bindings.h"
#include "common/error.h"
#include "tasks/registry.h"

namespace sb::py {
namespace {

// Seconds for the timed steps after `warmup` steps; resets at episode ends draw ++seed.
double TimeCppLoop(const std::string& task, pyb::array_t<double, pyb::array::c_style> actions,
                   int warmup, uint64_t seed) {
  auto env = tasks::MakeTask(task, ToTaskOptions({}));
  const int act_dim = env->spec().act_dim;
  if (actions.ndim() != 2 || actions.shape(1) != act_dim || actions.shape(0) <= warmup)
    throw InputError("actions: expected (warmup + steps, " + std::to_string(act_dim) + ")");
  std::vector<Eigen::VectorXd> rows;
  for (pyb::ssize_t i = 0; i < actions.shape(0); ++i)
    rows.push_back(Eigen::Map<const Eigen::VectorXd>(actions.data(i, 0), act_dim));
  pyb::gil_scoped_release release;
  env->Reset(seed);
  const auto run = [&](int from, int to) {
    for (int i = from; i < to; ++i) {
      const env::StepResult s = env->Step(rows[i]);
      if (s.terminated || s.truncated) env->Reset(++seed);
    }
  };
  run(0, warmup);
  const auto start = std::chrono::steady_clock::now();
  run(warmup, static_cast<int>(rows.size()));
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void BindBench(pyb::module_& m) {
  m.def("_time_cpp_loop", &TimeCppLoop, pyb::arg("task"), pyb::arg("actions"), pyb::arg("warmup"),
        pyb::arg("seed"),
        "Seconds of bench env's C++ loop over actions[warmup:] (for scripts/bench_python.sh).");
}

}  // namespace sb::py
