#include "swarmtrack/core/check.hpp"

namespace swarmtrack::detail {

void failCheck(const char* condition, const std::string& message, const char* file, int line) {
  std::string text = std::string(file) + ":" + std::to_string(line) + ": check failed: " + condition;
  if (!message.empty()) text += ": " + message;
  throw InternalError(text);
}

}  // namespace swarmtrack::detail
