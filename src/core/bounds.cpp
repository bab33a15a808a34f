#include "swarmtrack/core/bounds.hpp"

#include <algorithm>
#include <cmath>

namespace swarmtrack {

bool boundingBox(const double* x, const double* y, const double* z, std::size_t n, double lo[3], double hi[3]) {
  double low[3] = {x[0], y[0], z[0]};
  double high[3] = {x[0], y[0], z[0]};
  bool finite = true;
  const auto points = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (n >= kThreadedLoopsFrom) reduction(min : low[:3]) \
    reduction(max : high[:3]) reduction(&& : finite)
  for (std::ptrdiff_t i = 0; i < points; ++i) {
    finite = finite && std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(z[i]);
    low[0] = std::min(low[0], x[i]), high[0] = std::max(high[0], x[i]);
    low[1] = std::min(low[1], y[i]), high[1] = std::max(high[1], y[i]);
    low[2] = std::min(low[2], z[i]), high[2] = std::max(high[2], z[i]);
  }
  for (int a = 0; a < 3; ++a) lo[a] = low[a], hi[a] = high[a];
  return finite;
}

}  // namespace swarmtrack
