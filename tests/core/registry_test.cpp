// The one registry shape and the config reader's typed choices.
#include "swarmtrack/core/registry.hpp"
#include "swarmtrack/association/config.hpp"
#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/config/archive.hpp"
#include "swarmtrack/engine/scenario_config.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace swarmtrack {
namespace {

struct Shape {
  virtual ~Shape() = default;
  [[nodiscard]] virtual int sides() const = 0;
};
struct Triangle final : Shape {
  [[nodiscard]] int sides() const override { return 3; }
};
struct Polygon final : Shape {
  explicit Polygon(int n) : n_(n) {}
  [[nodiscard]] int sides() const override { return n_; }
  int n_;
};

using ShapeRegistry = Registry<Shape, int>;

const ShapeRegistry& shapes() {
  static const ShapeRegistry registry{
      {"triangle", "three sides", [](int) -> std::unique_ptr<Shape> { return std::make_unique<Triangle>(); }},
      {"polygon", "n sides", [](int n) -> std::unique_ptr<Shape> { return std::make_unique<Polygon>(n); }},
  };
  return registry;
}

TEST(Registry, ListsNamesInOrderAndMakesByName) {
  ASSERT_EQ(shapes().names().size(), 2U);
  EXPECT_EQ(shapes().names()[0], "triangle");
  EXPECT_EQ(shapes().names()[1], "polygon");
  EXPECT_EQ(shapes().make("polygon", 7)->sides(), 7);
  EXPECT_EQ(shapes().make("triangle", 7)->sides(), 3);
  EXPECT_EQ(shapes().find("square"), nullptr);
}

TEST(Registry, AnUnknownNamePastTheReaderIsAnInternalError) {
  try {
    (void)shapes().make("square", 4);
    FAIL() << "no throw";
  } catch (const InternalError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("check failed"), std::string::npos) << what;
    EXPECT_NE(what.find("unknown variant 'square'"), std::string::npos) << what;
    EXPECT_NE(what.find("registry.hpp:"), std::string::npos) << what;
  }
}

TEST(Choice, EnumNamesReadIntoValuesAndWriteBack) {
  const auto a = config::loadString<config::AssociationConfig>("match: nearest\nceta: {ties: strict}\n");
  EXPECT_EQ(a.match, config::MatchRule::kNearest);
  EXPECT_EQ(a.ceta.ties, config::CetaTies::kStrict);
  const std::string text = config::toYaml(a);
  EXPECT_NE(text.find("match: nearest"), std::string::npos) << text;
  EXPECT_EQ(config::loadString<config::AssociationConfig>(text), a);
  EXPECT_STREQ(config::nameOf(config::MatchRule::kHungarian, config::kMatchRuleNames), "hungarian");
}

TEST(Choice, AnUnknownNameGetsTheListAndADidYouMean) {
  try {
    (void)config::loadString<config::ScenarioConfig>("power:\n  policy: jamgf\n", "s.yaml");
    FAIL() << "no throw";
  } catch (const config::ConfigError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("s.yaml:2: power.policy = jamgf: must be one of: jamfg | mfg_nojam | fractional | uniform"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("did you mean 'jamfg'?"), std::string::npos) << what;
  }
  try {
    (void)config::loadString<config::ScenarioConfig>("channel:\n  plan: per_subsworm\n", "s.yaml");
    FAIL() << "no throw";
  } catch (const config::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("did you mean 'per_subswarm'?"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace swarmtrack
