// SSE (eq. 35) and silhouette (eq. 36) of a partition (paper §IV-A).
#include "swarmtrack/association/metrics.hpp"

#include "swarmtrack/association/matching.hpp"
#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmtrack {

double sumSquaredErrors(const Points& points, const std::vector<int>& labels, int groups) {
  const Points centroids = centroidsOf(points, labels, groups);
  double sse = 0.0;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    sse += (points.row(i) - centroids.row(labels[static_cast<std::size_t>(i)])).squaredNorm();
  }
  return sse;
}

std::vector<double> silhouetteSamples(const Points& points, const std::vector<int>& labels, int groups) {
  const Eigen::Index n = points.rows();
  const std::vector<int> sizes = groupSizes(labels, groups);
  SWARMTRACK_CHECK(static_cast<Eigen::Index>(labels.size()) == n, "silhouette: one label per point");
  // sums(k, i): summed distance from point i to the members of group k (one pass over pairs).
  Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(groups, n);
  const double* x = points.col(0).data();
  const double* y = points.col(1).data();
  const double* z = points.col(2).data();
  for (Eigen::Index i = 0; i < n; ++i) {
    const int li = labels[static_cast<std::size_t>(i)];
    double* column = sums.col(i).data();
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double dx = x[i] - x[j];
      const double dy = y[i] - y[j];
      const double dz = z[i] - z[j];
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
      column[labels[static_cast<std::size_t>(j)]] += d;
      sums(li, j) += d;
    }
  }
  std::vector<double> s(static_cast<std::size_t>(n), 0.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int own = labels[static_cast<std::size_t>(i)];
    const int size = sizes[static_cast<std::size_t>(own)];
    if (size < 2) continue;  // singleton: s = 0 (sklearn)
    const double a = sums(own, i) / (size - 1);
    double b = std::numeric_limits<double>::infinity();
    for (int k = 0; k < groups; ++k) {
      if (k != own && sizes[static_cast<std::size_t>(k)] > 0)
        b = std::min(b, sums(k, i) / sizes[static_cast<std::size_t>(k)]);
    }
    const double scale = std::max(a, b);
    if (std::isfinite(b) && scale > 0.0) s[static_cast<std::size_t>(i)] = (b - a) / scale;
  }
  return s;
}

double silhouetteScore(const Points& points, const std::vector<int>& labels, int groups) {
  const std::vector<int> sizes = groupSizes(labels, groups);
  const auto used = std::count_if(sizes.begin(), sizes.end(), [](int size) { return size > 0; });
  SWARMTRACK_CHECK(used >= 2 && used <= points.rows() - 1, "silhouette: needs 2 <= non-empty groups <= N - 1");
  const std::vector<double> s = silhouetteSamples(points, labels, groups);
  double total = 0.0;
  for (double value : s) total += value;
  return total / static_cast<double>(s.size());
}

}  // namespace swarmtrack
