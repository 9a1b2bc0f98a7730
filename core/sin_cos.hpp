#pragma once
// The sine and cosine of one angle from one call of the C library's sincos, which computes both
// from a single argument reduction. GCC fuses a std::sin and a std::cos of the same angle into
// that call by itself; clang 14 does not, and calls sin and cos separately: the crab reference
// case spent 25 % of its time in them under clang against 17 % in sincos under GCC (the sea
// state's phases; the vessel's wave excitation has the same pattern). glibc's
// sincos returns the same values as its sin and cos, so the results do not change.
#include <math.h>  // sincos: glibc, declared with _GNU_SOURCE, which g++ and clang++ define

namespace icesim::core {

inline void sin_cos(double angle_rad, double& sin_out, double& cos_out) {
  ::sincos(angle_rad, &sin_out, &cos_out);
}

}  // namespace icesim::core
