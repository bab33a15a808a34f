#pragma once
// Tests that cannot run under the sanitizers (whole reproductions, address-
// space limits) skip there and say why.
#include <gtest/gtest.h>

namespace swarmtrack::testing {

#ifdef SWARMTRACK_SANITIZED
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

}  // namespace swarmtrack::testing

// GTEST_SKIP must be in the test body itself: it returns from the function it is in.
#define SKIP_UNDER_SANITIZERS(why) \
  if (::swarmtrack::testing::kSanitized) GTEST_SKIP() << why
