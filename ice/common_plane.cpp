#include "ice/common_plane.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "core/errors.hpp"

#if defined(__SSE2__)
#include <immintrin.h>  // lane compares' masks (movmskpd) and square roots; VEX in the AVX copy
#endif

// The AVX copy of the kernels: x86-64 with GCC or clang (their target pragmas and runtime CPU
// check); elsewhere the baseline copy alone.
#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define ICESIM_NARROWPHASE_AVX 1
#else
#define ICESIM_NARROWPHASE_AVX 0
#endif

namespace icesim::ice {

using core::PosedPolyhedron;
using core::Vec3;

#define ICESIM_KERNELS_AVX 0
namespace isa_baseline {
#include "ice/common_plane_kernels.inc"
}  // namespace isa_baseline

#if ICESIM_NARROWPHASE_AVX
// The same kernels with VEX-encoded (AVX) instructions: three-operand forms and fewer register
// copies, about 4 % off the contact bench's step. No fused multiply-add (AVX does not have it, and
// FMA is not enabled), the same operations in the same order: the results are bit for bit those
// of the baseline copy (CommonPlane.AvxKernelsEqualTheBaselineBitForBit).
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx")
#endif
#undef ICESIM_KERNELS_AVX
#define ICESIM_KERNELS_AVX 1
namespace isa_avx {
#include "ice/common_plane_kernels.inc"
}  // namespace isa_avx
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
#endif

bool narrowphase_isa_available(NarrowphaseIsa isa) {
  switch (isa) {
    case NarrowphaseIsa::kBaseline:
      return true;
    case NarrowphaseIsa::kAvx:
#if ICESIM_NARROWPHASE_AVX
      // The CPU's AVX bit and the operating system's saving of the YMM state (GCC's and clang's
      // runtime checks both test both).
      return __builtin_cpu_supports("avx");
#else
      return false;
#endif
  }
  return false;
}

NarrowphaseIsa narrowphase_isa() {
  static const NarrowphaseIsa best = narrowphase_isa_available(NarrowphaseIsa::kAvx)
                                         ? NarrowphaseIsa::kAvx
                                         : NarrowphaseIsa::kBaseline;
  return best;
}

const char* narrowphase_isa_name(NarrowphaseIsa isa) {
  return isa == NarrowphaseIsa::kAvx ? "avx" : "baseline";
}

namespace {
void require_available(NarrowphaseIsa isa) {
  if (!narrowphase_isa_available(isa))
    throw core::RunError(std::string("common_plane: this CPU cannot run the ") +
                         narrowphase_isa_name(isa) + " kernels");
}
}  // namespace

namespace {
// The kernels of an instruction set known to be available (no check: this is per pair).
CommonPlaneResult pair_kernels(NarrowphaseIsa isa, const PosedPolyhedron& a,
                               const PosedPolyhedron& b, const Vec3* warm_normal,
                               const CommonPlaneOptions& options) {
#if ICESIM_NARROWPHASE_AVX
  if (isa == NarrowphaseIsa::kAvx) return isa_avx::common_plane(a, b, warm_normal, options);
#endif
  return isa_baseline::common_plane(a, b, warm_normal, options);
}
CommonPlaneResult triangle_kernels(NarrowphaseIsa isa, const Vec3& t0, const Vec3& t1,
                                   const Vec3& t2, int panel, const PosedPolyhedron& b) {
#if ICESIM_NARROWPHASE_AVX
  if (isa == NarrowphaseIsa::kAvx) return isa_avx::common_plane_triangle(t0, t1, t2, panel, b);
#endif
  return isa_baseline::common_plane_triangle(t0, t1, t2, panel, b);
}
}  // namespace

// The default entry points take the choice made once by narrowphase_isa(); only the explicit
// ones (tests) check availability.
CommonPlaneResult common_plane(const PosedPolyhedron& a, const PosedPolyhedron& b,
                               const Vec3* warm_normal, const CommonPlaneOptions& options) {
  return pair_kernels(narrowphase_isa(), a, b, warm_normal, options);
}

CommonPlaneResult common_plane(const PosedPolyhedron& a, const PosedPolyhedron& b,
                               const Vec3* warm_normal, const CommonPlaneOptions& options,
                               NarrowphaseIsa isa) {
  require_available(isa);
  return pair_kernels(isa, a, b, warm_normal, options);
}

CommonPlaneResult common_plane_triangle(const Vec3& t0, const Vec3& t1, const Vec3& t2, int panel,
                                        const PosedPolyhedron& b) {
  return triangle_kernels(narrowphase_isa(), t0, t1, t2, panel, b);
}

CommonPlaneResult common_plane_triangle(const Vec3& t0, const Vec3& t1, const Vec3& t2, int panel,
                                        const PosedPolyhedron& b, NarrowphaseIsa isa) {
  require_available(isa);
  return triangle_kernels(isa, t0, t1, t2, panel, b);
}

core::Polygon2 convex_polygon_intersection(std::span<const core::Vec2> a,
                                           std::span<const core::Vec2> b, bool near_rectangle_path,
                                           bool& used_it, NarrowphaseIsa isa) {
  require_available(isa);
  if (a.size() > kMaxPolygonIntersectionInput || b.size() > kMaxPolygonIntersectionInput)
    throw core::RunError("convex_polygon_intersection: more than " +
                         std::to_string(kMaxPolygonIntersectionInput) + " points");
  const int na = static_cast<int>(a.size()), nb = static_cast<int>(b.size());
  core::Polygon2 out(2 * kMaxPolygonIntersectionInput);
  int n = 0;
#if ICESIM_NARROWPHASE_AVX
  if (isa == NarrowphaseIsa::kAvx)
    n = isa_avx::convex_polygon_intersection(a.data(), na, b.data(), nb, out.data(),
                                             near_rectangle_path, used_it);
  else
#endif
    n = isa_baseline::convex_polygon_intersection(a.data(), na, b.data(), nb, out.data(),
                                                  near_rectangle_path, used_it);
  out.resize(n);
  return out;
}

}  // namespace icesim::ice
