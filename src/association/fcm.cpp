// Fuzzy c-means baseline of Table III (paper §IV-A, ref. [04]).
#include "swarmtrack/association/fcm.hpp"

#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <cmath>

namespace swarmtrack {

namespace {

// Centres c_k = sum_i w_ik x_i / sum_i w_ik with w = u^m; returns J_m = sum w d^2.
double updateCentres(const Points& points, const Eigen::MatrixXd& u, double fuzzifier, Points& centres,
                     Eigen::MatrixXd& weights) {
  if (fuzzifier == 2.0) {
    weights = u.array().square().matrix();
  } else {
    weights = u.array().pow(fuzzifier).matrix();
  }
  const Eigen::RowVectorXd totals = weights.colwise().sum();
  const Points sums = weights.transpose() * points;
  const bool first = centres.rows() != sums.rows();
  if (first) centres = Points::Zero(sums.rows(), 3);
  for (Eigen::Index k = 0; k < sums.rows(); ++k) {
    // A group without membership mass (only with coincident points) keeps its centre.
    if (totals[k] > 0.0) centres.row(k) = sums.row(k) / totals[k];
  }
  double objective = 0.0;
  for (Eigen::Index k = 0; k < centres.rows(); ++k) {
    const Eigen::VectorXd d2 = (points.rowwise() - centres.row(k)).rowwise().squaredNorm();
    objective += weights.col(k).dot(d2);
  }
  return objective;
}

}  // namespace

Eigen::MatrixXd randomMemberships(int points, int groups, Rng& rng) {
  Eigen::MatrixXd u(points, groups);
  for (int i = 0; i < points; ++i) {
    double total = 0.0;
    for (int k = 0; k < groups; ++k) total += u(i, k) = rng.uniformPositive();
    u.row(i) /= total;
  }
  return u;
}

FuzzyResult fuzzyCmeans(const Points& points, Eigen::MatrixXd memberships, double fuzzifier, double tolerance,
                        int maxIterations) {
  const Eigen::Index n = points.rows();
  const Eigen::Index groups = memberships.cols();
  SWARMTRACK_CHECK(memberships.rows() == n && groups >= 1, "fcm: memberships must be N x M, M >= 1");
  SWARMTRACK_CHECK(fuzzifier > 1.0, "fcm: fuzzifier must exceed 1");
  FuzzyResult result;
  Eigen::MatrixXd& u = memberships;
  Eigen::MatrixXd weights(n, groups);
  Eigen::VectorXd d2(groups);
  const double exponent = -1.0 / (fuzzifier - 1.0);
  for (int iteration = 1; iteration <= maxIterations; ++iteration) {
    result.iterations = iteration;
    result.objective.push_back(updateCentres(points, u, fuzzifier, result.centres, weights));
    // u_ik proportional to d_ik^(-2/(m-1)); a point on a centre belongs to it
    // (shared equally among coincident centres).
    double change = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      int zeros = 0;
      for (Eigen::Index k = 0; k < groups; ++k) {
        d2[k] = (points.row(i) - result.centres.row(k)).squaredNorm();
        if (d2[k] == 0.0) ++zeros;
      }
      double total = 0.0;
      for (Eigen::Index k = 0; k < groups; ++k) {
        if (zeros > 0) {
          d2[k] = d2[k] == 0.0 ? 1.0 / zeros : 0.0;
        } else {
          d2[k] = fuzzifier == 2.0 ? 1.0 / d2[k] : std::pow(d2[k], exponent);
          total += d2[k];
        }
      }
      for (Eigen::Index k = 0; k < groups; ++k) {
        const double value = zeros > 0 ? d2[k] : d2[k] / total;
        change = std::max(change, std::abs(value - u(i, k)));
        u(i, k) = value;
      }
    }
    if (change < tolerance) {
      result.converged = true;
      break;
    }
  }
  updateCentres(points, u, fuzzifier, result.centres, weights);
  result.memberships = std::move(memberships);
  return result;
}

int hardLabels(const Eigen::MatrixXd& memberships, std::vector<int>& labels) {
  const Eigen::Index n = memberships.rows();
  const auto groups = static_cast<int>(memberships.cols());
  labels.assign(static_cast<std::size_t>(n), 0);
  std::vector<int> sizes(static_cast<std::size_t>(groups), 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::Index best = 0;
    memberships.row(i).maxCoeff(&best);  // first maximum: ties go to the lower index
    labels[static_cast<std::size_t>(i)] = static_cast<int>(best);
    ++sizes[static_cast<std::size_t>(best)];
  }
  int moved = 0;
  for (int k = 0; k < groups; ++k) {
    if (sizes[static_cast<std::size_t>(k)] > 0) continue;
    Eigen::Index pick = -1;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (sizes[static_cast<std::size_t>(labels[static_cast<std::size_t>(i)])] < 2) continue;
      if (pick < 0 || memberships(i, k) > memberships(pick, k)) pick = i;
    }
    if (pick < 0) break;  // N < M: cannot happen after the argument check
    --sizes[static_cast<std::size_t>(labels[static_cast<std::size_t>(pick)])];
    labels[static_cast<std::size_t>(pick)] = k;
    sizes[static_cast<std::size_t>(k)] = 1;
    ++moved;
  }
  return moved;
}

FcmClusterer::FcmClusterer(config::FcmConfig config) : config_(std::move(config)) {
  SWARMTRACK_CHECK(config_.fuzzifier > 1.0, "fcm.fuzzifier must exceed 1");
}

Clustering FcmClusterer::cluster(const Points& uavs, int groups, Rng& rng) const {
  SWARMTRACK_CHECK(groups >= 1 && groups <= uavs.rows(), "fcm: need 1 <= M <= N");
  FuzzyResult fuzzy = fuzzyCmeans(uavs, randomMemberships(static_cast<int>(uavs.rows()), groups, rng),
                                  config_.fuzzifier, config_.tolerance, config_.max_iterations);
  Clustering result;
  hardLabels(fuzzy.memberships, result.labels);
  result.centres = std::move(fuzzy.centres);
  result.iterations = fuzzy.iterations;
  return result;
}

namespace association_variants {

ClustererRegistry::Entry fcmEntry() {
  return {FcmClusterer::kName, FcmClusterer::kDescription,
          [](const config::AssociationConfig& c) -> std::unique_ptr<Clusterer> {
            return std::make_unique<FcmClusterer>(c.fcm);
          }};
}

}  // namespace association_variants

}  // namespace swarmtrack
