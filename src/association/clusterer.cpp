// The clusterer registry: one entry per variant, under the name the config uses.
#include "swarmtrack/association/clusterer.hpp"

#include "swarmtrack/association/ceta.hpp"
#include "swarmtrack/association/fcm.hpp"
#include "swarmtrack/association/kmeans.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace swarmtrack {

namespace {

struct Entry {
  ClustererInfo info;
  std::unique_ptr<Clusterer> (*make)(const config::AssociationConfig&);
};

const std::array<Entry, 3> kRegistry{{
    {{CetaClusterer::kName, CetaClusterer::kDescription},
     [](const config::AssociationConfig& c) -> std::unique_ptr<Clusterer> {
       return std::make_unique<CetaClusterer>(c.ceta);
     }},
    {{KmeansClusterer::kName, KmeansClusterer::kDescription},
     [](const config::AssociationConfig& c) -> std::unique_ptr<Clusterer> {
       return std::make_unique<KmeansClusterer>(c.kmeans);
     }},
    {{FcmClusterer::kName, FcmClusterer::kDescription},
     [](const config::AssociationConfig& c) -> std::unique_ptr<Clusterer> {
       return std::make_unique<FcmClusterer>(c.fcm);
     }},
}};

}  // namespace

std::vector<ClustererInfo> clustererCatalog() {
  std::vector<ClustererInfo> out;
  for (const Entry& entry : kRegistry) out.push_back(entry.info);
  return out;
}

std::unique_ptr<Clusterer> makeClusterer(std::string_view name, const config::AssociationConfig& config) {
  for (const Entry& entry : kRegistry) {
    if (entry.info.name == name) return entry.make(config);
  }
  throw std::invalid_argument("association.clusterer: unknown '" + std::string(name) + "' (ceta | kmeans | fcm)");
}

std::unique_ptr<Clusterer> makeClusterer(const config::AssociationConfig& config) {
  return makeClusterer(config.clusterer, config);
}

}  // namespace swarmtrack
