#pragma once
// The message of the InputError a call throws, for the tests of what a refusal says.
#include <string>

#include "common/error.h"

namespace sb::testing {

// The message of the InputError `f` throws ("" if it throws none).
template <class F>
std::string InputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace sb::testing
