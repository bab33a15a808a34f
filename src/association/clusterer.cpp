// The clusterer registry. A new clusterer is one file (defining its
// `<name>Entry()`) and one line in SWARMTRACK_CLUSTERERS.
#include "swarmtrack/association/clusterer.hpp"

namespace swarmtrack {

#define SWARMTRACK_CLUSTERERS(X) X(ceta) X(kmeans) X(fcm)

namespace association_variants {
#define SWARMTRACK_DECLARE(variant) ClustererRegistry::Entry variant##Entry();
SWARMTRACK_CLUSTERERS(SWARMTRACK_DECLARE)
#undef SWARMTRACK_DECLARE
}  // namespace association_variants

const ClustererRegistry& clustererRegistry() {
#define SWARMTRACK_ENTRY(variant) association_variants::variant##Entry(),
  static const ClustererRegistry registry{SWARMTRACK_CLUSTERERS(SWARMTRACK_ENTRY)};
#undef SWARMTRACK_ENTRY
  return registry;
}

std::span<const std::string_view> clustererNames() { return clustererRegistry().names(); }

std::unique_ptr<Clusterer> makeClusterer(const config::AssociationConfig& config) {
  return clustererRegistry().make(config.clusterer, config);
}

}  // namespace swarmtrack
