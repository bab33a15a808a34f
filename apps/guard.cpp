#include "guard.hpp"

#include "commands.hpp"

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/config/archive.hpp"

#include <exception>
#include <ostream>

namespace swarmtrack::cli {

int runGuarded(const std::function<int()>& command, std::ostream& err) {
  try {
    return command();
  } catch (const config::ConfigError& e) {
    err << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const InternalError& e) {
    err << "swarmtrack: internal error: " << e.what() << "\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    err << "swarmtrack: internal error: " << e.what() << "\n";
    return kExitFailure;
  } catch (...) {
    err << "swarmtrack: internal error: an exception that is not a std::exception\n";
    return kExitFailure;
  }
}

}  // namespace swarmtrack::cli
