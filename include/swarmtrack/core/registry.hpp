#pragma once
// One registry shape for every algorithm family (clusterers, planners, power
// policies): the variants by the name the config uses, each with a one-line
// description and a factory. The same table gives the config reader its
// allowed names (with did-you-mean) and `swarmtrack list` its lines.
//
// A family declares
//   using PowerPolicyRegistry = Registry<PowerPolicy, const PowerConfig&, const ChannelConfig&>;
//   const PowerPolicyRegistry& powerPolicyRegistry();
// and each variant's file defines one `Entry` that the registry lists.

#include "swarmtrack/core/check.hpp"

#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace swarmtrack {

template <class Interface, class... Args>
class Registry {
 public:
  using Factory = std::unique_ptr<Interface> (*)(Args...);
  struct Entry {
    std::string_view name;         ///< the config's name of the variant
    std::string_view description;  ///< one line for `swarmtrack list`
    Factory make = nullptr;
  };

  Registry(std::initializer_list<Entry> entries) : entries_(entries) {
    for (const Entry& entry : entries_) names_.push_back(entry.name);
  }

  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
  /// The allowed names, in registration order.
  [[nodiscard]] const std::vector<std::string_view>& names() const { return names_; }
  [[nodiscard]] const Entry* find(std::string_view name) const {
    for (const Entry& entry : entries_) {
      if (entry.name == name) return &entry;
    }
    return nullptr;
  }
  /// The variant `name`. The config reader has checked the name, so an
  /// unknown one here is a bug (InternalError).
  [[nodiscard]] std::unique_ptr<Interface> make(std::string_view name, Args... args) const {
    const Entry* entry = find(name);
    SWARMTRACK_CHECK(entry != nullptr, "unknown variant '" + std::string(name) + "'");
    return entry->make(args...);
  }

 private:
  std::vector<Entry> entries_;
  std::vector<std::string_view> names_;
};

}  // namespace swarmtrack
