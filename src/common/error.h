#pragma once
// Three kinds of failure (docs/architecture.md): untrusted input throws InputError with
// "file:line: element 'name' field 'f': value 'v': problem"; programmer errors hit SB_CHECK,
// which is always on; physics divergence is counted in physics::Data, never thrown.
#include <sstream>
#include <stdexcept>
#include <string>

namespace sb {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class LogicError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace internal {
[[noreturn]] inline void CheckFailed(const char* cond, const char* file, int line,
                                     const std::string& msg) {
  std::ostringstream out;
  out << file << ":" << line << ": check failed: " << cond;
  if (!msg.empty()) out << ": " << msg;
  throw LogicError(out.str());
}
}  // namespace internal

}  // namespace sb

#define SB_CHECK(cond, msg)                                                           \
  do {                                                                                \
    if (!(cond)) {                                                                    \
      std::ostringstream sb_check_stream_;                                            \
      sb_check_stream_ << msg;                                                        \
      ::sb::internal::CheckFailed(#cond, __FILE__, __LINE__, sb_check_stream_.str()); \
    }                                                                                 \
  } while (0)
