// The study's verdict rules on hand-made cell statistics: each claim holds,
// fails or is not significant as its rule says, and the effect shown is the
// one that decides the verdict.
#include "study.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace study = swarmtrack::experiments::study;

namespace {

// Approaches in the study's order: dynamic, coop06, fpc, uniform; 30 seeds.
study::Metric metric(std::vector<double> mean, double sd) {
  study::Metric m;
  m.sd.assign(mean.size(), sd);
  m.mean = std::move(mean);
  m.n = 30;
  return m;
}

study::CellResult cell() {
  study::CellResult c;
  c.steps = metric({1000, 1100, 1200, 1300}, 10);
  c.switches = metric({1, 2, 3, 4}, 0.1);
  c.interference = metric({0.1, 0.2, 0.3, 0.4}, 0.01);
  c.sinrDb = metric({5, 6, 1, 0}, 0.5);
  return c;
}

constexpr std::size_t kSteps = 0, kSinr = 3, kH = 4;

}  // namespace

TEST(StudyJudge, OrderingHoldsFailsOrIsNotSignificant) {
  auto c = cell();
  auto v = study::judgeClaim(kSteps, c);
  EXPECT_EQ(v.verdict, study::Verdict::kHolds);
  EXPECT_DOUBLE_EQ(v.effect, 100.0);  // every gap is 100 steps
  EXPECT_LT(v.low, 100.0);
  EXPECT_GT(v.high, 100.0);

  c.steps = metric({1000, 1100, 1050, 1300}, 10);  // coop06 > fpc, significantly
  v = study::judgeClaim(kSteps, c);
  EXPECT_EQ(v.verdict, study::Verdict::kFails);
  EXPECT_DOUBLE_EQ(v.effect, -50.0);

  c.steps = metric({1000, 1001, 1002, 1003}, 300);
  EXPECT_EQ(study::judgeClaim(kSteps, c).verdict, study::Verdict::kNotSignificant);
}

TEST(StudyJudge, SinrNeedsBothDynamicAndCoop06AboveThreeDb) {
  auto c = cell();
  auto v = study::judgeClaim(kSinr, c);
  EXPECT_EQ(v.verdict, study::Verdict::kHolds);
  EXPECT_DOUBLE_EQ(v.effect, 2.0);  // the lower of 5 and 6 dB, minus 3
  c.sinrDb = metric({5, 1, 1, 0}, 0.5);
  v = study::judgeClaim(kSinr, c);
  EXPECT_EQ(v.verdict, study::Verdict::kFails);
  EXPECT_DOUBLE_EQ(v.effect, -2.0);
}

TEST(StudyJudge, HeadlineShowsTheFailingReductionNotTheWidestOne) {
  auto c = cell();
  c.interference = metric({0.5, 0.6, 0.7, 1.0}, 0.01);  // 50 %: reaches 28 %
  c.steps = metric({1000, 1000, 1000, 1000}, 5);        // 0 %, tight: 33 points short
  c.switches = metric({0.9, 0.5, 0.4, 0.2}, 2.0);       // -350 %: the smallest margin, but its interval reaches 48 %
  const auto v = study::judgeClaim(kH, c);
  EXPECT_EQ(v.verdict, study::Verdict::kFails);
  EXPECT_NEAR(v.effect, -33.0, 1e-9);
  EXPECT_LT(v.high, 0.0);  // the interval shown lies below the paper's figure, as the verdict says

  c.interference = metric({0.5, 0.6, 0.7, 1.0}, 0.01);
  c.steps = metric({600, 700, 800, 1000}, 5);       // 40 %
  c.switches = metric({0.4, 0.5, 0.6, 1.0}, 0.01);  // 60 %
  const auto holds = study::judgeClaim(kH, c);
  EXPECT_EQ(holds.verdict, study::Verdict::kHolds);
  EXPECT_NEAR(holds.effect, 7.0, 1e-9);  // the smallest margin: steps, 40 - 33
}
