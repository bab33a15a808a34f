#pragma once
// Target association parameters (SPEC §3, Algorithm 1).

#include "swarmtrack/association/ceta_config.hpp"
#include "swarmtrack/association/fcm_config.hpp"
#include "swarmtrack/association/kmeans_config.hpp"
#include "swarmtrack/core/config/archive.hpp"

#include <span>
#include <string>
#include <string_view>

namespace swarmtrack {
/// The registered variants' names, in registration order (association/clusterer.cpp).
std::span<const std::string_view> clustererNames();
}  // namespace swarmtrack

namespace swarmtrack::config {

/// One-to-one Hungarian matching, or each sub-swarm to its nearest target (the paper literally).
enum class MatchRule { kHungarian, kNearest };
inline constexpr std::array<Named<MatchRule>, 2> kMatchRuleNames{
    {{"hungarian", MatchRule::kHungarian}, {"nearest", MatchRule::kNearest}}};

struct AssociationConfig {
  std::string clusterer = "ceta";           ///< ceta | kmeans | fcm
  MatchRule match = MatchRule::kHungarian;  ///< hungarian (one-to-one) | nearest (paper's literal rule)
  bool every_step = false;                  ///< re-associate every step (Algorithm 4 read literally)
  CetaConfig ceta;
  KmeansConfig kmeans;
  FcmConfig fcm;

  template <class A>
  void visit(A& a) {
    a.choice("clusterer", clusterer, clustererNames(), "sub-swarm division");
    a.choice("match", match, kMatchRuleNames, "sub-swarm to target matching");
    a.field("every_step", every_step, "re-associate every step instead of on the trigger");
    a.field("ceta", ceta, "");
    a.field("kmeans", kmeans, "");
    a.field("fcm", fcm, "");
  }
  bool operator==(const AssociationConfig&) const = default;
};

}  // namespace swarmtrack::config
