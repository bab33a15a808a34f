#pragma once
// Internal preconditions. A failed check is a bug in swarmtrack, not bad
// input: it throws InternalError, which the CLI reports as "internal error"
// with exit 1. User errors are config::ConfigError (exit 2).

#include <stdexcept>
#include <string>

namespace swarmtrack {

/// A broken internal precondition; `what()` names the condition, file and line.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace detail {
[[noreturn]] void failCheck(const char* condition, const std::string& message, const char* file, int line);
}  // namespace detail

}  // namespace swarmtrack

/// Throws InternalError when `condition` is false. `message` is built only then.
#define SWARMTRACK_CHECK(condition, message)                                     \
  do {                                                                           \
    if (!(condition)) ::swarmtrack::detail::failCheck(#condition, (message), __FILE__, __LINE__); \
  } while (false)
