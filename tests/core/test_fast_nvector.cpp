// Tests of core/fast_nvector: every operation against SUNDIALS's N_Vector_Serial on the same
// random data (bit-identical: the fast vector performs the same floating-point operations in the
// same order), and whole integrations (ERKStep, ARKStep, MRIStep, CVODE) that must give the same
// trajectory with either vector and match the exact solution of a linear ODE.
#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <arkode/arkode_mristep.h>
#include <cvode/cvode.h>
#include <cvode/cvode_diag.h>
#include <cvode/cvode_ls.h>
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_nvector.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/damped_oscillators.hpp"
#include "core/errors.hpp"
#include "core/fast_nvector.hpp"

namespace icesim::core {
namespace {

using verification::DampedOscillators;

// Longer than one 512-entry block and not a multiple of the 8 lanes, so block and lane tails run.
constexpr sunindextype kN = 1037;

// Uniform double in [lo, hi) from the raw 64-bit output (53 random mantissa bits), portable.
double uniform(std::mt19937_64& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

class Context {
 public:
  Context() {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw RunError("SUNContext_Create failed");
  }
  ~Context() { SUNContext_Free(&ctx_); }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  operator SUNContext() const { return ctx_; }  // NOLINT

 private:
  SUNContext ctx_ = nullptr;
};

// The same vector twice: a serial one (fused and array ops enabled, so each op compares with the
// serial implementation of that op, not SUNDIALS's generic fallback) and a fast one.
class Pair {
 public:
  Pair(sunindextype n, SUNContext ctx)
      : s_(N_VNew_Serial(n, ctx)), f_(make_fast_nvector(n, ctx)), n_(n) {
    N_VEnableFusedOps_Serial(s_, SUNTRUE);
    N_VConst(0.0, s_);
    N_VConst(0.0, f_);
  }
  ~Pair() {
    N_VDestroy(s_);
    N_VDestroy(f_);
  }
  Pair(const Pair&) = delete;
  Pair& operator=(const Pair&) = delete;

  void fill(std::mt19937_64& rng, double lo, double hi) {
    for (sunindextype i = 0; i < n_; ++i) set(i, uniform(rng, lo, hi));
  }
  void set(sunindextype i, double v) {
    N_VGetArrayPointer(s_)[i] = v;
    N_VGetArrayPointer(f_)[i] = v;
  }
  N_Vector s() const { return s_; }
  N_Vector f() const { return f_; }
  sunindextype n() const { return n_; }

 private:
  N_Vector s_;
  N_Vector f_;
  sunindextype n_;
};

// Counts entries whose bit patterns differ between the serial and the fast vector.
::testing::AssertionResult identical(const Pair& p) {
  const double* s = N_VGetArrayPointer(p.s());
  const double* f = fast_nvector_data(p.f());
  for (sunindextype i = 0; i < p.n(); ++i) {
    if (bits(s[i]) != bits(f[i])) {
      return ::testing::AssertionFailure()
             << "entry " << i << ": serial " << s[i] << " fast " << f[i];
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult same_bits(double s, double f) {
  if (bits(s) == bits(f)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "serial " << s << " fast " << f;
}

class FastNVectorOps : public ::testing::Test {
 protected:
  Context ctx_;
  std::mt19937_64 rng_{20261214};
};

// ------------------------------------------------------------------ construction and utilities

TEST_F(FastNVectorOps, ConstructionCloneAndUtilities) {
  N_Vector v = make_fast_nvector(kN, ctx_);
  EXPECT_EQ(N_VGetVectorID(v), SUNDIALS_NVEC_CUSTOM);
  EXPECT_EQ(N_VGetLength(v), kN);
  EXPECT_TRUE(is_fast_nvector(v));
  EXPECT_EQ(fast_nvector_length(v), kN);
  ASSERT_NE(fast_nvector_data(v), nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(fast_nvector_data(v)) % 64, 0u);
  sunindextype lrw = 0, liw = 0;
  N_VSpace(v, &lrw, &liw);
  EXPECT_EQ(lrw, kN);
  EXPECT_EQ(liw, 1);
  EXPECT_EQ(N_VGetCommunicator(v), nullptr);

  N_Vector c = N_VClone(v);
  EXPECT_TRUE(is_fast_nvector(c));
  EXPECT_EQ(N_VGetLength(c), kN);
  EXPECT_NE(N_VGetArrayPointer(c), N_VGetArrayPointer(v));
  N_VConst(2.5, c);  // writes the whole owned buffer (ASan checks the bounds)
  EXPECT_EQ(N_VGetArrayPointer(c)[kN - 1], 2.5);

  N_Vector e = N_VCloneEmpty(v);
  EXPECT_EQ(N_VGetArrayPointer(e), nullptr);
  EXPECT_EQ(N_VGetLength(e), kN);
  // Pointing an owned vector elsewhere and back must neither leak nor free the wrong buffer.
  double* own = N_VGetArrayPointer(c);
  std::vector<double> other(kN, 1.0);
  N_VSetArrayPointer(other.data(), c);
  EXPECT_EQ(N_VGetArrayPointer(c), other.data());
  N_VSetArrayPointer(own, c);
  N_VSetArrayPointer(other.data(), e);
  EXPECT_EQ(N_VMaxNorm(e), 1.0);

  N_VDestroy(e);
  N_VDestroy(c);
  N_VDestroy(v);

  N_Vector zero = make_fast_nvector(0, ctx_);
  EXPECT_EQ(N_VGetLength(zero), 0);
  EXPECT_EQ(N_VMaxNorm(zero), 0.0);
  N_VDestroy(zero);
}

TEST_F(FastNVectorOps, WrapSharesCallerMemory) {
  std::vector<double> mem(kN, 0.0);
  {
    FastNVector w = FastNVector::wrap(mem.data(), kN, ctx_);
    EXPECT_EQ(w.data(), mem.data());
    N_VConst(3.0, w);
    N_Vector c = N_VClone(w);  // a clone of a wrapper owns its own data
    EXPECT_NE(N_VGetArrayPointer(c), mem.data());
    N_VScale(2.0, w, c);
    EXPECT_EQ(N_VGetArrayPointer(c)[5], 6.0);
    N_VDestroy(c);
  }  // destroying the wrapper must not free caller memory (ASan would report it)
  for (double x : mem) ASSERT_EQ(x, 3.0);
}

TEST_F(FastNVectorOps, HolderMovesAndReleases) {
  FastNVector a(10, ctx_);
  EXPECT_EQ(a.size(), 10);
  EXPECT_EQ(a.span().size(), 10u);
  N_Vector raw = a.get();
  FastNVector b(std::move(a));
  EXPECT_EQ(a.get(), nullptr);  // NOLINT(bugprone-use-after-move): moved-from state is specified
  EXPECT_EQ(b.get(), raw);
  FastNVector c;
  c = std::move(b);
  EXPECT_EQ(c.get(), raw);
  N_Vector r = c.release();
  EXPECT_EQ(c.get(), nullptr);
  FastNVector d = FastNVector::adopt(r);
  EXPECT_EQ(d.size(), 10);
}

TEST_F(FastNVectorOps, RejectsBadArguments) {
  EXPECT_THROW(make_fast_nvector(-1, ctx_), InputError);
  EXPECT_THROW(wrap_fast_nvector(nullptr, 4, ctx_), InputError);
  EXPECT_THROW(make_fast_nvector(4, nullptr), RunError);
  N_Vector s = N_VNew_Serial(4, ctx_);
  EXPECT_FALSE(is_fast_nvector(s));
  EXPECT_THROW(fast_nvector_data(s), RunError);
  EXPECT_THROW(fast_nvector_length(s), RunError);
  EXPECT_THROW(FastNVector::adopt(s), RunError);
  N_VDestroy(s);
}

TEST_F(FastNVectorOps, BufferPackUnpackRoundTrip) {
  Pair x(kN, ctx_);
  x.fill(rng_, -1.0, 1.0);
  sunindextype size = 0;
  ASSERT_EQ(N_VBufSize(x.f(), &size), 0);
  EXPECT_EQ(size, kN * static_cast<sunindextype>(sizeof(double)));
  std::vector<double> buf(kN);
  ASSERT_EQ(N_VBufPack(x.f(), buf.data()), 0);
  N_VConst(0.0, x.f());
  ASSERT_EQ(N_VBufUnpack(x.f(), buf.data()), 0);
  EXPECT_TRUE(identical(x));
}

// ------------------------------------------------------------------ standard operations

TEST_F(FastNVectorOps, LinearSumAllCasesAndAliasing) {
  const double c = 0.731;
  const double d = -1.913;
  const std::vector<std::pair<double, double>> coeffs = {{1, 1},  {1, -1}, {-1, 1}, {1, c},  {c, 1},
                                                         {-1, c}, {c, -1}, {c, c},  {c, -c}, {c, d},
                                                         {0, d},  {d, 0},  {-1, -1}};
  for (const auto& [a, b] : coeffs) {
    for (int alias = 0; alias < 3; ++alias) {  // 0: z distinct, 1: z == x, 2: z == y
      Pair x(kN, ctx_), y(kN, ctx_), z(kN, ctx_);
      x.fill(rng_, -1, 1);
      y.fill(rng_, -1, 1);
      const Pair& out = alias == 0 ? z : (alias == 1 ? x : y);
      N_VLinearSum(a, x.s(), b, y.s(), out.s());
      N_VLinearSum(a, x.f(), b, y.f(), out.f());
      EXPECT_TRUE(identical(out)) << "a=" << a << " b=" << b << " alias=" << alias;
    }
  }
}

TEST_F(FastNVectorOps, ElementwiseOps) {
  Pair x(kN, ctx_), y(kN, ctx_), z(kN, ctx_);
  x.fill(rng_, -1, 1);
  y.fill(rng_, 0.5, 1.5);

  N_VConst(0.37, z.s());
  N_VConst(0.37, z.f());
  EXPECT_TRUE(identical(z));
  N_VProd(x.s(), y.s(), z.s());
  N_VProd(x.f(), y.f(), z.f());
  EXPECT_TRUE(identical(z));
  N_VDiv(x.s(), y.s(), z.s());
  N_VDiv(x.f(), y.f(), z.f());
  EXPECT_TRUE(identical(z));
  for (double c : {1.0, -1.0, 0.0, 0.37, -4.1}) {
    N_VScale(c, x.s(), z.s());
    N_VScale(c, x.f(), z.f());
    EXPECT_TRUE(identical(z)) << "scale c=" << c;
    N_VScale(c, z.s(), z.s());  // in place
    N_VScale(c, z.f(), z.f());
    EXPECT_TRUE(identical(z)) << "scale in place c=" << c;
  }
  N_VAbs(x.s(), z.s());
  N_VAbs(x.f(), z.f());
  EXPECT_TRUE(identical(z));
  N_VInv(y.s(), z.s());
  N_VInv(y.f(), z.f());
  EXPECT_TRUE(identical(z));
  N_VAddConst(x.s(), -0.21, z.s());
  N_VAddConst(x.f(), -0.21, z.f());
  EXPECT_TRUE(identical(z));
  N_VCompare(0.5, x.s(), z.s());
  N_VCompare(0.5, x.f(), z.f());
  EXPECT_TRUE(identical(z));
  // In place (z == x) for the unary ops.
  N_VAbs(x.s(), x.s());
  N_VAbs(x.f(), x.f());
  EXPECT_TRUE(identical(x));
  N_VInv(x.s(), x.s());
  N_VInv(x.f(), x.f());
  EXPECT_TRUE(identical(x));
}

TEST_F(FastNVectorOps, Reductions) {
  Pair x(kN, ctx_), y(kN, ctx_), w(kN, ctx_), id(kN, ctx_);
  x.fill(rng_, -1, 1);
  y.fill(rng_, -1, 1);
  w.fill(rng_, 0.1, 10);
  for (sunindextype i = 0; i < kN; ++i) id.set(i, (i % 3 == 0) ? 0.0 : (i % 3 == 1 ? 1.0 : -1.0));

  EXPECT_TRUE(same_bits(N_VDotProd(x.s(), y.s()), N_VDotProd(x.f(), y.f())));
  EXPECT_TRUE(same_bits(N_VMaxNorm(x.s()), N_VMaxNorm(x.f())));
  EXPECT_TRUE(same_bits(N_VWrmsNorm(x.s(), w.s()), N_VWrmsNorm(x.f(), w.f())));
  EXPECT_TRUE(
      same_bits(N_VWrmsNormMask(x.s(), w.s(), id.s()), N_VWrmsNormMask(x.f(), w.f(), id.f())));
  EXPECT_TRUE(same_bits(N_VMin(x.s()), N_VMin(x.f())));
  EXPECT_TRUE(same_bits(N_VWL2Norm(x.s(), w.s()), N_VWL2Norm(x.f(), w.f())));
  EXPECT_TRUE(same_bits(N_VL1Norm(x.s()), N_VL1Norm(x.f())));
  // The local variants.
  EXPECT_TRUE(same_bits(N_VDotProdLocal(x.s(), y.s()), N_VDotProdLocal(x.f(), y.f())));
  EXPECT_TRUE(same_bits(N_VMaxNormLocal(x.s()), N_VMaxNormLocal(x.f())));
  EXPECT_TRUE(same_bits(N_VMinLocal(x.s()), N_VMinLocal(x.f())));
  EXPECT_TRUE(same_bits(N_VL1NormLocal(x.s()), N_VL1NormLocal(x.f())));
  EXPECT_TRUE(same_bits(N_VWSqrSumLocal(x.s(), w.s()), N_VWSqrSumLocal(x.f(), w.f())));
  EXPECT_TRUE(same_bits(N_VWSqrSumMaskLocal(x.s(), w.s(), id.s()),
                        N_VWSqrSumMaskLocal(x.f(), w.f(), id.f())));
  // An independent check that the reference itself is what we think: max |x| by std.
  double m = 0.0;
  for (sunindextype i = 0; i < kN; ++i) m = std::fmax(m, std::fabs(N_VGetArrayPointer(x.s())[i]));
  EXPECT_EQ(N_VMaxNorm(x.f()), m);
}

TEST_F(FastNVectorOps, MinAndMaxNormEdgeCases) {
  // The minimum in the lane tail, at the start, and signed zeros (the first zero met wins).
  for (sunindextype where : {sunindextype{0}, sunindextype{7}, kN / 2, kN - 1}) {
    Pair x(kN, ctx_);
    x.fill(rng_, 0.5, 1.0);
    x.set(where, -3.0);
    EXPECT_TRUE(same_bits(N_VMin(x.s()), N_VMin(x.f()))) << "min at " << where;
    EXPECT_TRUE(same_bits(N_VMaxNorm(x.s()), N_VMaxNorm(x.f()))) << "max at " << where;
  }
  {
    Pair x(kN, ctx_);
    x.fill(rng_, 0.5, 1.0);
    x.set(100, 0.0);
    x.set(200, -0.0);
    EXPECT_TRUE(same_bits(N_VMin(x.s()), N_VMin(x.f())));
    x.set(100, -0.0);
    x.set(200, 0.0);
    EXPECT_TRUE(same_bits(N_VMin(x.s()), N_VMin(x.f())));
  }
  {  // NaN entries are skipped by both; a NaN first entry is the serial vector's answer.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Pair x(kN, ctx_);
    x.fill(rng_, -1.0, 1.0);
    x.set(33, nan);
    EXPECT_TRUE(same_bits(N_VMin(x.s()), N_VMin(x.f())));
    EXPECT_TRUE(same_bits(N_VMaxNorm(x.s()), N_VMaxNorm(x.f())));
    x.set(0, nan);
    EXPECT_TRUE(std::isnan(N_VMin(x.s())));
    EXPECT_TRUE(std::isnan(N_VMin(x.f())));
  }
  {  // short vectors take the sequential path
    Pair x(5, ctx_);
    x.fill(rng_, -1.0, 1.0);
    EXPECT_TRUE(same_bits(N_VMin(x.s()), N_VMin(x.f())));
    EXPECT_TRUE(same_bits(N_VMaxNorm(x.s()), N_VMaxNorm(x.f())));
  }
}

TEST_F(FastNVectorOps, InvTestConstrMaskMinQuotient) {
  Pair x(kN, ctx_), z(kN, ctx_), c(kN, ctx_), m(kN, ctx_), num(kN, ctx_), den(kN, ctx_);
  x.fill(rng_, -1, 1);
  z.fill(rng_, -1, 1);
  EXPECT_EQ(N_VInvTest(x.s(), z.s()), N_VInvTest(x.f(), z.f()));
  EXPECT_EQ(N_VInvTest(x.f(), z.f()), SUNTRUE);
  EXPECT_TRUE(identical(z));
  x.set(17, 0.0);
  x.set(600, 0.0);
  z.fill(rng_, -1, 1);
  EXPECT_EQ(N_VInvTest(x.s(), z.s()), SUNFALSE);
  EXPECT_EQ(N_VInvTest(x.f(), z.f()), SUNFALSE);
  EXPECT_TRUE(identical(z));  // entries with x == 0 left as they were
  EXPECT_EQ(N_VInvTestLocal(x.s(), z.s()), N_VInvTestLocal(x.f(), z.f()));

  const double kinds[] = {0.0, 1.0, -1.0, 2.0, -2.0};
  for (sunindextype i = 0; i < kN; ++i) c.set(i, kinds[i % 5]);
  x.fill(rng_, 0.1, 1.0);  // satisfies every constraint except the negative ones
  for (sunindextype i = 0; i < kN; i += 5) x.set(i + 1 < kN ? i + 1 : i, 0.0);  // x = 0 under c = 1
  m.fill(rng_, -1, 1);
  const auto rs = N_VConstrMask(c.s(), x.s(), m.s());
  const auto rf = N_VConstrMask(c.f(), x.f(), m.f());
  EXPECT_EQ(rs, rf);
  EXPECT_EQ(rf, SUNFALSE);
  EXPECT_TRUE(identical(m));
  // Only c in {0, 1, 2} with x > 0: nothing violated.
  for (sunindextype i = 0; i < kN; ++i) c.set(i, static_cast<double>(i % 3));
  x.fill(rng_, 0.1, 1.0);
  EXPECT_EQ(N_VConstrMask(c.f(), x.f(), m.f()), SUNTRUE);
  EXPECT_EQ(N_VConstrMaskLocal(c.s(), x.s(), m.s()), N_VConstrMaskLocal(c.f(), x.f(), m.f()));
  EXPECT_TRUE(identical(m));

  num.fill(rng_, -1, 1);
  den.fill(rng_, -1, 1);
  for (sunindextype i = 0; i < kN; i += 4) den.set(i, 0.0);
  EXPECT_TRUE(same_bits(N_VMinQuotient(num.s(), den.s()), N_VMinQuotient(num.f(), den.f())));
  EXPECT_TRUE(
      same_bits(N_VMinQuotientLocal(num.s(), den.s()), N_VMinQuotientLocal(num.f(), den.f())));
  N_VConst(0.0, den.s());
  N_VConst(0.0, den.f());
  EXPECT_EQ(N_VMinQuotient(num.f(), den.f()), DBL_MAX);
  EXPECT_TRUE(same_bits(N_VMinQuotient(num.s(), den.s()), N_VMinQuotient(num.f(), den.f())));
}

// Blocked sums: a different summation order, so compare with the serial result through the
// summation error bound. Both vectors round the terms t_i (x_i y_i, (x_i w_i)^2, |x_i|)
// identically; only the order of addition differs, and any order of adding n terms is within
// gamma_{n-1} * sum|t_i| of their exact sum (Higham, Accuracy and Stability of Numerical
// Algorithms, 2nd ed., sec. 4.2), hence the two are within 2 gamma_n * sum|t_i| of each other;
// gamma_n = n u / (1 - n u).
double gamma_n(sunindextype n) {
  const double u = DBL_EPSILON / 2.0;
  return static_cast<double>(n) * u / (1.0 - static_cast<double>(n) * u);
}

TEST_F(FastNVectorOps, BlockedSumsWithinSummationErrorBound) {
  const FastNVectorOptions blocked{.blocked_sums = true};
  N_Vector x = make_fast_nvector(kN, ctx_, blocked);
  N_Vector w = N_VClone(x);  // inherits blocked sums
  N_Vector id = N_VClone(x);
  N_Vector xs = N_VNew_Serial(kN, ctx_), ws = N_VNew_Serial(kN, ctx_),
           ids = N_VNew_Serial(kN, ctx_);
  double abs_dot = 0.0, abs_l1 = 0.0, sq = 0.0, sq_mask = 0.0;
  for (sunindextype i = 0; i < kN; ++i) {
    const double xi = uniform(rng_, -1, 1), wi = uniform(rng_, 0.1, 10);
    const double mi = (i % 3 == 0) ? 0.0 : 1.0;
    fast_nvector_data(x)[i] = N_VGetArrayPointer(xs)[i] = xi;
    fast_nvector_data(w)[i] = N_VGetArrayPointer(ws)[i] = wi;
    fast_nvector_data(id)[i] = N_VGetArrayPointer(ids)[i] = mi;
    abs_dot += std::fabs(xi * wi);
    abs_l1 += std::fabs(xi);
    sq += (xi * wi) * (xi * wi);
    sq_mask += mi * (xi * wi) * (xi * wi);
  }
  const double g2 = 2.0 * gamma_n(kN);
  EXPECT_NEAR(N_VDotProd(x, w), N_VDotProd(xs, ws), g2 * abs_dot);
  EXPECT_NEAR(N_VL1Norm(x), N_VL1Norm(xs), g2 * abs_l1);
  EXPECT_NEAR(N_VWSqrSumLocal(x, w), N_VWSqrSumLocal(xs, ws), g2 * sq);
  EXPECT_NEAR(N_VWSqrSumMaskLocal(x, w, id), N_VWSqrSumMaskLocal(xs, ws, ids), g2 * sq_mask);
  // Norms: sqrt halves the relative error, plus one rounding of the division and the sqrt.
  const double rel = g2 + 4 * DBL_EPSILON;
  EXPECT_NEAR(N_VWrmsNorm(x, w), N_VWrmsNorm(xs, ws), rel * N_VWrmsNorm(xs, ws));
  EXPECT_NEAR(N_VWL2Norm(x, w), N_VWL2Norm(xs, ws), rel * N_VWL2Norm(xs, ws));
  EXPECT_NEAR(N_VWrmsNormMask(x, w, id), N_VWrmsNormMask(xs, ws, ids),
              rel * N_VWrmsNormMask(xs, ws, ids));
  // The blocked order really differs from the sequential one somewhere (else this test is moot).
  N_Vector plain = make_fast_nvector(kN, ctx_);
  std::copy_n(fast_nvector_data(x), kN, fast_nvector_data(plain));
  N_Vector plain_w = N_VClone(plain);
  std::copy_n(fast_nvector_data(w), kN, fast_nvector_data(plain_w));
  EXPECT_TRUE(same_bits(N_VDotProd(xs, ws), N_VDotProd(plain, plain_w)));
  const bool any_differs = bits(N_VDotProd(x, w)) != bits(N_VDotProd(xs, ws)) ||
                           bits(N_VL1Norm(x)) != bits(N_VL1Norm(xs)) ||
                           bits(N_VWSqrSumLocal(x, w)) != bits(N_VWSqrSumLocal(xs, ws));
  EXPECT_TRUE(any_differs);
  // Multi-vector forms agree with the single-vector blocked ops bit for bit.
  N_Vector ys[5] = {w, id, x, w, id};
  double d[5];
  ASSERT_EQ(N_VDotProdMulti(5, x, ys, d), 0);
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(same_bits(d[i], N_VDotProd(x, ys[i])));
  N_Vector xa[2] = {x, w}, wa[2] = {w, w};
  double nrm[2];
  ASSERT_EQ(N_VWrmsNormVectorArray(2, xa, wa, nrm), 0);
  EXPECT_TRUE(same_bits(nrm[0], N_VWrmsNorm(x, w)));
  EXPECT_TRUE(same_bits(nrm[1], N_VWrmsNorm(w, w)));
  for (N_Vector v : {x, w, id, xs, ws, ids, plain, plain_w}) N_VDestroy(v);
}

// ------------------------------------------------------------------ fused operations

// A set of `count` pairs with random contents and their serial / fast handle arrays.
class PairSet {
 public:
  PairSet(int count, sunindextype n, SUNContext ctx, std::mt19937_64& rng) {
    for (int i = 0; i < count; ++i) {
      pairs_.push_back(std::make_unique<Pair>(n, ctx));
      pairs_.back()->fill(rng, -1, 1);
      s_.push_back(pairs_.back()->s());
      f_.push_back(pairs_.back()->f());
    }
  }
  N_Vector* s() { return s_.data(); }
  N_Vector* f() { return f_.data(); }
  Pair& operator[](int i) { return *pairs_[static_cast<std::size_t>(i)]; }
  ::testing::AssertionResult all_identical() const {
    for (std::size_t i = 0; i < pairs_.size(); ++i) {
      auto r = identical(*pairs_[i]);
      if (!r) return r << " (vector " << i << ")";
    }
    return ::testing::AssertionSuccess();
  }

 private:
  std::vector<std::unique_ptr<Pair>> pairs_;
  std::vector<N_Vector> s_, f_;
};

TEST_F(FastNVectorOps, LinearCombination) {
  for (int nvec : {1, 2, 3, 5, 8}) {
    // 0: z distinct, 1: z == X[0] with c0 = 1, 2: z == X[0] with c0 != 1, 3: z == X[last] (the
    // serial loops then read z as updated by the earlier terms).
    for (int mode = 0; mode < 4; ++mode) {
      if (mode == 3 && nvec < 3) continue;
      PairSet xs(nvec, kN, ctx_, rng_);
      Pair z(kN, ctx_);
      std::vector<double> c;
      for (int i = 0; i < nvec; ++i) c.push_back(uniform(rng_, -2, 2));
      if (nvec == 2 && mode == 0) c[1] = c[0];  // the a == b special case of the linear sum
      if (mode == 1) c[0] = 1.0;
      const int zi = mode == 3 ? nvec - 1 : 0;
      N_Vector zs = mode == 0 ? z.s() : xs.s()[zi];
      N_Vector zf = mode == 0 ? z.f() : xs.f()[zi];
      ASSERT_EQ(N_VLinearCombination(nvec, c.data(), xs.s(), zs), 0);
      ASSERT_EQ(N_VLinearCombination(nvec, c.data(), xs.f(), zf), 0);
      EXPECT_TRUE(identical(z)) << "nvec=" << nvec << " mode=" << mode;
      EXPECT_TRUE(xs.all_identical()) << "nvec=" << nvec << " mode=" << mode;
    }
  }
}

TEST_F(FastNVectorOps, ScaleAddMultiAndDotProdMulti) {
  for (int nvec : {1, 3, 6}) {
    for (bool in_place : {false, true}) {
      Pair x(kN, ctx_);
      x.fill(rng_, -1, 1);
      PairSet ys(nvec, kN, ctx_, rng_), zs(nvec, kN, ctx_, rng_);
      std::vector<double> a;
      for (int i = 0; i < nvec; ++i) a.push_back(uniform(rng_, -2, 2));
      a[0] = 1.0;  // exercises the linear sum's a == 1 case when nvec == 1
      ASSERT_EQ(N_VScaleAddMulti(nvec, a.data(), x.s(), ys.s(), in_place ? ys.s() : zs.s()), 0);
      ASSERT_EQ(N_VScaleAddMulti(nvec, a.data(), x.f(), ys.f(), in_place ? ys.f() : zs.f()), 0);
      EXPECT_TRUE(ys.all_identical()) << "nvec=" << nvec;
      EXPECT_TRUE(zs.all_identical()) << "nvec=" << nvec;

      std::vector<double> ds(static_cast<std::size_t>(nvec)), df(ds.size());
      ASSERT_EQ(N_VDotProdMulti(nvec, x.s(), ys.s(), ds.data()), 0);
      ASSERT_EQ(N_VDotProdMulti(nvec, x.f(), ys.f(), df.data()), 0);
      for (int i = 0; i < nvec; ++i) EXPECT_TRUE(same_bits(ds[i], df[i])) << i;
      ASSERT_EQ(N_VDotProdMultiLocal(nvec, x.f(), ys.f(), df.data()), 0);
      for (int i = 0; i < nvec; ++i) EXPECT_TRUE(same_bits(ds[i], df[i])) << i;
    }
  }
}

// ------------------------------------------------------------------ vector-array operations

TEST_F(FastNVectorOps, VectorArrayOps) {
  const double c = 0.6180339887;
  for (int nvec : {1, 3}) {
    for (const auto& [a, b] :
         std::vector<std::pair<double, double>>{{1, 1}, {c, c}, {1, -c}, {c, -1.7}}) {
      PairSet xs(nvec, kN, ctx_, rng_), ys(nvec, kN, ctx_, rng_), zs(nvec, kN, ctx_, rng_);
      ASSERT_EQ(N_VLinearSumVectorArray(nvec, a, xs.s(), b, ys.s(), zs.s()), 0);
      ASSERT_EQ(N_VLinearSumVectorArray(nvec, a, xs.f(), b, ys.f(), zs.f()), 0);
      EXPECT_TRUE(zs.all_identical());
      ASSERT_EQ(N_VLinearSumVectorArray(nvec, a, xs.s(), 1.0, ys.s(), ys.s()), 0);  // axpy form
      ASSERT_EQ(N_VLinearSumVectorArray(nvec, a, xs.f(), 1.0, ys.f(), ys.f()), 0);
      EXPECT_TRUE(ys.all_identical());
    }
    PairSet xs(nvec, kN, ctx_, rng_), zs(nvec, kN, ctx_, rng_), ws(nvec, kN, ctx_, rng_);
    std::vector<double> cs;
    for (int i = 0; i < nvec; ++i) cs.push_back(uniform(rng_, -2, 2));
    ASSERT_EQ(N_VScaleVectorArray(nvec, cs.data(), xs.s(), zs.s()), 0);
    ASSERT_EQ(N_VScaleVectorArray(nvec, cs.data(), xs.f(), zs.f()), 0);
    EXPECT_TRUE(zs.all_identical());
    ASSERT_EQ(N_VScaleVectorArray(nvec, cs.data(), zs.s(), zs.s()), 0);
    ASSERT_EQ(N_VScaleVectorArray(nvec, cs.data(), zs.f(), zs.f()), 0);
    EXPECT_TRUE(zs.all_identical());
    ASSERT_EQ(N_VConstVectorArray(nvec, -0.25, zs.s()), 0);
    ASSERT_EQ(N_VConstVectorArray(nvec, -0.25, zs.f()), 0);
    EXPECT_TRUE(zs.all_identical());

    Pair id(kN, ctx_);
    for (sunindextype i = 0; i < kN; ++i) id.set(i, i % 4 == 0 ? 0.0 : 1.0);
    std::vector<double> ns(static_cast<std::size_t>(nvec)), nf(ns.size());
    ASSERT_EQ(N_VWrmsNormVectorArray(nvec, xs.s(), ws.s(), ns.data()), 0);
    ASSERT_EQ(N_VWrmsNormVectorArray(nvec, xs.f(), ws.f(), nf.data()), 0);
    for (int i = 0; i < nvec; ++i) EXPECT_TRUE(same_bits(ns[i], nf[i]));
    ASSERT_EQ(N_VWrmsNormMaskVectorArray(nvec, xs.s(), ws.s(), id.s(), ns.data()), 0);
    ASSERT_EQ(N_VWrmsNormMaskVectorArray(nvec, xs.f(), ws.f(), id.f(), nf.data()), 0);
    for (int i = 0; i < nvec; ++i) EXPECT_TRUE(same_bits(ns[i], nf[i]));
  }
}

TEST_F(FastNVectorOps, ScaleAddMultiVectorArrayAndLinearCombinationVectorArray) {
  for (int nvec : {1, 3}) {
    for (int nsum : {1, 2, 4}) {
      for (bool in_place : {false, true}) {
        PairSet xs(nvec, kN, ctx_, rng_);
        std::vector<std::unique_ptr<PairSet>> ys, zs;
        std::vector<N_Vector*> ys_s, ys_f, zs_s, zs_f;
        for (int j = 0; j < nsum; ++j) {
          ys.push_back(std::make_unique<PairSet>(nvec, kN, ctx_, rng_));
          zs.push_back(std::make_unique<PairSet>(nvec, kN, ctx_, rng_));
          ys_s.push_back(ys.back()->s());
          ys_f.push_back(ys.back()->f());
          zs_s.push_back(zs.back()->s());
          zs_f.push_back(zs.back()->f());
        }
        std::vector<double> a;
        for (int j = 0; j < nsum; ++j) a.push_back(uniform(rng_, -2, 2));
        if (nsum == 2) a[1] = -a[0];  // the a == -b special case of the linear sum
        ASSERT_EQ(N_VScaleAddMultiVectorArray(nvec, nsum, a.data(), xs.s(), ys_s.data(),
                                              in_place ? ys_s.data() : zs_s.data()),
                  0);
        ASSERT_EQ(N_VScaleAddMultiVectorArray(nvec, nsum, a.data(), xs.f(), ys_f.data(),
                                              in_place ? ys_f.data() : zs_f.data()),
                  0);
        for (int j = 0; j < nsum; ++j) {
          EXPECT_TRUE(ys[j]->all_identical()) << nvec << " " << nsum;
          EXPECT_TRUE(zs[j]->all_identical()) << nvec << " " << nsum;
        }
        // Z[i] = sum_j a[j] Y[j][i], in place on Y[0] when asked (X[0] == Z).
        PairSet out(nvec, kN, ctx_, rng_);
        N_Vector* os = in_place ? ys_s[0] : out.s();
        N_Vector* of = in_place ? ys_f[0] : out.f();
        if (in_place) a[0] = 1.0;
        ASSERT_EQ(N_VLinearCombinationVectorArray(nvec, nsum, a.data(), ys_s.data(), os), 0);
        ASSERT_EQ(N_VLinearCombinationVectorArray(nvec, nsum, a.data(), ys_f.data(), of), 0);
        EXPECT_TRUE(out.all_identical()) << nvec << " " << nsum;
        EXPECT_TRUE(ys[0]->all_identical()) << nvec << " " << nsum;
      }
    }
  }
}

// ------------------------------------------------------------------ integrators

// kFastSerialId: the fast vector reporting SUNDIALS_NVEC_SERIAL (needed by SUNLinSol_Dense);
// kFastBlocked: the fast vector with blocked sums.
enum class Kind { kFast, kFastSerialId, kFastBlocked, kSerialFused, kSerial };

N_Vector make_vector(Kind kind, sunindextype n, SUNContext ctx) {
  if (kind == Kind::kFast) return make_fast_nvector(n, ctx);
  if (kind == Kind::kFastSerialId) return make_fast_nvector(n, ctx, {.id = FastNVectorId::kSerial});
  if (kind == Kind::kFastBlocked) return make_fast_nvector(n, ctx, {.blocked_sums = true});
  N_Vector v = N_VNew_Serial(n, ctx);
  if (kind == Kind::kSerialFused) N_VEnableFusedOps_Serial(v, SUNTRUE);
  return v;
}

struct Trajectory {
  std::vector<double> t;
  std::vector<double> y;  // states at each t, concatenated
  long steps = 0;
  long rhs_evals = 0;
};

// Largest |a - b| over the trajectories (which must have the same shape).
double max_difference(const Trajectory& a, const Trajectory& b) {
  EXPECT_EQ(a.y.size(), b.y.size());
  double d = 0.0;
  for (std::size_t i = 0; i < a.y.size() && i < b.y.size(); ++i) {
    d = std::fmax(d, std::fabs(a.y[i] - b.y[i]));
  }
  for (std::size_t i = 0; i < a.t.size() && i < b.t.size(); ++i) {
    d = std::fmax(d, std::fabs(a.t[i] - b.t[i]));
  }
  return d;
}

bool bit_identical(const Trajectory& a, const Trajectory& b) {
  if (a.y.size() != b.y.size() || a.t.size() != b.t.size()) return false;
  for (std::size_t i = 0; i < a.y.size(); ++i) {
    if (bits(a.y[i]) != bits(b.y[i])) return false;
  }
  for (std::size_t i = 0; i < a.t.size(); ++i) {
    if (bits(a.t[i]) != bits(b.t[i])) return false;
  }
  return a.steps == b.steps && a.rhs_evals == b.rhs_evals;
}

// Largest |y - exact| over a trajectory.
double max_error(const Trajectory& tr, const DampedOscillators& p) {
  const std::size_t n = p.states();
  std::vector<double> ex(n);
  double e = 0.0;
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    p.exact(tr.t[k], ex.data());
    for (std::size_t i = 0; i < n; ++i) e = std::fmax(e, std::fabs(tr.y[k * n + i] - ex[i]));
  }
  return e;
}

void record(Trajectory& tr, double t, N_Vector y) {
  tr.t.push_back(t);
  const double* d = N_VGetArrayPointer(y);
  tr.y.insert(tr.y.end(), d, d + N_VGetLength(y));
}

// ERKStep, Heun (2nd order), fixed step h, `steps` steps in one-step mode.
Trajectory run_erk_heun(Kind kind, DampedOscillators& p, double h, int steps) {
  Context ctx;
  const auto n = static_cast<sunindextype>(p.states());
  N_Vector y = make_vector(kind, n, ctx);
  p.initial(N_VGetArrayPointer(y));
  void* mem = ERKStepCreate(DampedOscillators::rhs, 0.0, y, ctx);
  EXPECT_NE(mem, nullptr);
  EXPECT_EQ(ERKStepSetUserData(mem, &p), ARK_SUCCESS);
  EXPECT_EQ(ERKStepSetTableNum(mem, ARKODE_HEUN_EULER_2_1_2), ARK_SUCCESS);
  EXPECT_EQ(ERKStepSetFixedStep(mem, h), ARK_SUCCESS);
  EXPECT_EQ(ERKStepSetMaxNumSteps(mem, 10 * steps), ARK_SUCCESS);
  Trajectory tr;
  double t = 0.0;
  for (int k = 0; k < steps; ++k) {
    EXPECT_EQ(ERKStepEvolve(mem, 1e6, y, &t, ARK_ONE_STEP), ARK_SUCCESS);
    record(tr, t, y);
  }
  ERKStepGetNumSteps(mem, &tr.steps);
  ERKStepGetNumRhsEvals(mem, &tr.rhs_evals);
  ERKStepFree(&mem);
  N_VDestroy(y);
  return tr;
}

// ARKStep, explicit Dormand-Prince 5(4), adaptive, output at `outputs` evenly spaced times.
Trajectory run_ark_dormand_prince(Kind kind, DampedOscillators& p, double t_end, int outputs,
                                  double rtol, double atol) {
  Context ctx;
  const auto n = static_cast<sunindextype>(p.states());
  N_Vector y = make_vector(kind, n, ctx);
  p.initial(N_VGetArrayPointer(y));
  void* mem = ARKStepCreate(DampedOscillators::rhs, nullptr, 0.0, y, ctx);
  EXPECT_NE(mem, nullptr);
  EXPECT_EQ(ARKStepSetUserData(mem, &p), ARK_SUCCESS);
  EXPECT_EQ(ARKStepSetTableNum(mem, ARKODE_DIRK_NONE, ARKODE_DORMAND_PRINCE_7_4_5), ARK_SUCCESS);
  EXPECT_EQ(ARKStepSStolerances(mem, rtol, atol), ARK_SUCCESS);
  EXPECT_EQ(ARKStepSetMaxNumSteps(mem, 100000), ARK_SUCCESS);
  Trajectory tr;
  double t = 0.0;
  for (int k = 1; k <= outputs; ++k) {
    const double tout = t_end * k / outputs;
    EXPECT_EQ(ARKStepEvolve(mem, tout, y, &t, ARK_NORMAL), ARK_SUCCESS);
    record(tr, t, y);
  }
  long fe = 0, fi = 0;
  ARKStepGetNumSteps(mem, &tr.steps);
  ARKStepGetNumRhsEvals(mem, &fe, &fi);
  tr.rhs_evals = fe + fi;
  ARKStepFree(&mem);
  N_VDestroy(y);
  return tr;
}

// MRIStep (default 3rd-order MIS coupling), fixed slow step H, inner ARKStep ERK fixed H / m.
Trajectory run_mri(Kind kind, DampedOscillators& p, double big_h, int substeps, int steps) {
  Context ctx;
  const auto n = static_cast<sunindextype>(p.states());
  N_Vector y = make_vector(kind, n, ctx);
  p.initial(N_VGetArrayPointer(y));
  void* inner = ARKStepCreate(DampedOscillators::rhs_fast, nullptr, 0.0, y, ctx);
  EXPECT_NE(inner, nullptr);
  EXPECT_EQ(ARKStepSetUserData(inner, &p), ARK_SUCCESS);
  EXPECT_EQ(ARKStepSetTableNum(inner, ARKODE_DIRK_NONE, ARKODE_ARK324L2SA_ERK_4_2_3), ARK_SUCCESS);
  EXPECT_EQ(ARKStepSetFixedStep(inner, big_h / substeps), ARK_SUCCESS);
  MRIStepInnerStepper stepper = nullptr;
  EXPECT_EQ(ARKStepCreateMRIStepInnerStepper(inner, &stepper), ARK_SUCCESS);
  void* mem = MRIStepCreate(DampedOscillators::rhs_slow, nullptr, 0.0, y, stepper, ctx);
  EXPECT_NE(mem, nullptr);
  EXPECT_EQ(MRIStepSetUserData(mem, &p), ARK_SUCCESS);
  EXPECT_EQ(MRIStepSetFixedStep(mem, big_h), ARK_SUCCESS);
  Trajectory tr;
  double t = 0.0;
  for (int k = 0; k < steps; ++k) {
    EXPECT_EQ(MRIStepEvolve(mem, 1e6, y, &t, ARK_ONE_STEP), ARK_SUCCESS);
    record(tr, t, y);
  }
  long fse = 0, fsi = 0;
  MRIStepGetNumSteps(mem, &tr.steps);
  MRIStepGetNumRhsEvals(mem, &fse, &fsi);
  tr.rhs_evals = fse + fsi;
  MRIStepFree(&mem);
  MRIStepInnerStepper_Free(&stepper);
  ARKStepFree(&inner);
  N_VDestroy(y);
  return tr;
}

enum class CvodeMode { kBdfDense, kBdfSpgmr, kBdfDiag, kAdamsFixedPoint };

// CVODE, BDF + Newton + dense direct solver (difference-quotient Jacobian), or Adams + fixed point.
Trajectory run_cvode(Kind kind, DampedOscillators& p, CvodeMode mode, double t_end, int outputs,
                     double rtol, double atol) {
  Context ctx;
  const auto n = static_cast<sunindextype>(p.states());
  N_Vector y = make_vector(kind, n, ctx);
  p.initial(N_VGetArrayPointer(y));
  void* mem = CVodeCreate(mode == CvodeMode::kAdamsFixedPoint ? CV_ADAMS : CV_BDF, ctx);
  EXPECT_NE(mem, nullptr);
  EXPECT_EQ(CVodeInit(mem, DampedOscillators::rhs, 0.0, y), CV_SUCCESS);
  EXPECT_EQ(CVodeSetUserData(mem, &p), CV_SUCCESS);
  EXPECT_EQ(CVodeSStolerances(mem, rtol, atol), CV_SUCCESS);
  EXPECT_EQ(CVodeSetMaxNumSteps(mem, 100000), CV_SUCCESS);
  SUNMatrix a = nullptr;
  SUNLinearSolver ls = nullptr;
  SUNNonlinearSolver nls = nullptr;
  if (mode == CvodeMode::kBdfDense) {
    a = SUNDenseMatrix(n, n, ctx);
    ls = SUNLinSol_Dense(y, a, ctx);
    EXPECT_NE(ls, nullptr) << "SUNLinSol_Dense refused the vector";
    EXPECT_EQ(CVodeSetLinearSolver(mem, ls, a), CV_SUCCESS);
  } else if (mode == CvodeMode::kBdfSpgmr) {  // matrix-free Newton-Krylov, DQ J v products
    ls = SUNLinSol_SPGMR(y, SUN_PREC_NONE, 0, ctx);
    EXPECT_NE(ls, nullptr);
    EXPECT_EQ(CVodeSetLinearSolver(mem, ls, nullptr), CV_SUCCESS);
  } else if (mode == CvodeMode::kBdfDiag) {  // diagonal DQ Jacobian approximation
    EXPECT_EQ(CVDiag(mem), CV_SUCCESS);
  } else {
    nls = SUNNonlinSol_FixedPoint(y, 0, ctx);
    EXPECT_NE(nls, nullptr);
    EXPECT_EQ(CVodeSetNonlinearSolver(mem, nls), CV_SUCCESS);
  }
  Trajectory tr;
  double t = 0.0;
  for (int k = 1; k <= outputs; ++k) {
    const double tout = t_end * k / outputs;
    EXPECT_EQ(CVode(mem, tout, y, &t, CV_NORMAL), CV_SUCCESS);
    record(tr, t, y);
  }
  CVodeGetNumSteps(mem, &tr.steps);
  CVodeGetNumRhsEvals(mem, &tr.rhs_evals);
  CVodeFree(&mem);
  if (ls != nullptr) SUNLinSolFree(ls);
  if (a != nullptr) SUNMatDestroy(a);
  if (nls != nullptr) SUNNonlinSolFree(nls);
  N_VDestroy(y);
  return tr;
}

// Heun applied to the linear system y' = A y: stages F0 = A y_k, F1 = A (y_k + h F0), and
// y_{k+1} = y_k + h/2 (F0 + F1), i.e. y_{k+1} = (I + hA + (hA)^2 / 2) y_k (its stability
// polynomial, Hairer, Norsett & Wanner, Solving ODEs I, sec. IV.2), so the discrete trajectory is
// known in closed form. `lagged` gives instead what SUNDIALS 6.4 ERKStep computes for this table:
// it wrongly treats Heun-Euler as first-same-as-last (bug fixed in SUNDIALS 6.7.0, "methods with
// c[s-1] = 1 but a[s-1,j] != b[j] were incorrectly treated as FSAL") and takes F0 of step k+1 to
// be F1 of step k. Returns the largest deviation of the trajectory from the chosen recurrence.
double heun_discrete_error(const Trajectory& tr, const DampedOscillators& p, double h,
                           bool lagged) {
  const std::size_t n = p.oscillators();
  double e = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = p.omega_rad_s[i];
    const double a10 = -w * w, a11 = -2.0 * p.zeta * w;  // A = [[0, 1], [a10, a11]]
    double x = p.x0_m[i], v = p.v0_m_s[i];
    double gx = v, gv = a10 * x + a11 * v;  // F0 of the first step
    for (std::size_t k = 0; k < tr.t.size(); ++k) {
      if (!lagged) {
        gx = v;
        gv = a10 * x + a11 * v;
      }
      const double sx = x + h * gx, sv = v + h * gv;   // Euler predictor
      const double fx = sv, fv = a10 * sx + a11 * sv;  // F1
      x += 0.5 * h * (gx + fx);
      v += 0.5 * h * (gv + fv);
      gx = fx;
      gv = fv;
      e = std::fmax(e, std::fabs(tr.y[k * 2 * n + i] - x));
      e = std::fmax(e, std::fabs(tr.y[k * 2 * n + n + i] - v));
    }
  }
  return e;
}

// Round-off allowed against the closed-form recurrences: the integrator groups the sums
// differently; 400 steps on |y| <= 3 accumulate about 400 * 3 * 1.1e-16 = 1.3e-13, so 1e-12
// leaves margin and still fails for any wrong vector operation (O(h^2) = 1e-4 differences).
constexpr double kRecurrenceTol = 1e-12;

TEST(FastNVectorIntegrators, ErkHeunFixedStepSameAsSerialAndConverges) {
  // 300 oscillators (600 states, more than one 512 block), w in [1, 3] rad/s.
  auto p = DampedOscillators::make(300, 1.0, 3.0, 0.05);
  const double t_end = 2.0;
  const double h = 0.01;
  const int steps = static_cast<int>(std::lround(t_end / h));
  const Trajectory fast = run_erk_heun(Kind::kFast, p, h, steps);
  const Trajectory serial = run_erk_heun(Kind::kSerial, p, h, steps);
  const Trajectory fused = run_erk_heun(Kind::kSerialFused, p, h, steps);
  EXPECT_TRUE(bit_identical(fast, fused));
  EXPECT_TRUE(bit_identical(fast, serial));
  EXPECT_EQ(fast.steps, steps);
  // At fixed step the only sum ARKODE takes is its "too much accuracy" WRMS check, so blocked
  // sums leave the trajectory unchanged.
  EXPECT_TRUE(bit_identical(run_erk_heun(Kind::kFastBlocked, p, h, steps), serial));

  // SUNDIALS 6.4 computes the lagged recurrence (one f evaluation per step); a fixed SUNDIALS
  // would compute true Heun. Either closed form must hold to round-off.
  const double true_heun = heun_discrete_error(fast, p, h, false);
  const double lagged = heun_discrete_error(fast, p, h, true);
  EXPECT_LT(std::fmin(true_heun, lagged), kRecurrenceTol) << true_heun << " " << lagged;
  // Against the ODE's exact solution: second order, so halving h divides the error by 4 (within
  // 5 %: the next term is O(w h) = 3 % here).
  const double err_h = max_error(fast, p);
  const Trajectory half = run_erk_heun(Kind::kFast, p, h / 2, 2 * steps);
  const double err_h2 = max_error(half, p);
  EXPECT_NEAR(err_h / err_h2, 4.0, 0.2) << err_h << " " << err_h2;
  std::printf(
      "ERKStep Heun h=%g: |y - true Heun| %.3g, |y - FSAL-lagged Heun| %.3g, |y - exact| %.4g, "
      "ratio %.4f, f evals %ld for %d steps\n",
      h, true_heun, lagged, err_h, err_h / err_h2, fast.rhs_evals, steps);
}

// ARKStep in explicit mode with the same table computes true Heun (two f evaluations per step).
Trajectory run_ark_heun(Kind kind, DampedOscillators& p, double h, int steps) {
  Context ctx;
  const auto n = static_cast<sunindextype>(p.states());
  N_Vector y = make_vector(kind, n, ctx);
  p.initial(N_VGetArrayPointer(y));
  void* mem = ARKStepCreate(DampedOscillators::rhs, nullptr, 0.0, y, ctx);
  EXPECT_NE(mem, nullptr);
  EXPECT_EQ(ARKStepSetUserData(mem, &p), ARK_SUCCESS);
  EXPECT_EQ(ARKStepSetTableNum(mem, ARKODE_DIRK_NONE, ARKODE_HEUN_EULER_2_1_2), ARK_SUCCESS);
  EXPECT_EQ(ARKStepSetFixedStep(mem, h), ARK_SUCCESS);
  EXPECT_EQ(ARKStepSetMaxNumSteps(mem, 10 * steps), ARK_SUCCESS);
  Trajectory tr;
  double t = 0.0;
  for (int k = 0; k < steps; ++k) {
    EXPECT_EQ(ARKStepEvolve(mem, 1e6, y, &t, ARK_ONE_STEP), ARK_SUCCESS);
    record(tr, t, y);
  }
  long fe = 0, fi = 0;
  ARKStepGetNumSteps(mem, &tr.steps);
  ARKStepGetNumRhsEvals(mem, &fe, &fi);
  tr.rhs_evals = fe + fi;
  ARKStepFree(&mem);
  N_VDestroy(y);
  return tr;
}

TEST(FastNVectorIntegrators, ArkExplicitHeunFixedStepSameAsSerialAndExact) {
  auto p = DampedOscillators::make(300, 1.0, 3.0, 0.05);
  const double t_end = 2.0;
  const double h = 0.01;
  const int steps = static_cast<int>(std::lround(t_end / h));
  const Trajectory fast = run_ark_heun(Kind::kFast, p, h, steps);
  const Trajectory fused = run_ark_heun(Kind::kSerialFused, p, h, steps);
  const Trajectory serial = run_ark_heun(Kind::kSerial, p, h, steps);
  EXPECT_TRUE(bit_identical(fast, fused));
  EXPECT_TRUE(bit_identical(fast, serial));
  const double true_heun = heun_discrete_error(fast, p, h, false);
  EXPECT_LT(true_heun, kRecurrenceTol);
  const double err_h = max_error(fast, p);
  const Trajectory half = run_ark_heun(Kind::kFast, p, h / 2, 2 * steps);
  EXPECT_LT(heun_discrete_error(half, p, h / 2, false), kRecurrenceTol);
  const double err_h2 = max_error(half, p);
  EXPECT_NEAR(err_h / err_h2, 4.0, 0.2) << err_h << " " << err_h2;
  std::printf("ARKStep Heun h=%g: |y - true Heun| %.3g, |y - exact| %.4g, ratio %.4f\n", h,
              true_heun, err_h, err_h / err_h2);
}

TEST(FastNVectorIntegrators, WrappedStateBufferIsIntegratedInPlace) {
  // The way the system builder may use it: the output vector views icesim's own state buffer,
  // so after each step the buffer holds the solution (SUNDIALS writes yout into it).
  auto p = DampedOscillators::make(300, 1.0, 3.0, 0.05);
  const auto n = static_cast<sunindextype>(p.states());
  const double h = 0.01;
  const int steps = 50;
  const Trajectory reference = run_ark_heun(Kind::kSerial, p, h, steps);
  Context ctx;
  std::vector<double> state(p.states());
  p.initial(state.data());
  FastNVector y = FastNVector::wrap(state.data(), n, ctx);
  void* mem = ARKStepCreate(DampedOscillators::rhs, nullptr, 0.0, y, ctx);
  ASSERT_NE(mem, nullptr);
  ASSERT_EQ(ARKStepSetUserData(mem, &p), ARK_SUCCESS);
  ASSERT_EQ(ARKStepSetTableNum(mem, ARKODE_DIRK_NONE, ARKODE_HEUN_EULER_2_1_2), ARK_SUCCESS);
  ASSERT_EQ(ARKStepSetFixedStep(mem, h), ARK_SUCCESS);
  double t = 0.0;
  for (int k = 0; k < steps; ++k) ASSERT_EQ(ARKStepEvolve(mem, 1e6, y, &t, ARK_ONE_STEP), 0);
  ARKStepFree(&mem);
  EXPECT_EQ(y.data(), state.data());
  const double* last = reference.y.data() + (steps - 1) * p.states();
  for (std::size_t i = 0; i < p.states(); ++i) ASSERT_EQ(bits(state[i]), bits(last[i])) << i;
  // Vector arrays built by SUNDIALS from a fast template are fast vectors owning their data.
  N_Vector* arr = N_VCloneVectorArray(3, y);
  ASSERT_NE(arr, nullptr);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(is_fast_nvector(arr[i]));
    EXPECT_NE(N_VGetArrayPointer(arr[i]), state.data());
  }
  N_VDestroyVectorArray(arr, 3);
}

TEST(FastNVectorIntegrators, ArkDormandPrinceAdaptiveSameAsSerialAndAccurate) {
  auto p = DampedOscillators::make(300, 1.0, 3.0, 0.05);
  const double rtol = 1e-9, atol = 1e-12;
  const Trajectory fast = run_ark_dormand_prince(Kind::kFast, p, 5.0, 10, rtol, atol);
  const Trajectory fused = run_ark_dormand_prince(Kind::kSerialFused, p, 5.0, 10, rtol, atol);
  const Trajectory serial = run_ark_dormand_prince(Kind::kSerial, p, 5.0, 10, rtol, atol);
  EXPECT_TRUE(bit_identical(fast, fused));
  // With fused ops disabled, the serial vector computes two-term combinations through
  // SUNDIALS's generic fallback, which rounds c (x - y) differently; the difference must stay
  // at round-off (here 1e-12, 1e4 unit round-offs on values of order 1).
  EXPECT_LT(max_difference(fast, serial), 1e-12);
  // Global error of a tolerance-controlled run: of order rtol * |y| for this damped, non-stiff
  // problem over 5 s (about 2.4 periods of the fastest oscillator; measured 0.12 rtol). 10 rtol
  // allows for error accumulation over the ~500 steps while failing on any real defect.
  EXPECT_LT(max_error(fast, p), 10 * rtol);
  EXPECT_GT(fast.steps, 10);
  // Blocked sums change the error norms in the last bits; ARKODE's step controller amplifies
  // that into a different (equally valid) step sequence (measured: the step sizes first differ
  // by 1 ulp at step 124, and the run takes 499 instead of 532 steps). Both runs are
  // tolerance-controlled solutions, so both must meet the accuracy bound and differ by less
  // than rtol.
  const Trajectory blocked = run_ark_dormand_prince(Kind::kFastBlocked, p, 5.0, 10, rtol, atol);
  EXPECT_LT(max_error(blocked, p), 10 * rtol);
  EXPECT_LT(max_difference(fast, blocked), rtol);
  std::printf("ARKStep DP5(4) blocked sums: |blocked - serial-order| %.3g\n",
              max_difference(fast, blocked));
  std::printf("ARKStep DP5(4): %ld steps, |y - exact| %.3g, |fast - serial(unfused)| %.3g\n",
              fast.steps, max_error(fast, p), max_difference(fast, serial));
}

TEST(FastNVectorIntegrators, MriStepSameAsSerialAndConverges) {
  auto p = DampedOscillators::make(300, 1.0, 3.0, 0.05);
  const double big_h = 0.02;
  const int steps = 100;
  const Trajectory fast = run_mri(Kind::kFast, p, big_h, 10, steps);
  const Trajectory fused = run_mri(Kind::kSerialFused, p, big_h, 10, steps);
  EXPECT_TRUE(bit_identical(fast, fused));
  // 3rd-order slow coupling on the damping term, 3rd-order inner method with step H/10: the
  // error is dominated by (2 zeta w H)^3 ~ 2e-7 per unit time; 1e-5 over 2 s is a loose bound
  // that still fails for a wrong vector operation (errors then are O(1)).
  EXPECT_LT(max_error(fast, p), 1e-5);
  std::printf("MRIStep: |y - exact| %.3g\n", max_error(fast, p));
}

TEST(FastNVectorIntegrators, DenseLinearSolverRefusesCustomIdAcceptsSerialId) {
  // SUNDIALS 6.4's SUNLinSol_Dense checks N_VGetVectorID for SERIAL/OPENMP/PTHREADS, so a vector
  // reporting CUSTOM is refused (having getarraypointer is not enough). If this first expectation
  // ever fails, a newer SUNDIALS has relaxed the check.
  Context ctx;
  SUNMatrix a = SUNDenseMatrix(4, 4, ctx);
  N_Vector custom = make_fast_nvector(4, ctx);
  N_Vector serial_id = make_fast_nvector(4, ctx, {.id = FastNVectorId::kSerial});
  EXPECT_EQ(N_VGetVectorID(serial_id), SUNDIALS_NVEC_SERIAL);
  N_Vector clone = N_VClone(serial_id);
  EXPECT_EQ(N_VGetVectorID(clone), SUNDIALS_NVEC_SERIAL);
  EXPECT_TRUE(is_fast_nvector(clone));
  EXPECT_EQ(NV_DATA_S(clone), fast_nvector_data(clone));  // layout-compatible content
  EXPECT_EQ(NV_LENGTH_S(clone), 4);
  SUNLinearSolver refused = SUNLinSol_Dense(custom, a, ctx);
  EXPECT_EQ(refused, nullptr);
  SUNLinearSolver accepted = SUNLinSol_Dense(serial_id, a, ctx);
  EXPECT_NE(accepted, nullptr);
  if (refused != nullptr) SUNLinSolFree(refused);
  if (accepted != nullptr) SUNLinSolFree(accepted);
  N_VDestroy(clone);
  N_VDestroy(serial_id);
  N_VDestroy(custom);
  SUNMatDestroy(a);
}

TEST(FastNVectorIntegrators, CvodeBdfDenseSameAsSerialAndAccurate) {
  auto p = DampedOscillators::make(4, 1.0, 3.0, 0.05);
  const double rtol = 1e-8, atol = 1e-10;
  const auto run = [&](Kind k) {
    return run_cvode(k, p, CvodeMode::kBdfDense, 5.0, 10, rtol, atol);
  };
  const Trajectory fast = run(Kind::kFastSerialId);
  const Trajectory fused = run(Kind::kSerialFused);
  const Trajectory serial = run(Kind::kSerial);
  EXPECT_TRUE(bit_identical(fast, fused));
  EXPECT_LT(max_difference(fast, serial), 1e-12);
  // BDF (variable order up to 5) with rtol 1e-8 on this damped non-stiff problem: the global
  // error stays within a few hundred rtol; 1000 rtol is loose but O(1) errors fail.
  EXPECT_LT(max_error(fast, p), 1000 * rtol);
  std::printf("CVODE BDF dense: %ld steps, |y - exact| %.3g\n", fast.steps, max_error(fast, p));
}

TEST(FastNVectorIntegrators, CvodeBdfKrylovAndDiagSameAsSerialAndAccurate) {
  auto p = DampedOscillators::make(300, 1.0, 3.0, 0.05);
  const double rtol = 1e-8, atol = 1e-10;
  for (CvodeMode mode : {CvodeMode::kBdfSpgmr, CvodeMode::kBdfDiag}) {
    const auto run = [&](Kind k) { return run_cvode(k, p, mode, 5.0, 10, rtol, atol); };
    const Trajectory fast = run(Kind::kFast);
    const Trajectory fused = run(Kind::kSerialFused);
    const Trajectory serial = run(Kind::kSerial);
    EXPECT_TRUE(bit_identical(fast, fused));
    EXPECT_LT(max_difference(fast, serial), 1e-12);
    // Looser than the dense case (measured: SPGMR ~200 rtol, diagonal ~2500 rtol, from the
    // poorer Newton convergence), still far below the O(1) error of a wrong operation.
    EXPECT_LT(max_error(fast, p), 1e4 * rtol);
    std::printf("CVODE BDF %s: %ld steps, |y - exact| %.3g\n",
                mode == CvodeMode::kBdfSpgmr ? "SPGMR" : "diag", fast.steps, max_error(fast, p));
  }
}

TEST(FastNVectorIntegrators, CvodeAdamsFixedPointSameAsSerialAndAccurate) {
  auto p = DampedOscillators::make(4, 1.0, 3.0, 0.05);
  const double rtol = 1e-8, atol = 1e-10;
  const Trajectory fast =
      run_cvode(Kind::kFast, p, CvodeMode::kAdamsFixedPoint, 5.0, 10, rtol, atol);
  const Trajectory fused =
      run_cvode(Kind::kSerialFused, p, CvodeMode::kAdamsFixedPoint, 5.0, 10, rtol, atol);
  EXPECT_TRUE(bit_identical(fast, fused));
  EXPECT_LT(max_error(fast, p), 1000 * rtol);
}

}  // namespace
}  // namespace icesim::core
