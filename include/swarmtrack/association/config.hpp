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

/// What a firing of the re-association trigger redoes (`association.refresh`):
/// recluster = CETA (or the configured clusterer) and the matching, as the
/// paper; rematch = the sub-swarms are kept and only their matching to the
/// targets is redone; auto = rematch from `rematch_above` UAVs on
/// (docs/model.md §2, "Large swarms: what else scales").
enum class Refresh { kAuto, kRecluster, kRematch };
inline constexpr std::array<Named<Refresh>, 3> kRefreshNames{
    {{"auto", Refresh::kAuto}, {"recluster", Refresh::kRecluster}, {"rematch", Refresh::kRematch}}};

struct AssociationConfig {
  std::string clusterer = "ceta";           ///< ceta | kmeans | fcm
  MatchRule match = MatchRule::kHungarian;  ///< hungarian (one-to-one) | nearest (paper's literal rule)
  bool every_step = false;                  ///< re-associate every step (Algorithm 4 read literally)
  Refresh refresh = Refresh::kAuto;         ///< on the trigger: recluster | rematch | auto (rematch from rematch_above)
  int rematch_above = 5000;                 ///< auto: rematch from this many UAVs on
  int check_every = 0;  ///< steps between trigger checks; 0 = auto: 10 from rematch_above UAVs on, else 1
  CetaConfig ceta;
  KmeansConfig kmeans;
  FcmConfig fcm;

  template <class A>
  void visit(A& a) {
    a.choice("clusterer", clusterer, clustererNames(), "sub-swarm division");
    a.choice("match", match, kMatchRuleNames, "sub-swarm to target matching");
    a.field("every_step", every_step, "re-associate every step instead of on the trigger");
    a.choice("refresh", refresh, kRefreshNames, "on the trigger: recluster | rematch (keep sub-swarms) | auto");
    a.field("rematch_above", rematch_above, "auto: N from which the trigger only re-matches", atLeast(2));
    a.field("check_every", check_every,
            "steps between trigger checks; 0 = auto (10 from rematch_above UAVs on, else 1)", atLeast(0));
    a.field("ceta", ceta, "");
    a.field("kmeans", kmeans, "");
    a.field("fcm", fcm, "");
  }
  bool operator==(const AssociationConfig&) const = default;
};

}  // namespace swarmtrack::config
