// The compiled core of the Python package `skillbridge` (python/skillbridge/__init__.py wraps it
// in Gymnasium's API). Errors: sb::InputError becomes skillbridge.InputError (a ValueError), a
// failed internal check (sb::LogicError) a RuntimeError; nothing reaches std::terminate.
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "bindings.h"
#include "build_info.h"
#include "common/error.h"
#include "common/rng.h"
#include "tasks/registry.h"

namespace sb::py {
namespace {

void BindTasks(pyb::module_& m) {
  m.def("task_names", &tasks::TaskNames, "Every registered task, in `skillbridge tasks` order.");
  m.def(
      "task_spec",
      [](const std::string& name, const std::string& reward,
         const std::vector<std::pair<std::string, std::string>>& config) {
        const tasks::TaskEntry& entry = tasks::FindTask(name);
        const env::EnvSpec spec = entry.spec(ToTaskOptions({reward, config, true}));
        pyb::dict d = SpecToDict(spec, {});
        d["complex"] = entry.complex;
        d["tags"] = entry.tags;
        return d;
      },
      pyb::arg("name"), pyb::arg("reward") = "sparse",
      pyb::arg("config") = std::vector<std::pair<std::string, std::string>>{},
      "The spec of a task without building its physics.");
}

void BindRng(pyb::module_& m) {
  m.def(
      "mix_seed", [](uint64_t seed, uint64_t stream) { return MixSeed(seed, stream); },
      pyb::arg("seed"), pyb::arg("stream") = 0, "The C++ MixSeed (SplitMix64 finaliser).");
  pyb::class_<Rng>(m, "Rng", "The C++ xoshiro256** generator (common/rng.h), bit for bit.")
      .def(pyb::init<uint64_t>(), pyb::arg("seed") = 0)
      .def("seed", &Rng::Seed, pyb::arg("seed"))
      .def("next_u64", &Rng::NextU64)
      .def(
          "uniform", [](Rng& r, double lo, double hi) { return r.Uniform(lo, hi); },
          pyb::arg("low") = 0.0, pyb::arg("high") = 1.0)
      .def("normal", &Rng::Normal);
}

}  // namespace

pyb::array_t<double> ToNumpy(const Eigen::VectorXd& v) {
  pyb::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

namespace {

std::string ShapeText(const pyb::array& a) {
  std::string s = "(";
  for (pyb::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string ShapeText(const std::vector<pyb::ssize_t>& shape) {
  std::string s = "(";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

}  // namespace

void CopyFloatArray(pyb::handle value, const std::vector<pyb::ssize_t>& shape, const char* what,
                    double* out) {
  pyb::array a = pyb::array::ensure(value);
  if (!a) throw pyb::type_error(std::string(what) + ": expected a numpy array of floats");
  const char kind = a.dtype().kind();
  if (kind != 'f')
    throw pyb::type_error(std::string(what) + ": dtype " + std::string(pyb::str(a.dtype())) +
                          ": expected floating point (float64; float32 is converted exactly)");
  bool same = a.ndim() == static_cast<pyb::ssize_t>(shape.size());
  for (size_t i = 0; same && i < shape.size(); ++i) same = a.shape(i) == shape[i];
  if (!same)
    throw InputError(std::string(what) + ": shape " + ShapeText(a) + ": expected " +
                     ShapeText(shape));
  // float32/float16 widen exactly; any strides are gathered into the row-major copy
  auto dense = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(a);
  if (!dense) throw pyb::error_already_set();
  std::copy(dense.data(), dense.data() + dense.size(), out);
}

pyb::dict SpecToDict(const env::EnvSpec& spec, const std::vector<std::string>& reward_terms) {
  pyb::dict d;
  d["task"] = spec.task;
  d["version"] = spec.version;
  d["robot"] = spec.robot;
  d["obs_dim"] = spec.obs_dim;
  d["act_dim"] = spec.act_dim;
  d["act_low"] = spec.act_low;
  d["act_high"] = spec.act_high;
  d["max_episode_steps"] = spec.max_episode_steps;
  d["dt"] = spec.dt;
  pyb::list groups;
  for (const auto& g : spec.obs_groups) groups.append(pyb::make_tuple(g.name, g.start, g.size));
  d["groups"] = groups;
  d["primitives"] = spec.primitives;
  d["reward_terms"] = reward_terms;
  return d;
}

}  // namespace sb::py

PYBIND11_MODULE(_core, m) {
  namespace py = sb::py;
  m.doc() = "skillbridge's compiled core; use the `skillbridge` package (docs/python.md)";
  pybind11::register_exception<sb::InputError>(m, "InputError", PyExc_ValueError);
  m.attr("build_flavor") = sb::kBuildFlavor;
  m.attr("__version__") = sb::kVersion;
  py::BindTasks(m);
  py::BindRng(m);
  py::BindEnv(m);
  py::BindVecEnv(m);
  py::BindPolicy(m);
  py::BindBench(m);
  py::BindRun(m);
}
