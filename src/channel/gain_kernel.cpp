// The received-power kernel. Compiled with -ffast-math (CMakeLists.txt) so the
// sum vectorises; the summation order is fixed for a given binary and CPU, so
// results stay deterministic. One clone per instruction set.
#include "swarmtrack/channel/gain.hpp"

namespace swarmtrack {

__attribute__((target_clones("avx512f", "avx2", "default"))) double sumReceivedPower(
    const double* x, const double* y, const double* z, const double* power, const double* fading, std::size_t count,
    double receiverX, double receiverY, double receiverZ, double alpha, double dRef) {
  const double dRef2 = dRef * dRef;
  double total = 0.0;
  if (alpha == 4.0) {
    if (fading == nullptr) {
#pragma omp simd reduction(+ : total)
      for (std::size_t k = 0; k < count; ++k) {
        const double dx = x[k] - receiverX;
        const double dy = y[k] - receiverY;
        const double dz = z[k] - receiverZ;
        const double inverse = 1.0 / std::fmax(dx * dx + dy * dy + dz * dz, dRef2);
        total += power[k] * inverse * inverse;
      }
    } else {
#pragma omp simd reduction(+ : total)
      for (std::size_t k = 0; k < count; ++k) {
        const double dx = x[k] - receiverX;
        const double dy = y[k] - receiverY;
        const double dz = z[k] - receiverZ;
        const double inverse = 1.0 / std::fmax(dx * dx + dy * dy + dz * dz, dRef2);
        total += power[k] * fading[k] * inverse * inverse;
      }
    }
    return total;
  }
  const double halfAlpha = -0.5 * alpha;
#pragma omp simd reduction(+ : total)
  for (std::size_t k = 0; k < count; ++k) {
    const double dx = x[k] - receiverX;
    const double dy = y[k] - receiverY;
    const double dz = z[k] - receiverZ;
    const double h = fading == nullptr ? 1.0 : fading[k];
    total += power[k] * h * std::pow(std::fmax(dx * dx + dy * dy + dz * dz, dRef2), halfAlpha);
  }
  return total;
}

}  // namespace swarmtrack
