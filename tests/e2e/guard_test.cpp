// The CLI's error mapping (apps/guard.cpp): bad input is exit 2, a bug exit 1
// with "internal error". Tested directly: no honest command line makes
// swarmtrack fail a check of its own.
#include "guard.hpp"

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/config/archive.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

namespace swarmtrack::cli {
namespace {

TEST(RunGuarded, PassesTheCommandsExitCodeThrough) {
  std::ostringstream err;
  EXPECT_EQ(runGuarded([] { return 0; }, err), 0);
  EXPECT_EQ(runGuarded([] { return 1; }, err), 1);
  EXPECT_EQ(err.str(), "");
}

TEST(RunGuarded, AConfigErrorIsBadInputWithItsMessage) {
  std::ostringstream err;
  const int code =
      runGuarded([]() -> int { throw config::ConfigError("s.yaml:3: world.uavs = 1: must be at least 2"); }, err);
  EXPECT_EQ(code, 2);
  EXPECT_EQ(err.str(), "error: s.yaml:3: world.uavs = 1: must be at least 2\n");
}

TEST(RunGuarded, AFailedCheckIsAnInternalErrorNamingFileLineConditionAndMessage) {
  std::ostringstream err;
  int line = 0;
  const int code = runGuarded(
      [&line]() -> int {
        const int groups = 0;
        line = __LINE__ + 1;
        SWARMTRACK_CHECK(groups >= 1, "need 1 <= M <= N");
        return 0;
      },
      err);
  EXPECT_EQ(code, 1);
  EXPECT_EQ(err.str(), std::string("swarmtrack: internal error: ") + __FILE__ + ":" + std::to_string(line) +
                           ": check failed: groups >= 1: need 1 <= M <= N\n");
}

TEST(RunGuarded, AnyOtherExceptionIsAnInternalError) {
  std::ostringstream err;
  EXPECT_EQ(runGuarded([]() -> int { throw std::runtime_error("cannot rename a.tmp to a"); }, err), 1);
  EXPECT_EQ(err.str(), "swarmtrack: internal error: cannot rename a.tmp to a\n");
  err.str("");
  // Bad input is a ConfigError; a std::invalid_argument is not taken for one.
  EXPECT_EQ(runGuarded([]() -> int { throw std::invalid_argument("stoull"); }, err), 1);
  EXPECT_EQ(err.str(), "swarmtrack: internal error: stoull\n");
  err.str("");
  EXPECT_EQ(runGuarded([]() -> int { throw 42; }, err), 1);
  EXPECT_NE(err.str().find("internal error"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace swarmtrack::cli
