#pragma once
// What the binding files share: one Bind* function per Python type, and the conversions every
// one of them uses. Only the binding files include pybind11; env_handle and vec_env stay plain
// C++ so they can be reasoned about (and stepped without the GIL) on their own.
#include <atomic>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include "env/env.h"
#include "env_handle.h"

namespace sb::py {

namespace pyb = pybind11;

void BindEnv(pyb::module_& m);
void BindVecEnv(pyb::module_& m);
void BindPolicy(pyb::module_& m);
void BindBench(pyb::module_& m);
void BindRun(pyb::module_& m);

// A float64 numpy array holding a copy of v.
pyb::array_t<double> ToNumpy(const Eigen::VectorXd& v);

// Checks that `value` is a floating-point array (or a sequence numpy turns into one) of exactly
// `shape`, then copies it, as float64, into out (row-major). Raises TypeError for another dtype
// and skillbridge.InputError (a ValueError) for another shape, both naming `what`.
void CopyFloatArray(pyb::handle value, const std::vector<pyb::ssize_t>& shape, const char* what,
                    double* out);

// The spec as a dict (the Python side wraps it in skillbridge.TaskSpec).
pyb::dict SpecToDict(const env::EnvSpec& spec, const std::vector<std::string>& reward_terms);

// Marks an object (an env, a vector env: `what`) busy for the duration of a call; a call from
// another thread meanwhile raises ValueError. why: the GIL is released while C++ steps, so a
// second Python thread could otherwise step or close the same object at once.
class BusyGuard {
 public:
  BusyGuard(std::atomic<bool>* busy, const char* what) : busy_(busy) {
    if (busy_->exchange(true))
      throw pyb::value_error(std::string("the ") + what +
                             " is in use by another thread (one call at a time)");
  }
  ~BusyGuard() { busy_->store(false); }
  BusyGuard(const BusyGuard&) = delete;
  BusyGuard& operator=(const BusyGuard&) = delete;

 private:
  std::atomic<bool>* busy_;
};

}  // namespace sb::py
