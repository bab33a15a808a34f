// Compiled with -ffast-math (see CMakeLists.txt): glibc declares its vector
// logarithm only then. The loop touches nothing else, so the relaxed rules
// cannot change any other result.
#include "swarmtrack/core/vector_math.hpp"

#include "swarmtrack/core/cpu_clones.hpp"

#include <cmath>

namespace swarmtrack {

SWARMTRACK_CPU_CLONES void scaledLogInPlace(double* data, std::size_t n, double factor) {
#pragma omp simd
  for (std::size_t i = 0; i < n; ++i) data[i] = factor * std::log(data[i]);
}

}  // namespace swarmtrack
