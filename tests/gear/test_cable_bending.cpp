// Bending stiffness of the cable (gear/cable_bending.hpp): the small-deflection beam equation,
// the forces against the energy's gradient, the first pinned-pinned Euler-Bernoulli mode, the
// bending stable step, the winch's node removal, EI = 0 against main, and bad input.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "core/errors.hpp"
#include "core/simulation.hpp"
#include "gear/cable_bending.hpp"
#include "gear/cable_block.hpp"
#include "gear/register_gear_blocks.hpp"
#include "tests/gear/cable_golden_config.hpp"
#include "tests/gear/cable_test_util.hpp"

namespace icesim::gear {
namespace {

constexpr double kPi = 3.14159265358979323846;

double unit(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

// Largest |F_y / l + EI w''''| / (EI (pi/L)^4 A) over the nodes of a pinned-pinned line of n
// segments bent to w = A sin(pi x / L); also the same against the discrete operator's exact
// eigenvalue (EI / l^4)(2 sin(pi l / 2L))^4.
struct BeamError {
  double continuum = 0.0, discrete = 0.0;
};
BeamError beam_error(int n) {
  const double length = 10.0, ei = 250.0, a = 1e-4 * length, l = length / n;
  const auto nn = static_cast<std::size_t>(n) + 1;
  std::vector<double> x(nn), y(nn), z(nn, 0.0), k(nn, 0.0), fx(nn, 0.0), fy(nn, 0.0), fz(nn, 0.0);
  for (std::size_t i = 0; i < nn; ++i) {
    x[i] = static_cast<double>(i) * l;
    y[i] = a * std::sin(kPi * x[i] / length);
  }
  for (std::size_t i = 1; i + 1 < nn; ++i) k[i] = bending_node_stiffness(l, l, ei, ei);
  add_bending_forces(x, y, z, k, fx, fy, fz);
  const double kw = kPi / length;
  const double scale = ei * std::pow(kw, 4) * a;
  const double eig = ei * std::pow(2.0 * std::sin(0.5 * kw * l) / l, 4);
  BeamError e;
  for (std::size_t i = 1; i + 1 < nn; ++i) {
    const double s = std::sin(kw * x[i]);
    // The bending load is -EI w'''' per unit length (restoring).
    e.continuum = std::fmax(e.continuum, std::abs(fy[i] / l + scale * s) / scale);
    e.discrete = std::fmax(e.discrete, std::abs(fy[i] / l + eig * a * s) / scale);
  }
  return e;
}

TEST(CableBending, SmallDeflectionMatchesEulerBernoulliWithSecondOrderConvergence) {
  // The stencil (EI / l^4)(1, -4, 6, -4, 1) applied to a sine gives (2 sin(q l / 2) / l)^4 times
  // it, q = pi / L: relative to EI q^4 the error is 1 - (sin(q l/2) / (q l/2))^4 ~ (q l)^2 / 6,
  // 1.6 % at n = 10 and 0.41 % at n = 20. Pinned ends (no spring at nodes 0, n) are exact for
  // the sine (w'' = 0 there). The geometric nonlinearity is O((q A)^2) ~ 1e-7 at A = 1e-4 L.
  const BeamError e10 = beam_error(10), e20 = beam_error(20);
  const double q10 = kPi / 10.0, q20 = kPi / 20.0;
  std::printf("bending vs EI w'''': n 10 %.3e (bound %.3e), n 20 %.3e, ratio %.3f; discrete %.1e\n",
              e10.continuum, q10 * q10 / 6, e20.continuum, e10.continuum / e20.continuum,
              std::fmax(e10.discrete, e20.discrete));
  EXPECT_LT(e10.continuum, 1.05 * q10 * q10 / 6);  // leading term plus 5 % for higher orders
  EXPECT_LT(e20.continuum, 1.05 * q20 * q20 / 6);
  EXPECT_NEAR(e10.continuum / e20.continuum, 4.0, 0.1);  // second order: (20/10)^2
  EXPECT_LT(e10.discrete, 1e-6);                         // only the O((q A)^2) nonlinearity remains
  EXPECT_LT(e20.discrete, 1e-6);
}

TEST(CableBending, ForcesAreMinusTheEnergyGradientAndBalance) {
  // A random bent 3-D line, random springs: central differences with h = 1e-6 m have truncation
  // O(h^2 E''') ~ 1e-12 and round-off O(eps E / h) ~ 1e-9 of the forces (E ~ 10 J, |a| ~ 1 m);
  // the bound 1e-6 of the largest force leaves room for both.
  std::mt19937_64 g(7);
  const std::size_t n = 9;
  std::vector<double> x(n), y(n), z(n), k(n, 0.0), fx(n, 0.0), fy(n, 0.0), fz(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = static_cast<double>(i) + 0.6 * (unit(g) - 0.5);
    y[i] = 0.8 * (unit(g) - 0.5);
    z[i] = 0.8 * (unit(g) - 0.5);
  }
  for (std::size_t i = 1; i + 1 < n; ++i) k[i] = 5.0 + 20.0 * unit(g);
  k[4] = 0.0;  // a hinge
  add_bending_forces(x, y, z, k, fx, fy, fz);
  auto energy = [&] {
    std::vector<double> gx(n, 0.0), gy(n, 0.0), gz(n, 0.0);
    return add_bending_forces(x, y, z, k, gx, gy, gz);
  };
  double fmax = 0.0, err = 0.0, sx = 0.0, sy = 0.0, sz = 0.0, mx = 0.0, my = 0.0, mz = 0.0;
  const double h = 1e-6;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double>* c[3] = {&x, &y, &z};
    const double f[3] = {fx[i], fy[i], fz[i]};
    for (int a = 0; a < 3; ++a) {
      double& v = (*c[a])[i];
      const double v0 = v;
      v = v0 + h;
      const double ep = energy();
      v = v0 - h;
      const double em = energy();
      v = v0;
      err = std::fmax(err, std::abs(f[a] + (ep - em) / (2 * h)));
      fmax = std::fmax(fmax, std::abs(f[a]));
    }
    sx += fx[i], sy += fy[i], sz += fz[i];
    mx += y[i] * fz[i] - z[i] * fy[i];
    my += z[i] * fx[i] - x[i] * fz[i];
    mz += x[i] * fy[i] - y[i] * fx[i];
  }
  std::printf("bending gradient: max |F + dE/dx| %.2e of max |F| %.3f N\n", err, fmax);
  ASSERT_GT(fmax, 1.0);
  EXPECT_LT(err, 1e-6 * fmax);
  // Translation and rotation invariance of E: no net force, no net moment (round-off only).
  EXPECT_LT(std::abs(sx) + std::abs(sy) + std::abs(sz), 1e-12 * fmax * n);
  EXPECT_LT(std::abs(mx) + std::abs(my) + std::abs(mz), 1e-11 * fmax * n);
}

TEST(CableBending, NodeStiffnessIsTheSeriesOfTheHalfSegments) {
  EXPECT_DOUBLE_EQ(bending_node_stiffness(2.0, 2.0, 50.0, 50.0), 25.0);  // EI / l
  EXPECT_DOUBLE_EQ(bending_node_stiffness(1.0, 3.0, 50.0, 50.0), 25.0);  // EI / lbar
  EXPECT_DOUBLE_EQ(bending_node_stiffness(1.0, 1.0, 0.0, 50.0), 0.0);    // a hinge
  // theta = M (la / (2 EIa) + lb / (2 EIb)) = M (0.5 / 10 + 1 / 40): k = 1 / 0.075.
  EXPECT_NEAR(bending_node_stiffness(1.0, 2.0, 10.0, 40.0), 1.0 / 0.075, 1e-12);
}

// prestrain: the ends are length (1 + prestrain) apart.
CableParams pinned_beam(int segments, double length, double mu, double ei, double ea,
                        double prestrain = 0.0) {
  CableSection s;
  s.segments = segments;
  s.segment_length_m = length / segments;
  s.mass_per_length_kg_m = mu;
  s.axial_stiffness_n = ea;
  s.bending_stiffness_n_m2 = ei;
  CableParams p;
  p.sections = {s};
  p.top_position_m = {0, 0, 0};
  p.bottom_end = EndKind::kFixed;
  p.bottom_position_m = {length * (1.0 + prestrain), 0, 0};
  p.gravity_m_s2 = 1e-9;  // must be positive: static sag 5 q L^4 / (384 EI) ~ 1e-12 m
  return p;
}

struct BeamCase {
  std::string method;
  double step_s, periods;
  int segments;
  double ei, prestrain, amplitude_m;
  bool stage_solver;  // expected CableBlock::provides_implicit_solver()
};

// A pinned-pinned line of L = 10 m, mu = 1 kg/m, EA = 1e5 N, in vacuum, released from
// w = A sin(pi x / L). Tensioned Euler-Bernoulli beam, EI w'''' - T w'' + mu w_tt = 0: the sine
// is its first mode with omega_1^2 = (EI q^4 + T q^2) / mu, q = pi / L, T = EA prestrain; the
// lumped line's is (EI s^4 + T s^2) / mu with s = 2 sin(q l / 2) / l (the stencils
// (1, -4, 6, -4, 1) / l^4 and (-1, 2, -1) / l^2 on the sine), 0.21 % lower in omega at 20
// segments. The frequency comes from the mid node's first two zero crossings (interpolated).
void check_pinned_beam(const BeamCase& c) {
  const double length = 10.0, mu = 1.0, ea = 1.0e5;
  const int segs = c.segments;
  core::System sys;
  const auto& cable = static_cast<const CableBlock&>(sys.add(std::make_unique<CableBlock>(
      "beam", pinned_beam(segs, length, mu, c.ei, ea, c.prestrain), nullptr)));
  sys.finalize();
  EXPECT_EQ(cable.provides_implicit_solver(), c.stage_solver);
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  for (int i = 1; i < segs; ++i)
    x[CableBlock::position_index(static_cast<std::size_t>(i), 1)] =
        c.amplitude_m * std::sin(kPi * i / segs);
  const double q = kPi / length, l = length / segs, tension = ea * c.prestrain;
  const double sd = 2.0 * std::sin(0.5 * q * l) / l;
  const double omega_eb = std::sqrt((c.ei * std::pow(q, 4) + tension * q * q) / mu);
  const double omega_d = std::sqrt((c.ei * std::pow(sd, 4) + tension * sd * sd) / mu);
  const double period = 2 * kPi / omega_eb;
  const bool imex = c.method.rfind("imex", 0) == 0;
  std::string reason;
  const double limit = sys.stable_step_limit(&reason, imex);
  const double dt = std::fmin(c.step_s, 0.5 * limit);
  const std::size_t mid = CableBlock::position_index(static_cast<std::size_t>(segs / 2), 1);
  sys.evaluate_outputs(0.0, x);
  const double e0 = testing::output(sys, 0, "mechanical_energy")[0];
  if (c.prestrain == 0.0) {  // bending energy of the sine: EI / 2 int w''^2 = EI q^4 A^2 L / 4
    EXPECT_NEAR(e0, c.ei * std::pow(q, 4) * c.amplitude_m * c.amplitude_m * length / 4, 0.01 * e0);
  }
  double prev_y = x[mid], prev_t = 0.0, e_dev = 0.0, e_ref = e0;
  std::vector<double> crossings;
  testing::run_fixed(sys, x, c.method, dt, c.periods * period, [&](double t) {
    const double yv = x[mid];
    if ((prev_y > 0) != (yv > 0))
      crossings.push_back(prev_t + (t - prev_t) * prev_y / (prev_y - yv));
    prev_y = yv;
    prev_t = t;
    e_dev = std::fmax(e_dev, std::abs(testing::output(sys, 0, "mechanical_energy")[0] - e0));
  });
  // The oscillating part of the energy: with a prestrain the static strain energy dominates.
  if (c.prestrain > 0.0) e_ref = 0.25 * mu * length * std::pow(omega_d * c.amplitude_m, 2);
  ASSERT_GE(crossings.size(), 2u);
  const double omega = kPi / (crossings[1] - crossings[0]);  // half a period between crossings
  std::printf(
      "pinned beam, %s, EI %g, T %g N: omega %.5f rad/s, Euler-Bernoulli %.5f (%.3f %%), lumped "
      "%.5f (%.3f %%); energy deviation %.2e of %.3e J over %.1f periods; dt %.5f s (%s)\n",
      c.method.c_str(), c.ei, tension, omega, omega_eb, 100 * (omega / omega_eb - 1), omega_d,
      100 * (omega / omega_d - 1), e_dev / e_ref, e_ref, c.periods, dt, reason.c_str());
  EXPECT_NEAR(omega, omega_eb, 0.02 * omega_eb);  // the brief's 2 %
  // 1e-3: the tension of the stretch, EA (q A / 2)^2 (2.5e-3 N at A = 1 mm), raises omega by
  // T L^2 / (2 pi^2 EI) = 1.3e-4 at EI 100; the methods' phase errors at omega dt <= 5e-2 are
  // below 1e-4; the crossings are interpolated linearly (1e-6).
  EXPECT_NEAR(omega, omega_d, 1e-3 * omega_d);
  // Energy (kinetic + strain + bending) is conserved by the model; the methods lose their
  // truncation error and (IMEX) the damped axial modes' share.
  EXPECT_LT(e_dev, 1e-3 * e_ref);
}

TEST(CableBending, PinnedPinnedBeamOscillatesAtTheEulerBernoulliFrequency) {
  // rk4 (bending explicit, within 2 / omega_max), no prestrain: EI / (EA / q^2) = 1e-4 keeps
  // the line inextensible.
  check_pinned_beam({"rk4", 1e-3, 1.3, 20, 100.0, 0.0, 1e-3, false});
}

TEST(CableBending, PinnedPinnedBeamWithImexAndStiffBending) {
  // omega_max 160 rad/s > 2 / 0.2 s: bending through the difference-quotient band solver, at
  // omega_max dt = 8. With bending explicit under the IMEX split instead, the highest modes
  // (zig-zags out of the plane, from round-off) grew from 4 periods on even at 0.3 x 2 /
  // omega_max, so this runs 6 periods. A prestrain of 1e-6 (T = 0.1 N, +0.5 % in omega) keeps
  // every segment taut: at zero tension segments turning slack and taut make Newton fail.
  check_pinned_beam({"imex_ark324", 0.05, 6.0, 20, 100.0, 1e-6, 1e-3, false});
}

TEST(CableBending, PinnedPinnedBeamWithImexAndSoftBending) {
  // 10 segments of 1 m, EI 1: omega_max = 4 rad/s <= 2 / 0.2 s, so the cable's stage solver
  // with bending left out of its Jacobian (modified Newton). T = 1e-3 N (prestrain 1e-8, 1 % of
  // the bending stiffness' share at q), A = 0.1 mm so that the stretch (2.5e-10) stays below it.
  check_pinned_beam({"imex_ark324", 0.05, 1.3, 10, 1.0, 1e-8, 1e-4, true});
}

TEST(CableBending, StableStepReportsTheBendingLimitWhenItIsSmaller) {
  // omega_max = (4 / l^2) sqrt(EI / mu) at the interior nodes (two springs from either end):
  // l = 0.5 m, EI = 1e4 N m^2, mu = 1: 1600 rad/s, above the axial sqrt(4 (EA / l) / (mu l)) =
  // 1265 rad/s at EA = 1e5 (gear/cable_stable_step.hpp).
  core::System sys;
  auto& cable = static_cast<CableBlock&>(sys.add(
      std::make_unique<CableBlock>("b", pinned_beam(20, 10.0, 1.0, 1.0e4, 1.0e5), nullptr)));
  sys.finalize();
  const double omega = 4.0 / 0.25 * std::sqrt(1.0e4);
  EXPECT_NEAR(cable.stable_step_limit(), 2.0 / omega, 1e-12);
  EXPECT_NE(cable.stable_step_reason().find("bending"), std::string::npos)
      << cable.stable_step_reason();
  // Bending is in the implicit part of the IMEX split: it does not limit the explicit part.
  EXPECT_NEAR(cable.explicit_part_step_limit(), 2.0 * CableBlock::kTrackTime_s, 1e-12);
  EXPECT_EQ(cable.explicit_part_step_reason().find("bending"), std::string::npos);
  // A soft EI leaves the axial limit in charge.
  CableBlock soft("s", pinned_beam(20, 10.0, 1.0, 1.0, 1.0e5), nullptr);
  EXPECT_NE(soft.stable_step_reason().find("axial"), std::string::npos);
  EXPECT_NEAR(soft.stable_step_limit(), 2.0 / std::sqrt(4.0 * 1.0e5 / 0.5 / 0.5), 1e-12);
}

TEST(CableBending, ImexSplitPutsBendingInTheImplicitPart) {
  // The explicit part (derivatives minus implicit part) of a bent line is that of the same line
  // without EI (to round-off of the bending forces, 1e-12 of the largest acceleration), and for
  // this stiff bending the framework's band solver replaces the cable's block-tridiagonal one.
  CableParams p = pinned_beam(8, 4.0, 1.0, 50.0, 1.0e5);
  CableParams q = p;
  q.sections[0].bending_stiffness_n_m2 = 0.0;
  core::System a, b;
  const auto& ca =
      static_cast<const CableBlock&>(a.add(std::make_unique<CableBlock>("a", p, nullptr)));
  const auto& cb =
      static_cast<const CableBlock&>(b.add(std::make_unique<CableBlock>("b", q, nullptr)));
  a.finalize();
  b.finalize();
  EXPECT_FALSE(ca.provides_implicit_solver());
  EXPECT_TRUE(cb.provides_implicit_solver());
  EXPECT_EQ(ca.implicit_bandwidth(), 3 * CableBlock::kStride);  // nodes i-2..i+2
  std::vector<double> x(a.state_size());
  a.initial_state(x);
  for (std::size_t i = 1; i < 8; ++i) x[CableBlock::position_index(i, 2)] = 0.05 * std::sin(i);
  std::vector<double> fa(x.size()), fb(x.size()), ia(x.size()), ib(x.size());
  a.evaluate(0.0, 0.0, 0.0, x, fa);
  b.evaluate(0.0, 0.0, 0.0, x, fb);
  a.evaluate_implicit(0.0, x, ia);
  b.evaluate_implicit(0.0, x, ib);
  double diff = 0.0, bend = 0.0, amax = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    diff = std::fmax(diff, std::abs((fa[k] - ia[k]) - (fb[k] - ib[k])));
    bend = std::fmax(bend, std::abs(ia[k] - ib[k]));
    amax = std::fmax(amax, std::abs(fa[k]));
  }
  EXPECT_GT(bend, 1e-3 * amax);  // the bending is there
  EXPECT_LT(diff, 1e-12 * amax);
}
TEST(CableBending, SoftBendingKeepsTheStageSolver) {
  // omega_max = 16 sqrt(EI / mu) at l = 0.5 m: EI 0.3 gives 8.8 rad/s <= 2 / 0.2 s (the explicit
  // part's limit), EI 0.5 gives 11.3 rad/s.
  const CableBlock soft("s", pinned_beam(8, 4.0, 1.0, 0.3, 1.0e5), nullptr);
  const CableBlock stiff("t", pinned_beam(8, 4.0, 1.0, 0.5, 1.0e5), nullptr);
  EXPECT_TRUE(soft.provides_implicit_solver());
  EXPECT_EQ(soft.implicit_bandwidth(), CableBlock::kStride + 6);
  EXPECT_FALSE(stiff.provides_implicit_solver());
  EXPECT_EQ(stiff.implicit_bandwidth(), 3 * CableBlock::kStride);
}

// Haul in (speed > 0) or pay out (speed < 0) a bent two-section line (rope EI 5, pot EI 80)
// for 3.2 s, through node removals or insertions, then rebuild a fresh line with the remaining
// segments (the top one at the winch's current length) and the same node states: the node
// accelerations must agree to round-off (1e-12 relative), so the springs, their lengths and the
// harmonic joint follow the removed or inserted nodes.
void check_winch_with_bending(double speed_m_s) {
  CableSection rope;
  rope.segments = 8;
  rope.segment_length_m = 1.0;
  rope.mass_per_length_kg_m = 1.0;
  rope.axial_stiffness_n = 1.0e5;
  rope.bending_stiffness_n_m2 = 5.0;
  CableSection pot = rope;
  pot.segments = 3;
  pot.segment_length_m = 0.5;
  pot.mass_per_length_kg_m = 10.0;
  pot.bending_stiffness_n_m2 = 80.0;
  CableParams p;
  p.sections = {rope, pot};
  p.top_position_m = {0, 0, 0};
  p.bottom_position_m = {0, 0, -9.5};
  p.winch.enabled = true;
  p.winch.speed_m_s = speed_m_s;
  core::System sys;
  sys.add(std::make_unique<CableBlock>("line", p, nullptr));
  sys.finalize();
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  for (std::size_t i = 1; i <= 11; ++i)
    x[CableBlock::position_index(i, 0)] = 0.3 * std::sin(0.5 * static_cast<double>(i));
  const double dt = 0.5 * sys.stable_step_limit(nullptr, false);
  double t_end = 0.0;
  testing::run_rk4(sys, x, dt, 3.2, [&](double t) { t_end = t; });
  const auto& line = static_cast<const CableBlock&>(sys.block(0));
  const std::size_t n = line.node_count();
  const int changed = static_cast<int>(n) - 12;  // nodes inserted (> 0) or removed (< 0)
  ASSERT_GE(std::abs(changed), 2);               // about one per metre
  ASSERT_LE(std::abs(changed), 6);
  const double top_len = x[0];
  CableSection top = rope;
  top.segments = 1;
  top.segment_length_m = top_len;
  CableSection rest = rope;
  rest.segments = 8 + changed - 1;
  CableParams f = p;
  f.winch = WinchParams{};
  f.sections = {top, rest, pot};
  core::System fresh;
  fresh.add(std::make_unique<CableBlock>("fresh", f, nullptr));
  fresh.finalize();
  ASSERT_EQ(fresh.state_size(), x.size());
  std::vector<double> d1(x.size()), d2(x.size());
  sys.evaluate(t_end, t_end, 0.0, x, d1);
  fresh.evaluate(t_end, t_end, 0.0, x, d2);
  double err = 0.0, amax = 0.0;
  for (std::size_t i = 1; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const std::size_t j = CableBlock::velocity_index(i, k);
      err = std::fmax(err, std::abs(d1[j] - d2[j]));
      amax = std::fmax(amax, std::abs(d1[j]));
    }
  std::printf(
      "winch with bending, speed %g m/s: %zu nodes (%+d), max acceleration difference %.2e of "
      "%.3f m/s^2\n",
      speed_m_s, n, changed, err, amax);
  EXPECT_LT(err, 1e-12 * amax);
}

TEST(CableBending, WinchRemovalKeepsTheSpringsOnTheRightNodes) { check_winch_with_bending(1.0); }

TEST(CableBending, WinchInsertionKeepsTheSpringsOnTheRightNodes) { check_winch_with_bending(-1.0); }

// Recorded from main (79d9421, before bending) with printf("%a"): the golden configuration's
// derivatives at t = 0.3 s and its outputs.
const double kGoldenDerivatives[] = {0x0p+0,
                                     -0x1.d2a7dd6c4102ep+0,
                                     -0x1.4f138f2371452p+0,
                                     -0x1.28f5377e23eep-2,
                                     -0x1.27af33a5ed192p+2,
                                     0x1.8496c1d87d4a6p+1,
                                     -0x1.839ba94817aa6p+1,
                                     0x1.b80a32a67d3f4p-3,
                                     -0x1.37bca20422c6p-5,
                                     -0x1.c849d78301088p-4,
                                     -0x1.9a741e62647f6p+12,
                                     0x1.47663b5fb4a6dp+5,
                                     0x1.08c1635d55bcfp+14,
                                     0x1.3eef319a9395ep-2,
                                     -0x1.c68ac0a2130c2p-2,
                                     -0x1.c8ee52afefa74p-3,
                                     0x1.cb1d45094ba72p+12,
                                     -0x1.cc4061fe5432fp+9,
                                     -0x1.a4993cfac6f97p+14,
                                     -0x1.7be540240a3f8p-4,
                                     0x1.e3c4e774c43e8p-4,
                                     0x1.d87e12a07a85p-5,
                                     -0x1.2eb767ec95753p+8,
                                     0x1.92e8c902e1eap+5,
                                     0x1.c9c7dd4c03975p+9,
                                     -0x1.20ca82256c76cp-2,
                                     -0x1.3de087e60cbeep-2,
                                     0x1.afc725eec682p-2,
                                     0x1.471ba8c8a4986p+9,
                                     0x1.2f3e0dddc4c06p+9,
                                     -0x1.46eb13814be4bp+11,
                                     -0x1.2d431835f2b7p-2,
                                     0x1.5a8ccf75c7596p-2,
                                     0x1.1e67ac95bf172p-2,
                                     0x1.308bede35ef28p+13,
                                     -0x1.03bc2d0c276e1p+11,
                                     -0x1.5a25a138839edp+14,
                                     -0x1.e921db15ccdbap-2,
                                     0x1.e1e56ea07f298p-2,
                                     0x1.2c9c1182d4a4p-2,
                                     -0x1.73082ba549a89p+14,
                                     0x1.1a50c2749f69dp+14,
                                     0x1.69de83def682ep+15,
                                     -0x0p+0};
const double kGoldenOutputs[] = {0x1.7b802d2f06e1ap+11,
                                 0x1.fe0ce82c8b04fp+7,
                                 -0x1.dbd709b62d361p+12,
                                 0x0p+0,
                                 0x0p+0,
                                 0x0p+0,
                                 0x1.00435565a517ap+13,
                                 0x1.cp+2,
                                 0x1.cccccccccccccp+2,
                                 0x1.987543ac98457p-2,
                                 0x1.127c102510c7dp-5,
                                 0x0p+0,
                                 0x1.8cccccccccccdp+4,
                                 0x0p+0,
                                 0x0p+0,
                                 0x1.1dc8ef0a41e3ap+14};

TEST(CableBending, ZeroStiffnessGivesBitwiseTheResultsOfMain) {
  auto sys = testing::golden_system(testing::golden_params());
  const std::vector<double> x = testing::golden_state(*sys);
  std::vector<double> dx(x.size());
  sys->evaluate(0.3, 0.3, 0.0, x, dx);
  ASSERT_EQ(dx.size(), std::size(kGoldenDerivatives));
  for (std::size_t i = 0; i < dx.size(); ++i)
    EXPECT_EQ(std::memcmp(&dx[i], &kGoldenDerivatives[i], sizeof(double)), 0)
        << i << ": " << dx[i] << " vs " << kGoldenDerivatives[i];
  sys->evaluate_outputs(0.3, x);
  const auto y = sys->outputs_of(0);
  ASSERT_EQ(y.size(), std::size(kGoldenOutputs));
  for (std::size_t i = 0; i < y.size(); ++i)
    EXPECT_EQ(std::memcmp(&y[i], &kGoldenOutputs[i], sizeof(double)), 0)
        << i << ": " << y[i] << " vs " << kGoldenOutputs[i];
}

TEST(CableBending, BendingChangesTheGoldenDerivatives) {
  // The golden line with bending does differ (so the comparison above can fail).
  auto bent = testing::golden_system(testing::golden_params(20.0));
  const std::vector<double> x = testing::golden_state(*bent);
  std::vector<double> db(x.size());
  bent->evaluate(0.3, 0.3, 0.0, x, db);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < db.size(); ++i) differ += db[i] != kGoldenDerivatives[i];
  EXPECT_GT(differ, 10u);
}

TEST(CableBending, NegativeStiffnessNamesTheKey) {
  CableParams p;
  p.sections.push_back(p.sections[0]);
  p.sections[1].bending_stiffness_n_m2 = -1.0;
  try {
    p.validate();
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sections[1].bending_stiffness"), std::string::npos)
        << e.what();
  }
  core::BlockRegistry reg;
  register_gear_blocks(reg);
  const YAML::Node doc = YAML::Load(R"(
sections:
  - {segments: 4, segment_length: 1.0, mass_per_length: 0.5, ea: 1.0e5, bending_stiffness: -3}
top: {end: fixed, position: [0, 0, 0]}
)");
  auto src = std::make_shared<core::ParamSource>();
  core::ParamReader r(doc, src, YAML::Node(YAML::NodeType::Map));
  core::BuildContext ctx;
  try {
    (void)(*reg.find("cable"))("line", r, ctx);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bending_stiffness"), std::string::npos) << e.what();
  }
  // Read from YAML, the key reaches the block.
  const YAML::Node ok = YAML::Load(R"(
sections:
  - {segments: 4, segment_length: 1.0, mass_per_length: 0.5, ea: 1.0e5, bending_stiffness: 3}
top: {end: fixed, position: [0, 0, 0]}
)");
  auto src2 = std::make_shared<core::ParamSource>();
  core::ParamReader r2(ok, src2, YAML::Node(YAML::NodeType::Map));
  auto block = (*reg.find("cable"))("line", r2, ctx);
  EXPECT_EQ(dynamic_cast<CableBlock&>(*block).params().sections[0].bending_stiffness_n_m2, 3.0);
}

}  // namespace
}  // namespace icesim::gear
