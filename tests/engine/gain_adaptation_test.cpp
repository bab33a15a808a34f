#include "swarmtrack/engine/gain_adaptation.hpp"

#include <gtest/gtest.h>

using namespace swarmtrack;

// A hand-checked slot of eqs. (32)-(33): I_th = 1e-3 W for both.
TEST(GainAdaptation, HandCheckedSlot) {
  config::EngineConfig engine;  // thresholds 1e-3 W, k_max 50
  const PlannerGains start{10.0, 10.0};
  // I^U = 3.5e-3 W: k_rep += (3.5e-3 - 1e-3)/1e-3 = 2.5. I^J = 4e-4 W, below: k_jam unchanged.
  PlannerGains next = adaptGains(start, 3.5e-3, 4e-4, engine);
  EXPECT_DOUBLE_EQ(next.kRep, 12.5);
  EXPECT_DOUBLE_EQ(next.kJam, 10.0);
  // Jamming above threshold: k_jam += (2e-3 - 1e-3)/1e-3 = 1.
  next = adaptGains(next, 1e-3, 2e-3, engine);
  EXPECT_DOUBLE_EQ(next.kRep, 12.5);  // exactly at threshold: no change ("surpass")
  EXPECT_DOUBLE_EQ(next.kJam, 11.0);
}

TEST(GainAdaptation, CappedAtKMaxUnlessNone) {
  config::EngineConfig engine;
  engine.k_max = 20.0;
  PlannerGains next = adaptGains({10.0, 10.0}, 0.1, 0.05, engine);  // +99 and +49 uncapped
  EXPECT_DOUBLE_EQ(next.kRep, 20.0);
  EXPECT_DOUBLE_EQ(next.kJam, 20.0);
  engine.k_max.reset();
  next = adaptGains({10.0, 10.0}, 0.1, 0.05, engine);
  EXPECT_DOUBLE_EQ(next.kRep, 109.0);
  EXPECT_DOUBLE_EQ(next.kJam, 59.0);
}
