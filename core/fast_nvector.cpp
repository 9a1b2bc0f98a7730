#include "core/fast_nvector.hpp"

#include <nvector/nvector_serial.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>

#include "core/errors.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

// Reference for every operation's arithmetic: SUNDIALS 6.4.1 user guide, section "Description of
// the NVECTOR operations" (definitions of each op), and the order of floating-point operations in
// N_Vector_Serial (src/nvector/serial/nvector_serial.c), which this file reproduces so that results
// are bit-identical. The reproduction is of the arithmetic only; the code is our own.

static_assert(std::is_same_v<realtype, double>, "icesim needs SUNDIALS built in double precision");

// Element-wise loops here may legally run with the output equal to an input (SUNDIALS calls
// N_VLinearSum(a, x, b, y, y) and the like), so `restrict` would be wrong; instead we tell the
// compiler there is no loop-carried dependence, which holds for identical or disjoint arrays.
#if defined(__clang__)
#define ICESIM_SIMD _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define ICESIM_SIMD _Pragma("GCC ivdep")
#else
#define ICESIM_SIMD
#endif

namespace icesim::core {
namespace {

using Index = sunindextype;

// Multi-vector element-wise ops work on blocks of this many entries so the output block stays in
// L1 while the inputs stream past (4 KiB per vector block).
constexpr Index kChunk = 512;
constexpr std::size_t kAlignment = 64;

// The first three fields repeat N_VectorContent_Serial's layout, so that code reaching a vector
// reported as serial (FastNVectorId::kSerial) through the NV_DATA_S / NV_LENGTH_S macros still
// finds the right fields. Allocated with calloc, freed with free, for the same reason.
struct Content {
  Index length;
  booleantype own_data;  // always SUNFALSE: only op_destroy frees `owned`
  double* data;          // what the vector currently reads and writes
  double* owned;         // buffer we allocated (freed on destroy), or null when wrapping
  bool blocked_sums;     // FastNVectorOptions::blocked_sums, inherited by clones
};
static_assert(std::is_standard_layout_v<Content>);
static_assert(offsetof(Content, length) == offsetof(_N_VectorContent_Serial, length));
static_assert(offsetof(Content, own_data) == offsetof(_N_VectorContent_Serial, own_data));
static_assert(offsetof(Content, data) == offsetof(_N_VectorContent_Serial, data));

Content* content(N_Vector v) { return static_cast<Content*>(v->content); }
double* dat(N_Vector v) { return content(v)->data; }
Index len(N_Vector v) { return content(v)->length; }

double* allocate(Index n) noexcept {
  if (n <= 0) return nullptr;
  std::size_t bytes = static_cast<std::size_t>(n) * sizeof(double);
  bytes = (bytes + kAlignment - 1) / kAlignment * kAlignment;  // aligned_alloc needs a multiple
  return static_cast<double*>(std::aligned_alloc(kAlignment, bytes));
}

// SUNRsqrt from sundials_math.h: zero for non-positive arguments.
double sun_rsqrt(double x) { return x <= 0.0 ? 0.0 : std::sqrt(x); }

// ---------------------------------------------------------------- element-wise kernels (raw)

void copy_raw(const double* x, double* z, Index n) {
  if (x != z && n > 0) std::memcpy(z, x, static_cast<std::size_t>(n) * sizeof(double));
}

void fill_raw(double c, double* z, Index n) { std::fill(z, z + n, c); }

// N_VScale: z = c x, with the serial vector's special cases (in place, copy, negate).
void scale_raw(double c, const double* x, double* z, Index n) {
  if (z == x) {
    ICESIM_SIMD for (Index i = 0; i < n; ++i) z[i] *= c;
  } else if (c == 1.0) {
    copy_raw(x, z, n);
  } else if (c == -1.0) {
    ICESIM_SIMD for (Index i = 0; i < n; ++i) z[i] = -x[i];
  } else {
    ICESIM_SIMD for (Index i = 0; i < n; ++i) z[i] = c * x[i];
  }
}

// y <- a x + y (BLAS axpy), the serial vector's Vaxpy.
void axpy_raw(double a, const double* x, double* y, Index n) {
  if (a == 1.0) {
    ICESIM_SIMD for (Index i = 0; i < n; ++i) y[i] += x[i];
  } else if (a == -1.0) {
    ICESIM_SIMD for (Index i = 0; i < n; ++i) y[i] -= x[i];
  } else {
    ICESIM_SIMD for (Index i = 0; i < n; ++i) y[i] += a * x[i];
  }
}

// N_VLinearSum: z = a x + b y, dispatched through the same special cases as the serial vector
// (they round differently, e.g. c (x + y) when a == b).
void linear_sum_raw(double a, const double* x, double b, const double* y, double* z, Index n) {
  if (b == 1.0 && z == y) {
    axpy_raw(a, x, z, n);
    return;
  }
  if (a == 1.0 && z == x) {
    axpy_raw(b, y, z, n);
    return;
  }
  if (a == 1.0 && b == 1.0) {
    ICESIM_SIMD for (Index i = 0; i < n; ++i) z[i] = x[i] + y[i];
    return;
  }
  bool test = (a == 1.0 && b == -1.0);
  if (test || (a == -1.0 && b == 1.0)) {
    const double* v1 = test ? y : x;
    const double* v2 = test ? x : y;
    ICESIM_SIMD for (Index i = 0; i < n; ++i) z[i] = v2[i] - v1[i];
    return;
  }
  test = (a == 1.0);
  if (test || b == 1.0) {
    const double c = test ? b : a;
    const double* v1 = test ? y : x;
    const double* v2 = test ? x : y;
    ICESIM_SIMD for (Index i = 0; i < n; ++i) z[i] = (c * v1[i]) + v2[i];
    return;
  }
  test = (a == -1.0);
  if (test || b == -1.0) {
    const double c = test ? b : a;
    const double* v1 = test ? y : x;
    const double* v2 = test ? x : y;
    ICESIM_SIMD for (Index i = 0; i < n; ++i) z[i] = (c * v1[i]) - v2[i];
    return;
  }
  if (a == b) {
    ICESIM_SIMD for (Index i = 0; i < n; ++i) z[i] = a * (x[i] + y[i]);
    return;
  }
  if (a == -b) {
    ICESIM_SIMD for (Index i = 0; i < n; ++i) z[i] = a * (x[i] - y[i]);
    return;
  }
  ICESIM_SIMD for (Index i = 0; i < n; ++i) z[i] = (a * x[i]) + (b * y[i]);
}

// One pass of a linear combination over m entries: acc = start value, then acc += cs[g] xs[g]
// for g = 0..G-1 in order, stored once. The start value is z (kKeep), c0 z (kScale) or c0 x0
// (kFirst), as in the serial vector's three cases. Same per-entry operations in the same order as
// the serial vector's one-vector-at-a-time loops, with one pass over z instead of nvec.
enum class Start { kKeep, kScale, kFirst };

template <int G, Start S>
void lc_pass(double* zc, const double* x0, double c0, const double* const* xs, const double* cs,
             Index m) {
  const double* p[G > 0 ? G : 1];
  double w[G > 0 ? G : 1];
  for (int g = 0; g < G; ++g) {
    p[g] = xs[g];
    w[g] = cs[g];
  }
  ICESIM_SIMD for (Index k = 0; k < m; ++k) {
    double acc;
    if constexpr (S == Start::kKeep) {
      acc = zc[k];
    } else if constexpr (S == Start::kScale) {
      acc = zc[k] * c0;
    } else {
      acc = c0 * x0[k];
    }
    for (int g = 0; g < G; ++g) acc += w[g] * p[g][k];
    zc[k] = acc;
  }
}

template <Start S>
void lc_pass_n(int count, double* zc, const double* x0, double c0, const double* const* xs,
               const double* cs, Index m) {
  switch (count) {
    case 0:
      lc_pass<0, S>(zc, x0, c0, xs, cs, m);
      break;
    case 1:
      lc_pass<1, S>(zc, x0, c0, xs, cs, m);
      break;
    case 2:
      lc_pass<2, S>(zc, x0, c0, xs, cs, m);
      break;
    case 3:
      lc_pass<3, S>(zc, x0, c0, xs, cs, m);
      break;
    default:
      lc_pass<4, S>(zc, x0, c0, xs, cs, m);
      break;
  }
}

constexpr int kTermsPerPass = 4;

// N_VLinearCombination for nvec >= 3: z = c0 X0 + c1 X1 + ..., accumulated term by term in index
// order exactly as the serial vector does, up to four terms per pass over z, block by block so z
// stays in L1. If some X[i] (i >= 1) is z itself, the serial loops read z as updated by the
// terms before i, so then we go one term per pass (blocking alone keeps that exact: every entry
// only depends on the same entry of the inputs). `x_of(i)` returns the data of X[i].
template <class XOf>
void linear_combination_blocked(int nvec, const double* c, XOf x_of, double* z, Index n) {
  const double* x0 = x_of(0);
  bool z_in_terms = false;
  for (int i = 1; i < nvec; ++i) z_in_terms = z_in_terms || x_of(i) == z;
  const int per_pass = z_in_terms ? 1 : kTermsPerPass;
  const Start first = x0 != z ? Start::kFirst : (c[0] != 1.0 ? Start::kScale : Start::kKeep);
  const double* xs[kTermsPerPass];
  for (Index start = 0; start < n; start += kChunk) {
    const Index m = std::min(kChunk, n - start);
    double* zc = z + start;
    const double* x0c = x0 + start;
    int i = 1;
    bool first_pass = true;
    while (i < nvec || first_pass) {
      const int count = std::min(per_pass, nvec - i);
      for (int g = 0; g < count; ++g) xs[g] = x_of(i + g) + start;
      const Start s = first_pass ? first : Start::kKeep;
      if (s == Start::kFirst) {
        lc_pass_n<Start::kFirst>(count, zc, x0c, c[0], xs, c + i, m);
      } else if (s == Start::kScale) {
        lc_pass_n<Start::kScale>(count, zc, x0c, c[0], xs, c + i, m);
      } else {
        lc_pass_n<Start::kKeep>(count, zc, x0c, c[0], xs, c + i, m);
      }
      i += count;
      first_pass = false;
    }
  }
}

// N_VLinearCombination with the serial vector's dispatch (1 -> scale, 2 -> linear sum).
template <class XOf>
void linear_combination_raw(int nvec, const double* c, XOf x_of, double* z, Index n) {
  if (nvec == 1) {
    scale_raw(c[0], x_of(0), z, n);
  } else if (nvec == 2) {
    linear_sum_raw(c[0], x_of(0), c[1], x_of(1), z, n);
  } else {
    linear_combination_blocked(nvec, c, x_of, z, n);
  }
}

// ---------------------------------------------------------------- reductions (raw)
// Sums run sequentially in index order: any other order rounds differently from the serial vector.

double dot_raw(const double* x, const double* y, Index n) {
  double sum = 0.0;
  for (Index i = 0; i < n; ++i) sum += x[i] * y[i];
  return sum;
}

// Four dot products against one x in a single pass: four independent sequential chains, each in
// index order, so each result equals dot_raw while the chains overlap in the pipeline.
void dot4_raw(const double* x, const double* y0, const double* y1, const double* y2,
              const double* y3, Index n, double* out) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  for (Index i = 0; i < n; ++i) {
    const double xi = x[i];
    s0 += xi * y0[i];
    s1 += xi * y1[i];
    s2 += xi * y2[i];
    s3 += xi * y3[i];
  }
  out[0] = s0;
  out[1] = s1;
  out[2] = s2;
  out[3] = s3;
}

// sum (x_i w_i)^2 (SUNDIALS user guide, N_VWSqrSumLocal).
double wsqrsum_raw(const double* x, const double* w, Index n) {
  double sum = 0.0;
  for (Index i = 0; i < n; ++i) {
    const double p = x[i] * w[i];
    sum += p * p;
  }
  return sum;
}

// sum over id_i > 0 of (x_i w_i)^2 (N_VWSqrSumMaskLocal).
double wsqrsum_mask_raw(const double* x, const double* w, const double* id, Index n) {
  double sum = 0.0;
  for (Index i = 0; i < n; ++i) {
    if (id[i] > 0.0) {
      const double p = x[i] * w[i];
      sum += p * p;
    }
  }
  return sum;
}

// max |x_i| (0 for an empty vector). A maximum of non-negative numbers does not depend on the
// order of comparison, so eight lanes give exactly the sequential answer; NaN entries are skipped
// as in the serial loop (a comparison with NaN is false).
double maxnorm_raw(const double* x, Index n) {
  constexpr int kLanes = 8;
  double lane[kLanes] = {};
  Index i = 0;
#if defined(__SSE2__)
  // _mm_max_pd(a, m) is exactly (a > m ? a : m), NaN included (Intel SDM, MAXPD); GCC does not
  // vectorise the ternary by itself.
  const __m128d sign = _mm_set1_pd(-0.0);
  __m128d m0 = _mm_setzero_pd(), m1 = m0, m2 = m0, m3 = m0;
  for (; i + kLanes <= n; i += kLanes) {
    m0 = _mm_max_pd(_mm_andnot_pd(sign, _mm_loadu_pd(x + i)), m0);
    m1 = _mm_max_pd(_mm_andnot_pd(sign, _mm_loadu_pd(x + i + 2)), m1);
    m2 = _mm_max_pd(_mm_andnot_pd(sign, _mm_loadu_pd(x + i + 4)), m2);
    m3 = _mm_max_pd(_mm_andnot_pd(sign, _mm_loadu_pd(x + i + 6)), m3);
  }
  _mm_storeu_pd(lane, m0);
  _mm_storeu_pd(lane + 2, m1);
  _mm_storeu_pd(lane + 4, m2);
  _mm_storeu_pd(lane + 6, m3);
#else
  for (; i + kLanes <= n; i += kLanes) {
    for (int l = 0; l < kLanes; ++l) {
      const double a = std::fabs(x[i + l]);
      lane[l] = a > lane[l] ? a : lane[l];
    }
  }
#endif
  double m = 0.0;
  for (int l = 0; l < kLanes; ++l) m = lane[l] > m ? lane[l] : m;
  for (; i < n; ++i) {
    const double a = std::fabs(x[i]);
    m = a > m ? a : m;
  }
  return m;
}

double min_sequential(const double* x, Index n) {
  double m = x[0];
  for (Index i = 1; i < n; ++i) {
    if (x[i] < m) m = x[i];
  }
  return m;
}

// min x_i, as the serial vector: start from x_0, NaN entries never win, an x_0 of NaN stays.
// Eight lanes give the same value except possibly the sign of a zero minimum (which zero comes
// first matters there), so that case is redone sequentially. n must be >= 1.
double min_raw(const double* x, Index n) {
  constexpr int kLanes = 8;
  const double first = x[0];
  if (std::isnan(first) || n < 2 * kLanes) return min_sequential(x, n);
  double lane[kLanes];
  Index i = 0;
#if defined(__SSE2__)
  // _mm_min_pd(a, m) is exactly (a < m ? a : m), NaN included (Intel SDM, MINPD).
  __m128d m0 = _mm_set1_pd(first), m1 = m0, m2 = m0, m3 = m0;
  for (; i + kLanes <= n; i += kLanes) {
    m0 = _mm_min_pd(_mm_loadu_pd(x + i), m0);
    m1 = _mm_min_pd(_mm_loadu_pd(x + i + 2), m1);
    m2 = _mm_min_pd(_mm_loadu_pd(x + i + 4), m2);
    m3 = _mm_min_pd(_mm_loadu_pd(x + i + 6), m3);
  }
  _mm_storeu_pd(lane, m0);
  _mm_storeu_pd(lane + 2, m1);
  _mm_storeu_pd(lane + 4, m2);
  _mm_storeu_pd(lane + 6, m3);
#else
  for (int l = 0; l < kLanes; ++l) lane[l] = first;
  for (; i + kLanes <= n; i += kLanes) {
    for (int l = 0; l < kLanes; ++l) {
      const double a = x[i + l];
      lane[l] = a < lane[l] ? a : lane[l];
    }
  }
#endif
  double m = first;
  for (int l = 0; l < kLanes; ++l) m = lane[l] < m ? lane[l] : m;
  for (; i < n; ++i) m = x[i] < m ? x[i] : m;
  if (m == 0.0) return min_sequential(x, n);
  return m;
}

double l1norm_raw(const double* x, Index n) {
  double sum = 0.0;
  for (Index i = 0; i < n; ++i) sum += std::fabs(x[i]);
  return sum;
}

// Blocked sums (FastNVectorOptions::blocked_sums): 8 interleaved partial sums, lane l taking
// entries i = l (mod 8) in index order, combined pairwise, then the tail in index order. The
// order is fixed in the source, so every machine gives the same bits; the independent chains
// let the additions overlap instead of waiting on one another.
constexpr int kSumLanes = 8;

template <class Term>
double blocked_sum(Index n, Term term) {
  double acc[kSumLanes] = {};
  Index i = 0;
  for (; i + kSumLanes <= n; i += kSumLanes) {
    for (int l = 0; l < kSumLanes; ++l) acc[l] += term(i + l);
  }
  double sum = ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]));
  for (; i < n; ++i) sum += term(i);
  return sum;
}

double dot_blocked(const double* x, const double* y, Index n) {
  return blocked_sum(n, [x, y](Index i) { return x[i] * y[i]; });
}

double wsqrsum_blocked(const double* x, const double* w, Index n) {
  return blocked_sum(n, [x, w](Index i) {
    const double p = x[i] * w[i];
    return p * p;
  });
}

double wsqrsum_mask_blocked(const double* x, const double* w, const double* id, Index n) {
  return blocked_sum(n, [x, w, id](Index i) {
    const double p = x[i] * w[i];
    return id[i] > 0.0 ? p * p : 0.0;
  });
}

double l1norm_blocked(const double* x, Index n) {
  return blocked_sum(n, [x](Index i) { return std::fabs(x[i]); });
}

// ---------------------------------------------------------------- vector construction

N_Vector_ID op_get_id(N_Vector) { return SUNDIALS_NVEC_CUSTOM; }
N_Vector_ID op_get_id_serial(N_Vector) { return SUNDIALS_NVEC_SERIAL; }
void set_ops(N_Vector_Ops ops, FastNVectorId id);
bool blocked(N_Vector v) { return content(v)->blocked_sums; }

// A new vector; `data` is wrapped when non-null, otherwise `allocate` decides whether to own a
// fresh buffer. Returns null on allocation failure (callers inside SUNDIALS expect that).
// `like` (optional) supplies the operations table to copy, so clones keep the reported ID.
N_Vector new_vector(SUNContext ctx, Index n, double* data, bool allocate_data,
                    const FastNVectorOptions& opts, N_Vector like) noexcept {
  N_Vector v = N_VNewEmpty(ctx);
  if (v == nullptr) return nullptr;
  if (like != nullptr) {
    if (N_VCopyOps(like, v) != 0) {
      N_VFreeEmpty(v);
      return nullptr;
    }
  } else {
    set_ops(v->ops, opts.id);
  }
  auto* c = static_cast<Content*>(std::calloc(1, sizeof(Content)));
  if (c == nullptr) {
    N_VFreeEmpty(v);
    return nullptr;
  }
  c->length = n;
  c->own_data = SUNFALSE;
  c->blocked_sums = like != nullptr ? blocked(like) : opts.blocked_sums;
  if (data != nullptr) {
    c->data = data;
  } else if (allocate_data && n > 0) {
    c->owned = allocate(n);
    if (c->owned == nullptr) {
      std::free(c);
      N_VFreeEmpty(v);
      return nullptr;
    }
    c->data = c->owned;
  }
  v->content = c;
  return v;
}

N_Vector op_clone_empty(N_Vector w) {
  if (w == nullptr) return nullptr;
  return new_vector(w->sunctx, len(w), nullptr, false, {}, w);
}

N_Vector op_clone(N_Vector w) {
  if (w == nullptr) return nullptr;
  return new_vector(w->sunctx, len(w), nullptr, true, {}, w);
}

void op_destroy(N_Vector v) {
  if (v == nullptr) return;
  if (v->content != nullptr) {
    Content* c = content(v);
    std::free(c->owned);
    std::free(c);
    v->content = nullptr;
  }
  N_VFreeEmpty(v);
}

void op_space(N_Vector v, sunindextype* lrw, sunindextype* liw) {
  *lrw = len(v);  // as the serial vector: one real per entry, one integer (the length)
  *liw = 1;
}

realtype* op_get_array_pointer(N_Vector v) { return dat(v); }

// Redirects the vector to caller memory; an owned buffer stays owned and is freed on destroy, so
// pointing back and forth (as CVODE's difference-quotient Jacobian does) never leaks or dangles.
void op_set_array_pointer(realtype* data, N_Vector v) {
  if (len(v) > 0) content(v)->data = data;
}

sunindextype op_get_length(N_Vector v) { return len(v); }

// ---------------------------------------------------------------- standard operations

void op_linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  linear_sum_raw(a, dat(x), b, dat(y), dat(z), len(z));
}

void op_const(realtype c, N_Vector z) { fill_raw(c, dat(z), len(z)); }

void op_prod(N_Vector x, N_Vector y, N_Vector z) {
  const double* xd = dat(x);
  const double* yd = dat(y);
  double* zd = dat(z);
  const Index n = len(z);
  ICESIM_SIMD for (Index i = 0; i < n; ++i) zd[i] = xd[i] * yd[i];
}

void op_div(N_Vector x, N_Vector y, N_Vector z) {
  const double* xd = dat(x);
  const double* yd = dat(y);
  double* zd = dat(z);
  const Index n = len(z);
  ICESIM_SIMD for (Index i = 0; i < n; ++i) zd[i] = xd[i] / yd[i];
}

void op_scale(realtype c, N_Vector x, N_Vector z) { scale_raw(c, dat(x), dat(z), len(z)); }

void op_abs(N_Vector x, N_Vector z) {
  const double* xd = dat(x);
  double* zd = dat(z);
  const Index n = len(z);
  ICESIM_SIMD for (Index i = 0; i < n; ++i) zd[i] = std::fabs(xd[i]);
}

void op_inv(N_Vector x, N_Vector z) {
  const double* xd = dat(x);
  double* zd = dat(z);
  const Index n = len(z);
  ICESIM_SIMD for (Index i = 0; i < n; ++i) zd[i] = 1.0 / xd[i];
}

void op_add_const(N_Vector x, realtype b, N_Vector z) {
  const double* xd = dat(x);
  double* zd = dat(z);
  const Index n = len(z);
  ICESIM_SIMD for (Index i = 0; i < n; ++i) zd[i] = xd[i] + b;
}

realtype op_dot_prod(N_Vector x, N_Vector y) {
  return blocked(x) ? dot_blocked(dat(x), dat(y), len(x)) : dot_raw(dat(x), dat(y), len(x));
}

realtype op_max_norm(N_Vector x) { return maxnorm_raw(dat(x), len(x)); }

realtype op_wsqrsum(N_Vector x, N_Vector w) {
  return blocked(x) ? wsqrsum_blocked(dat(x), dat(w), len(x)) : wsqrsum_raw(dat(x), dat(w), len(x));
}

realtype op_wsqrsum_mask(N_Vector x, N_Vector w, N_Vector id) {
  return blocked(x) ? wsqrsum_mask_blocked(dat(x), dat(w), dat(id), len(x))
                    : wsqrsum_mask_raw(dat(x), dat(w), dat(id), len(x));
}

// sqrt(sum (x_i w_i)^2 / N) (SUNDIALS user guide, N_VWrmsNorm).
realtype op_wrms_norm(N_Vector x, N_Vector w) {
  return sun_rsqrt(op_wsqrsum(x, w) / static_cast<double>(len(x)));
}

realtype op_wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
  return sun_rsqrt(op_wsqrsum_mask(x, w, id) / static_cast<double>(len(x)));
}

realtype op_min(N_Vector x) {
  if (len(x) <= 0) return SUN_BIG_REAL;  // defined here; the serial vector would read x[0]
  return min_raw(dat(x), len(x));
}

// sqrt(sum (x_i w_i)^2) (N_VWL2Norm).
realtype op_wl2_norm(N_Vector x, N_Vector w) { return sun_rsqrt(op_wsqrsum(x, w)); }

realtype op_l1_norm(N_Vector x) {
  return blocked(x) ? l1norm_blocked(dat(x), len(x)) : l1norm_raw(dat(x), len(x));
}

// z_i = 1 if |x_i| >= c else 0 (N_VCompare).
void op_compare(realtype c, N_Vector x, N_Vector z) {
  const double* xd = dat(x);
  double* zd = dat(z);
  const Index n = len(z);
  ICESIM_SIMD for (Index i = 0; i < n; ++i) zd[i] = std::fabs(xd[i]) >= c ? 1.0 : 0.0;
}

// z_i = 1 / x_i where x_i != 0 (other z_i untouched); false if any x_i == 0 (N_VInvTest).
booleantype op_inv_test(N_Vector x, N_Vector z) {
  const double* xd = dat(x);
  double* zd = dat(z);
  const Index n = len(x);
  bool zero_found = false;
  for (Index i = 0; i < n; ++i) {
    if (xd[i] == 0.0) {
      zero_found = true;
    } else {
      zd[i] = 1.0 / xd[i];
    }
  }
  return zero_found ? SUNFALSE : SUNTRUE;
}

// m_i = 1 where constraint c_i (+-2: x > 0 / x < 0, +-1: x >= 0 / x <= 0) is violated, else 0;
// returns false if any is violated (N_VConstrMask, SUNDIALS user guide).
booleantype op_constr_mask(N_Vector c, N_Vector x, N_Vector m) {
  const double* cd = dat(c);
  const double* xd = dat(x);
  double* md = dat(m);
  const Index n = len(x);
  bool violated = false;
  for (Index i = 0; i < n; ++i) {
    md[i] = 0.0;
    if (cd[i] == 0.0) continue;
    const double xc = xd[i] * cd[i];
    const double ac = std::fabs(cd[i]);
    if ((ac > 1.5 && xc <= 0.0) || (ac > 0.5 && xc < 0.0)) {
      md[i] = 1.0;
      violated = true;
    }
  }
  return violated ? SUNFALSE : SUNTRUE;
}

// min over denom_i != 0 of num_i / denom_i, or SUN_BIG_REAL if none (N_VMinQuotient).
realtype op_min_quotient(N_Vector num, N_Vector denom) {
  const double* nd = dat(num);
  const double* dd = dat(denom);
  const Index n = len(num);
  bool first = true;
  double m = SUN_BIG_REAL;
  for (Index i = 0; i < n; ++i) {
    if (dd[i] == 0.0) continue;
    const double q = nd[i] / dd[i];
    if (first) {
      m = q;
      first = false;
    } else {
      m = m < q ? m : q;  // SUNMIN(m, q)
    }
  }
  return m;
}

// ---------------------------------------------------------------- fused operations

int op_linear_combination(int nvec, realtype* c, N_Vector* X, N_Vector z) {
  if (nvec < 1) return -1;
  linear_combination_raw(
      nvec, c, [X](int i) -> const double* { return dat(X[i]); }, dat(z), len(z));
  return 0;
}

// Z[i] = a[i] x + Y[i] (N_VScaleAddMulti). Blocked over entries so x stays in L1; each entry
// sees the same sequence of operations as in the serial vector's vector-by-vector loops.
int op_scale_add_multi(int nvec, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  if (nvec < 1) return -1;
  const Index n = len(x);
  const double* xd = dat(x);
  if (nvec == 1) {
    linear_sum_raw(a[0], xd, 1.0, dat(Y[0]), dat(Z[0]), n);
    return 0;
  }
  for (Index start = 0; start < n; start += kChunk) {
    const Index m = std::min(kChunk, n - start);
    const double* xc = xd + start;
    for (int i = 0; i < nvec; ++i) {
      const double ai = a[i];
      double* zc = dat(Z[i]) + start;
      const double* yc = dat(Y[i]) + start;
      if (zc == yc) {
        ICESIM_SIMD for (Index k = 0; k < m; ++k) zc[k] += ai * xc[k];
      } else {
        ICESIM_SIMD for (Index k = 0; k < m; ++k) zc[k] = ai * xc[k] + yc[k];
      }
    }
  }
  return 0;
}

// dotprods[i] = x . Y[i] (N_VDotProdMulti), four at a time in one pass over x.
int op_dot_prod_multi(int nvec, N_Vector x, N_Vector* Y, realtype* dotprods) {
  if (nvec < 1) return -1;
  const Index n = len(x);
  const double* xd = dat(x);
  if (blocked(x)) {
    for (int i = 0; i < nvec; ++i) dotprods[i] = dot_blocked(xd, dat(Y[i]), n);
    return 0;
  }
  int i = 0;
  for (; i + 4 <= nvec; i += 4) {
    dot4_raw(xd, dat(Y[i]), dat(Y[i + 1]), dat(Y[i + 2]), dat(Y[i + 3]), n, dotprods + i);
  }
  for (; i < nvec; ++i) dotprods[i] = dot_raw(xd, dat(Y[i]), n);
  return 0;
}

// ---------------------------------------------------------------- vector-array operations

int op_linear_sum_vector_array(int nvec, realtype a, N_Vector* X, realtype b, N_Vector* Y,
                               N_Vector* Z) {
  if (nvec < 1) return -1;
  for (int i = 0; i < nvec; ++i) linear_sum_raw(a, dat(X[i]), b, dat(Y[i]), dat(Z[i]), len(Z[i]));
  return 0;
}

int op_scale_vector_array(int nvec, realtype* c, N_Vector* X, N_Vector* Z) {
  if (nvec < 1) return -1;
  for (int i = 0; i < nvec; ++i) scale_raw(c[i], dat(X[i]), dat(Z[i]), len(Z[i]));
  return 0;
}

int op_const_vector_array(int nvec, realtype c, N_Vector* Z) {
  if (nvec < 1) return -1;
  for (int i = 0; i < nvec; ++i) fill_raw(c, dat(Z[i]), len(Z[i]));
  return 0;
}

int op_wrms_norm_vector_array(int nvec, N_Vector* X, N_Vector* W, realtype* nrm) {
  if (nvec < 1) return -1;
  for (int i = 0; i < nvec; ++i) nrm[i] = op_wrms_norm(X[i], W[i]);
  return 0;
}

int op_wrms_norm_mask_vector_array(int nvec, N_Vector* X, N_Vector* W, N_Vector id, realtype* nrm) {
  if (nvec < 1) return -1;
  for (int i = 0; i < nvec; ++i) nrm[i] = op_wrms_norm_mask(X[i], W[i], id);
  return 0;
}

// Z[j][i] = a[j] X[i] + Y[j][i], j < nsum, i < nvec (N_VScaleAddMultiVectorArray). The serial
// vector's special cases all round like a x + y, so one loop in its (i outer, j inner) order
// reproduces it.
int op_scale_add_multi_vector_array(int nvec, int nsum, realtype* a, N_Vector* X, N_Vector** Y,
                                    N_Vector** Z) {
  if (nvec < 1 || nsum < 1) return -1;
  for (int i = 0; i < nvec; ++i) {
    const Index n = len(X[i]);
    const double* xd = dat(X[i]);
    for (Index start = 0; start < n; start += kChunk) {
      const Index m = std::min(kChunk, n - start);
      const double* xc = xd + start;
      for (int j = 0; j < nsum; ++j) {
        const double aj = a[j];
        double* zc = dat(Z[j][i]) + start;
        const double* yc = dat(Y[j][i]) + start;
        if (zc == yc) {
          ICESIM_SIMD for (Index k = 0; k < m; ++k) zc[k] += aj * xc[k];
        } else {
          ICESIM_SIMD for (Index k = 0; k < m; ++k) zc[k] = aj * xc[k] + yc[k];
        }
      }
    }
  }
  return 0;
}

// Z[i] = sum_j c[j] X[j][i] (N_VLinearCombinationVectorArray), each i like N_VLinearCombination.
int op_linear_combination_vector_array(int nvec, int nsum, realtype* c, N_Vector** X, N_Vector* Z) {
  if (nvec < 1 || nsum < 1) return -1;
  for (int i = 0; i < nvec; ++i) {
    linear_combination_raw(
        nsum, c, [X, i](int j) -> const double* { return dat(X[j][i]); }, dat(Z[i]), len(Z[i]));
  }
  return 0;
}

// ---------------------------------------------------------------- buffers, printing

int op_buf_size(N_Vector x, sunindextype* size) {
  if (size == nullptr) return -1;
  *size = len(x) * static_cast<Index>(sizeof(double));
  return 0;
}

int op_buf_pack(N_Vector x, void* buf) {
  if (buf == nullptr) return -1;
  if (len(x) > 0) std::memcpy(buf, dat(x), static_cast<std::size_t>(len(x)) * sizeof(double));
  return 0;
}

int op_buf_unpack(N_Vector x, void* buf) {
  if (buf == nullptr) return -1;
  if (len(x) > 0) std::memcpy(dat(x), buf, static_cast<std::size_t>(len(x)) * sizeof(double));
  return 0;
}

void op_print_file(N_Vector x, FILE* f) {
  for (Index i = 0; i < len(x); ++i) std::fprintf(f, "%.17g\n", dat(x)[i]);
  std::fprintf(f, "\n");
}

void op_print(N_Vector x) { op_print_file(x, stdout); }

void set_ops(N_Vector_Ops ops, FastNVectorId id) {
  // constructors, destructors, utilities
  ops->nvgetvectorid = id == FastNVectorId::kSerial ? op_get_id_serial : op_get_id;
  ops->nvclone = op_clone;
  ops->nvcloneempty = op_clone_empty;
  ops->nvdestroy = op_destroy;
  ops->nvspace = op_space;
  ops->nvgetarraypointer = op_get_array_pointer;
  ops->nvsetarraypointer = op_set_array_pointer;
  ops->nvgetlength = op_get_length;
  ops->nvgetlocallength = op_get_length;
  // standard
  ops->nvlinearsum = op_linear_sum;
  ops->nvconst = op_const;
  ops->nvprod = op_prod;
  ops->nvdiv = op_div;
  ops->nvscale = op_scale;
  ops->nvabs = op_abs;
  ops->nvinv = op_inv;
  ops->nvaddconst = op_add_const;
  ops->nvdotprod = op_dot_prod;
  ops->nvmaxnorm = op_max_norm;
  ops->nvwrmsnorm = op_wrms_norm;
  ops->nvwrmsnormmask = op_wrms_norm_mask;
  ops->nvmin = op_min;
  ops->nvwl2norm = op_wl2_norm;
  ops->nvl1norm = op_l1_norm;
  ops->nvcompare = op_compare;
  ops->nvinvtest = op_inv_test;
  ops->nvconstrmask = op_constr_mask;
  ops->nvminquotient = op_min_quotient;
  // fused
  ops->nvlinearcombination = op_linear_combination;
  ops->nvscaleaddmulti = op_scale_add_multi;
  ops->nvdotprodmulti = op_dot_prod_multi;
  // vector arrays
  ops->nvlinearsumvectorarray = op_linear_sum_vector_array;
  ops->nvscalevectorarray = op_scale_vector_array;
  ops->nvconstvectorarray = op_const_vector_array;
  ops->nvwrmsnormvectorarray = op_wrms_norm_vector_array;
  ops->nvwrmsnormmaskvectorarray = op_wrms_norm_mask_vector_array;
  ops->nvscaleaddmultivectorarray = op_scale_add_multi_vector_array;
  ops->nvlinearcombinationvectorarray = op_linear_combination_vector_array;
  // local reductions (serial: the same as the global ones)
  ops->nvdotprodlocal = op_dot_prod;
  ops->nvmaxnormlocal = op_max_norm;
  ops->nvminlocal = op_min;
  ops->nvl1normlocal = op_l1_norm;
  ops->nvinvtestlocal = op_inv_test;
  ops->nvconstrmasklocal = op_constr_mask;
  ops->nvminquotientlocal = op_min_quotient;
  ops->nvwsqrsumlocal = op_wsqrsum;
  ops->nvwsqrsummasklocal = op_wsqrsum_mask;
  ops->nvdotprodmultilocal = op_dot_prod_multi;
  // XBraid buffers, debugging
  ops->nvbufsize = op_buf_size;
  ops->nvbufpack = op_buf_pack;
  ops->nvbufunpack = op_buf_unpack;
  ops->nvprint = op_print;
  ops->nvprintfile = op_print_file;
}

N_Vector checked_new(SUNContext ctx, sunindextype length, double* data, bool allocate_data,
                     const FastNVectorOptions& opts, const char* what) {
  if (length < 0) {
    throw InputError(std::string(what) + ": expected a non-negative length, got " +
                     std::to_string(length));
  }
  if (ctx == nullptr) throw RunError(std::string(what) + ": null SUNContext");
  N_Vector v = new_vector(ctx, length, data, allocate_data, opts, nullptr);
  if (v == nullptr) {
    throw RunError(std::string(what) + ": could not allocate a vector of " +
                   std::to_string(length) + " entries");
  }
  return v;
}

}  // namespace

N_Vector make_fast_nvector(sunindextype length, SUNContext ctx, const FastNVectorOptions& options) {
  return checked_new(ctx, length, nullptr, true, options, "make_fast_nvector");
}

N_Vector wrap_fast_nvector(double* data, sunindextype length, SUNContext ctx,
                           const FastNVectorOptions& options) {
  if (data == nullptr && length > 0) {
    throw InputError("wrap_fast_nvector: null data for a vector of " + std::to_string(length) +
                     " entries");
  }
  return checked_new(ctx, length, data, false, options, "wrap_fast_nvector");
}

bool is_fast_nvector(N_Vector v) {
  return v != nullptr && v->ops != nullptr && v->content != nullptr &&
         (v->ops->nvgetvectorid == op_get_id || v->ops->nvgetvectorid == op_get_id_serial);
}

double* fast_nvector_data(N_Vector v) {
  if (!is_fast_nvector(v)) throw RunError("fast_nvector_data: not a fast N_Vector");
  return dat(v);
}

sunindextype fast_nvector_length(N_Vector v) {
  if (!is_fast_nvector(v)) throw RunError("fast_nvector_length: not a fast N_Vector");
  return len(v);
}

// ---------------------------------------------------------------- FastNVector

FastNVector::FastNVector(sunindextype length, SUNContext ctx, const FastNVectorOptions& options)
    : v_(make_fast_nvector(length, ctx, options)) {}

FastNVector FastNVector::wrap(double* data, sunindextype length, SUNContext ctx,
                              const FastNVectorOptions& options) {
  return FastNVector(wrap_fast_nvector(data, length, ctx, options));
}

FastNVector FastNVector::adopt(N_Vector v) {
  if (!is_fast_nvector(v)) throw RunError("FastNVector::adopt: not a fast N_Vector");
  return FastNVector(v);
}

FastNVector::FastNVector(FastNVector&& other) noexcept : v_(std::exchange(other.v_, nullptr)) {}

FastNVector& FastNVector::operator=(FastNVector&& other) noexcept {
  if (this != &other) {
    if (v_ != nullptr) N_VDestroy(v_);
    v_ = std::exchange(other.v_, nullptr);
  }
  return *this;
}

FastNVector::~FastNVector() {
  if (v_ != nullptr) N_VDestroy(v_);
}

double* FastNVector::data() const { return v_ == nullptr ? nullptr : dat(v_); }

sunindextype FastNVector::size() const { return v_ == nullptr ? 0 : len(v_); }

std::span<double> FastNVector::span() const { return {data(), static_cast<std::size_t>(size())}; }

N_Vector FastNVector::release() { return std::exchange(v_, nullptr); }

}  // namespace icesim::core
