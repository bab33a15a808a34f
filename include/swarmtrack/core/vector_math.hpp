#pragma once
// Small vectorised kernels, built with flags that let the compiler call
// glibc's vector maths (libmvec) and with one clone per instruction set.

#include <cstddef>

namespace swarmtrack {

/// data[i] = factor · ln(data[i]) for i < n.
void scaledLogInPlace(double* data, std::size_t n, double factor);

}  // namespace swarmtrack
