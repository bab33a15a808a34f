#pragma once
// Fuzzy c-means baseline of Table III (Bezdek 1981): alternate centres
// c_k = sum u_ik^m x_i / sum u_ik^m and memberships
// u_ik = 1 / sum_j (d_ik / d_ij)^(2/(m-1)) until the largest membership
// change is below the tolerance; hard labels by maximum membership.

#include "swarmtrack/association/clusterer.hpp"

#include <Eigen/Core>

namespace swarmtrack {

struct FuzzyResult {
  Eigen::MatrixXd memberships;    ///< N x M, rows sum to 1
  Points centres;                 ///< M x 3, from the final memberships
  int iterations = 0;             ///< centre + membership updates done
  bool converged = false;         ///< max membership change fell below the tolerance
  std::vector<double> objective;  ///< J_m = sum u^m d^2 before each membership update
};

/// FCM from the given N x M memberships (rows summing to 1).
FuzzyResult fuzzyCmeans(const Points& points, Eigen::MatrixXd memberships, double fuzzifier, double tolerance,
                        int maxIterations);

/// Random initial memberships: U(0,1) entries, rows normalised.
Eigen::MatrixXd randomMemberships(int points, int groups, Rng& rng);

/// Hard labels: maximum membership (ties: lower index). A group left empty
/// takes the point with the highest membership in it among groups with more
/// than one point, so every group is non-empty. Returns how many were moved.
int hardLabels(const Eigen::MatrixXd& memberships, std::vector<int>& labels);

class FcmClusterer final : public Clusterer {
 public:
  static constexpr std::string_view kName = "fcm";
  static constexpr std::string_view kDescription =
      "fuzzy c-means baseline (Table III): fuzzifier 2, random memberships, labels by max membership";

  explicit FcmClusterer(config::FcmConfig config);
  [[nodiscard]] std::string_view name() const override { return kName; }
  [[nodiscard]] Clustering cluster(const Points& uavs, int groups, Rng& rng) const override;
  [[nodiscard]] const config::FcmConfig& config() const { return config_; }

 private:
  config::FcmConfig config_;
};

}  // namespace swarmtrack
