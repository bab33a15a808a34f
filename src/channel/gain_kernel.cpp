// The received-power kernel. Compiled with -ffast-math (CMakeLists.txt) so the
// sum vectorises; the summation order is fixed for a given binary and CPU, so
// results stay deterministic. One clone per instruction set.
//
// For alpha = 4 the division is the bottleneck, so terms are taken in pairs
// (k, k + half) over one common denominator: p_a/q_a + p_b/q_b =
// (p_a q_b + p_b q_a)/(q_a q_b), one division per two terms (bench_channel:
// ~1.5x the link terms per second of one division per term). q = d^4 with
// d >= d_ref stays far from overflow for any distance below 1e70 m.
#include "swarmtrack/channel/gain.hpp"

#include "swarmtrack/core/cpu_clones.hpp"

namespace swarmtrack {

namespace {

inline double clampedFourth(double dx, double dy, double dz, double dRef2) {
  const double q = std::fmax(dx * dx + dy * dy + dz * dz, dRef2);
  return q * q;
}

}  // namespace

SWARMTRACK_CPU_CLONES double sumReceivedPower(const double* x, const double* y, const double* z, const double* power,
                                              const double* fading, std::size_t count, double receiverX,
                                              double receiverY, double receiverZ, double alpha, double dRef) {
  const double dRef2 = dRef * dRef;
  double total = 0.0;
  if (alpha == 4.0) {
    const std::size_t half = count / 2;
    if (fading == nullptr) {
#pragma omp simd reduction(+ : total)
      for (std::size_t k = 0; k < half; ++k) {
        const std::size_t l = k + half;
        const double qa = clampedFourth(x[k] - receiverX, y[k] - receiverY, z[k] - receiverZ, dRef2);
        const double qb = clampedFourth(x[l] - receiverX, y[l] - receiverY, z[l] - receiverZ, dRef2);
        total += (power[k] * qb + power[l] * qa) / (qa * qb);
      }
    } else {
#pragma omp simd reduction(+ : total)
      for (std::size_t k = 0; k < half; ++k) {
        const std::size_t l = k + half;
        const double qa = clampedFourth(x[k] - receiverX, y[k] - receiverY, z[k] - receiverZ, dRef2);
        const double qb = clampedFourth(x[l] - receiverX, y[l] - receiverY, z[l] - receiverZ, dRef2);
        total += (power[k] * fading[k] * qb + power[l] * fading[l] * qa) / (qa * qb);
      }
    }
    if (count % 2 == 1) {
      const std::size_t k = count - 1;
      const double h = fading == nullptr ? 1.0 : fading[k];
      total += power[k] * h / clampedFourth(x[k] - receiverX, y[k] - receiverY, z[k] - receiverZ, dRef2);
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

namespace {

// One far node's two terms; `gain` maps the clamped r^2 to g. Inlined into
// one loop per exponent, so alpha = 4 never evaluates pow (a vector select
// would compute both sides).
template <typename Gain>
inline void sumFarTermsWith(const FarNodeColumns& n, double rx, double ry, double rz, double alpha, double dRef,
                            Gain gain, double& s1, double& s2) {
  const double dRef2 = dRef * dRef;
  const double* cx = n.x;
  const double* cy = n.y;
  const double* cz = n.z;
  const double* w = n.w;
  const double* w2 = n.w2;
  const double* mxx = n.moment[0];
  const double* mxy = n.moment[1];
  const double* mxz = n.moment[2];
  const double* myy = n.moment[3];
  const double* myz = n.moment[4];
  const double* mzz = n.moment[5];
  const double* trace = n.trace;
  double a = 0.0;
  double b = 0.0;
#pragma omp simd reduction(+ : a, b)
  for (std::size_t k = 0; k < n.count; ++k) {
    const double dx = cx[k] - rx;
    const double dy = cy[k] - ry;
    const double dz = cz[k] - rz;
    const double r2 = std::fmax(dx * dx + dy * dy + dz * dz, dRef2);
    const double inv = 1.0 / r2;
    const double g = gain(r2, inv);
    const double quad = mxx[k] * dx * dx + myy[k] * dy * dy + mzz[k] * dz * dz +
                        2.0 * (mxy[k] * dx * dy + mxz[k] * dx * dz + myz[k] * dy * dz);
    a += w[k] * g + 0.5 * alpha * g * inv * ((alpha + 2.0) * quad * inv - trace[k]);
    b += w2[k] * g * g;
  }
  s1 = a;
  s2 = b;
}

}  // namespace

SWARMTRACK_CPU_CLONES void sumFarTerms(const FarNodeColumns& nodes, double receiverX, double receiverY,
                                       double receiverZ, double alpha, double dRef, double& s1, double& s2) {
  if (alpha == 4.0) {
    sumFarTermsWith(
        nodes, receiverX, receiverY, receiverZ, alpha, dRef, [](double, double inv) { return inv * inv; }, s1, s2);
    return;
  }
  const double halfAlpha = -0.5 * alpha;
  sumFarTermsWith(
      nodes, receiverX, receiverY, receiverZ, alpha, dRef,
      [halfAlpha](double r2, double) { return std::pow(r2, halfAlpha); }, s1, s2);
}

}  // namespace swarmtrack
