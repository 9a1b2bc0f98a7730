// The ice-field block: floe dynamics against closed forms (tests/verification/box_floe.hpp) and
// the scenario path (params, generation, run_simulation, recording, reproducibility).
#include <gtest/gtest.h>
#include <hdf5.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/errors.hpp"
#include "core/integrator.hpp"
#include "core/recorder.hpp"
#include "core/scenario.hpp"
#include "core/system.hpp"
#include "hydro/sea_state.hpp"
#include "hydro/sea_state_reader.hpp"
#include "ice/ice_field_block.hpp"
#include "ice/register_ice_blocks.hpp"
#include "tests/ice/box_floe_sim.hpp"
#include "tests/ice/ice_block_registry.hpp"
#include "verification/box_floe.hpp"

namespace icesim {
namespace {

using core::Vec2;
using core::Vec3;

using ice_testing::box_field;
using ice_testing::environment;
using ice_testing::regular_wave;
using ice_testing::Sim;
using ice_testing::undamped;

// Least-squares amplitudes of y(t) = c0 + sum_j (a_j cos w_j t + b_j sin w_j t).
Eigen::VectorXd fit(const std::vector<double>& t, const std::vector<double>& y,
                    const std::vector<double>& omegas) {
  Eigen::MatrixXd a(t.size(), 1 + 2 * omegas.size());
  Eigen::VectorXd r(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    a(i, 0) = 1.0;
    for (std::size_t j = 0; j < omegas.size(); ++j) {
      a(i, 1 + 2 * j) = std::cos(omegas[j] * t[i]);
      a(i, 2 + 2 * j) = std::sin(omegas[j] * t[i]);
    }
    r[i] = y[i];
  }
  return a.colPivHouseholderQr().solve(r);
}

TEST(IceFieldBlock, BoxFloatsAtRestAtArchimedesDraught) {
  const verification::BoxFloe b;
  const auto calm = std::make_shared<hydro::SeaState>(environment(b));
  Sim sim(box_field(b), undamped(b), calm, 0.01);
  EXPECT_NEAR(0.5 * b.thickness_m - sim.z(), b.draught_m(), 1e-12);
  sim.start();
  for (int i = 0; i < 200; ++i) sim.step();
  // Equilibrium: nothing moves (rounding only).
  EXPECT_NEAR(0.5 * b.thickness_m - sim.z(), b.draught_m(), 1e-9);
}

TEST(IceFieldBlock, HeaveNaturalPeriodMatchesAnalyticValue) {
  const verification::BoxFloe b;
  const auto calm = std::make_shared<hydro::SeaState>(environment(b));
  const ice::IceFieldParams p = undamped(b);
  const double a33 = ice::IceFieldBlock("probe", box_field(b), p, calm)
                         .hydrodynamics()
                         .added_mass(0)
                         .translation_kg.z();
  const double period = b.heave_period_s(a33);
  Sim sim(box_field(b), p, calm, period / 500.0);
  const double z_eq = sim.z();
  sim.segment(sim.block->position_id())[2] += 0.01;  // release 1 cm high: waterline on the sides
  sim.start();
  std::vector<double> up;  // upward zero crossings of z - z_eq
  double prev = sim.z() - z_eq, prev_t = 0.0;
  while (sim.t < 3.6 * period) {
    sim.step();
    const double cur = sim.z() - z_eq;
    if (prev < 0.0 && cur >= 0.0) up.push_back(prev_t + (sim.t - prev_t) * (-prev) / (cur - prev));
    prev = cur;
    prev_t = sim.t;
  }
  ASSERT_GE(up.size(), 3u);
  const double measured = (up.back() - up.front()) / double(up.size() - 1);
  // C33 is exact for the wall-sided box, so the period is exact up to RK4 (dt = T/500, phase
  // error ~ (w dt)^4 / 120 ~ 1e-10) and the crossing interpolation (~1e-6 T).
  std::printf("heave period: measured %.9g s, analytic %.9g s (A33 = %.6g kg)\n", measured, period,
              a33);
  EXPECT_NEAR(measured / period, 1.0, 1e-5) << "T = " << period << " s, A33 = " << a33 << " kg";
}

struct HeaveResponse {
  double rao_cos = 0.0;  // in-phase part of z / a (the crest is at x = 0 at t = 0)
  double rao = 0.0;      // |z| / a
};

HeaveResponse heave_response(const verification::BoxFloe& b, const ice::IceFieldParams& p,
                             double amplitude, double wavelength, double t_end, double dt) {
  const auto sea = regular_wave(b, amplitude, wavelength);
  const double a33 = ice::IceFieldBlock("probe", box_field(b), p, sea)
                         .hydrodynamics()
                         .added_mass(0)
                         .translation_kg.z();
  const double omega = std::sqrt(b.gravity_m_s2 * 2.0 * M_PI / wavelength);
  const double omega_n = 2.0 * M_PI / b.heave_period_s(a33);
  // A floe released from rest keeps a mean surge drift equal to minus its forced surge velocity
  // at t = 0, and the Doppler shift of the encounter frequency would smear the fit. So a first
  // run measures that drift and the second starts with the forced surge velocity instead.
  double u0 = 0.0;
  std::vector<double> t, z;
  for (int pass = 0; pass < 2; ++pass) {
    Sim sim(box_field(b), p, sea, dt);
    sim.segment(sim.block->velocity_id())[0] = u0;
    sim.start();
    t.clear();
    z.clear();
    while (sim.t < t_end) {
      sim.step();
      t.push_back(sim.t);
      z.push_back(sim.z());
    }
    u0 -= sim.view()[sim.block->position_id()][0] / sim.t;
  }
  // Started from rest, the floe oscillates at the wave frequency plus its free heave
  // oscillation (undamped): fit both and keep the forced part.
  const Eigen::VectorXd c = fit(t, z, {omega, omega_n});
  return {c[1] / amplitude, std::hypot(c[1], c[2]) / amplitude};
}

TEST(IceFieldBlock, SmallFloeFollowsLongWaves) {
  const verification::BoxFloe b;
  const double lambda = 20.0 * b.length_m, a = 0.05, k = 2.0 * M_PI / lambda;
  const ice::IceFieldParams p = undamped(b);
  const HeaveResponse r = heave_response(b, p, a, lambda, 30.0, 0.02);
  EXPECT_NEAR(r.rao, 1.0, 0.02);
  // The linear prediction of the same model: (F_FK + A33 a_z) / (C - (m + A33) w^2) with a_z the
  // undisturbed vertical acceleration -w^2 a e^{k z_c} cos(w t) at the centre z_c.
  const auto sea = regular_wave(b, a, lambda);
  const ice::IceFieldBlock probe("probe", box_field(b), p, sea);
  const double a33 = probe.hydrodynamics().added_mass(0).translation_kg.z();
  const double omega = std::sqrt(b.gravity_m_s2 * k);
  const double zc = 0.5 * b.thickness_m - b.draught_m();
  const double force =
      b.heave_froude_krylov_amplitude_n(a, k) - a33 * omega * omega * a * std::exp(k * zc);
  const double predicted = b.heave_response_m(force, omega, a33) / a;
  // Nonlinear terms (clipping at the moving surface, surge of 0.05 m) are O(ka) ~ 1e-2 of the
  // response at most; the fit leaks ~1e-3 between the two frequencies over 30 s.
  std::printf("long waves (20 L): heave RAO %.5f, in-phase %.5f, linear prediction %.5f\n", r.rao,
              r.rao_cos, predicted);
  EXPECT_NEAR(r.rao_cos, predicted, 5e-3) << "predicted " << predicted;
}

TEST(IceFieldBlock, ShortWaveHeaveFollowsFroudeKrylovPrediction) {
  const verification::BoxFloe b;
  const double lambda = 1.25 * b.length_m, a = 0.005, k = 2.0 * M_PI / lambda;
  ice::IceFieldParams p = undamped(b);
  p.hydro.diffraction = false;  // beyond the diffraction term's validity (lambda < 5 L)
  const HeaveResponse r = heave_response(b, p, a, lambda, 20.0, 0.02);
  const auto sea = regular_wave(b, a, lambda);
  const double a33 = ice::IceFieldBlock("probe", box_field(b), p, sea)
                         .hydrodynamics()
                         .added_mass(0)
                         .translation_kg.z();
  const double omega = std::sqrt(b.gravity_m_s2 * k);
  const double predicted =
      b.heave_response_m(b.heave_froude_krylov_amplitude_n(a, k), omega, a33) / a;
  // sinc(kL/2) = 0.23 and the frequency lies above resonance: the response is small and in
  // anti-phase. ka = 0.013: nonlinear corrections ~1 %; tolerance 3 % of the predicted value.
  EXPECT_LT(std::abs(predicted), 0.3);
  std::printf("short waves (1.25 L): heave response %.5f, Froude-Krylov prediction %.5f\n",
              r.rao_cos, predicted);
  EXPECT_NEAR(r.rao_cos, predicted, 0.03 * std::abs(predicted)) << "predicted " << predicted;
}

TEST(IceFieldBlock, FloeInACurrentFollowsQuadraticDragLaw) {
  const verification::BoxFloe b{4.0, 2.0, 0.5};
  hydro::SeaEnvironment env = environment(b);
  const double u_c = 0.5;
  env.current_m_s = Vec3(u_c, 0.0, 0.0);
  const auto sea = std::make_shared<hydro::SeaState>(env);
  ice::IceFieldParams p;
  p.density_kg_m3 = b.ice_density_kg_m3;
  p.hydro.drag_coefficient = 1.0;
  p.hydro.skin_friction_coefficient = 0.0055;
  p.hydro.panel_size_m = 1.0;
  Sim sim(box_field(b), p, sea, 0.05);
  const double m_eff = sim.block->effective_mass_kg(0).x();
  // (m + A11) du/dt = 0.5 rho (C_d B d + C_f A_wp) (U - u)^2  =>  with k as below,
  // u(t) = U - 1 / (1/U + k t),  x(t) = U t - ln(1 + U k t) / k.
  const double k = 0.5 * b.water_density_kg_m3 *
                   (1.0 * b.width_m * b.draught_m() + 0.0055 * b.waterplane_area_m2()) / m_eff;
  sim.start();
  double worst_u = 0.0, worst_x = 0.0;
  while (sim.t < 200.0) {
    sim.step();
    const double u = sim.view()[sim.block->velocity_id()][0];
    const double x = sim.view()[sim.block->position_id()][0];
    worst_u = std::max(worst_u, std::abs(u - (u_c - 1.0 / (1.0 / u_c + k * sim.t))));
    worst_x = std::max(worst_x, std::abs(x - (u_c * sim.t - std::log1p(u_c * k * sim.t) / k)));
  }
  const double u_end = sim.view()[sim.block->velocity_id()][0];
  std::printf("current: worst |u - u_exact| %.3g m/s, |x - x_exact| %.3g m, u(200 s) = %.4f m/s\n",
              worst_u, worst_x, u_end);
  EXPECT_GT(u_end, 0.9 * u_c);  // it did get going
  // RK4 at dt = 0.05 s against a time constant 1/(k U) of ~10 s: errors ~1e-9.
  EXPECT_LT(worst_u, 1e-7);
  EXPECT_LT(worst_x, 1e-6);
}

TEST(IceFieldBlock, EnergyIsConservedWithoutDampingOrWaves) {
  const verification::BoxFloe b;
  const auto calm = std::make_shared<hydro::SeaState>(environment(b));
  Sim sim(box_field(b), undamped(b), calm, 0.002);
  const double e_eq = sim.block->calm_potential_energy_j(sim.view(), 0);
  sim.segment(sim.block->position_id())[2] -= 0.015;
  // Pitch by 1.5 deg and a small roll rate: a heave-pitch-roll oscillation.
  const core::Quat q(Eigen::AngleAxisd(1.5 * M_PI / 180.0, Vec3::UnitY()));
  auto qs = sim.segment(sim.block->orientation_id());
  qs[0] = q.w();
  qs[1] = q.x();
  qs[2] = q.y();
  qs[3] = q.z();
  sim.segment(sim.block->angular_velocity_id())[0] = 0.02;
  const auto energy = [&] {
    return sim.block->kinetic_energy_j(sim.view(), 0) +
           sim.block->calm_potential_energy_j(sim.view(), 0) - e_eq;
  };
  const double e0 = energy();
  ASSERT_GT(e0, 0.0);
  sim.start();
  double worst = 0.0, max_ke = 0.0;
  while (sim.t < 10.0) {
    sim.step();
    worst = std::max(worst, std::abs(energy() - e0));
    max_ke = std::max(max_ke, sim.block->kinetic_energy_j(sim.view(), 0));
  }
  std::printf("energy: E0 = %.6g J, worst |E - E0| / E0 = %.3g\n", e0, worst / e0);
  EXPECT_GT(max_ke, 0.5 * e0);  // energy really moves between kinetic and potential
  // Hydrostatics from the exactly clipped mesh is the gradient of the potential, and the
  // Kirchhoff terms do no work: only RK4's O(dt^4) error remains.
  EXPECT_LT(worst, 1e-6 * e0) << "E0 = " << e0 << " J";
}

TEST(IceFieldBlock, HeldHydrodynamicsAreDeterministicAndClose) {
  const verification::BoxFloe b;
  const double lambda = 20.0 * b.length_m, a = 0.05;
  const auto sea = regular_wave(b, a, lambda);
  ice::IceFieldParams p = undamped(b);
  p.hydro.vertical_drag_coefficient = 1.0;
  p.hydro.panel_size_m = 1.0;  // long waves: coarse panels suffice, and 7 runs must stay quick
  const auto run = [&](double interval, bool correction = true) {
    ice::IceFieldParams q = p;
    q.hydro_interval_s = interval;
    q.hold_restoring_correction = correction;
    Sim sim(box_field(b), q, sea, 0.01);
    sim.start();
    std::vector<double> z;
    while (sim.t < 10.0 - 1e-9) {
      sim.step();
      z.push_back(sim.z());
    }
    return z;
  };
  const std::vector<double> ref = run(0.0);
  const auto max_error = [&](const std::vector<double>& z) {
    double e = 0.0;
    for (std::size_t i = 0; i < z.size(); ++i) e = std::max(e, std::abs(z[i] - ref[i]));
    return e / a;
  };
  const double r02 = max_error(run(0.02, false)), r05 = max_error(run(0.05, false)),
               r10 = max_error(run(0.1, false));
  const std::vector<double> h05 = run(0.05);
  EXPECT_EQ(h05, run(0.05));  // deterministic
  const double c02 = max_error(run(0.02)), c05 = max_error(h05), c10 = max_error(run(0.1));
  std::printf(
      "hold interval error, max |dz| / a over 10 s (dt = 0.01 s, heave period 1.92 s):\n"
      "  plain hold:           0.02 s: %.3g  0.05 s: %.3g  0.1 s: %.3g\n"
      "  restoring correction: 0.02 s: %.3g  0.05 s: %.3g  0.1 s: %.3g\n",
      r02, r05, r10, c02, c05, c10);
  // A zero-order hold lags the force by about half an interval h. On the hydrostatic restoring
  // force that is negative damping, zeta ~ -w_n h / 4 (w_n = 3.3 rad/s here), which makes the
  // (weakly drag-damped) free heave oscillation grow: the error grows faster than linearly in h.
  EXPECT_GT(r02, 0.0);
  EXPECT_LT(r02, r05);
  EXPECT_LT(r05, r10);
  // The linear restoring correction removes most of it; what is left is the held wave force.
  EXPECT_GT(c02, 0.0);
  EXPECT_LT(c02, c05);
  EXPECT_LT(c05, 0.5 * r05);
  EXPECT_LT(c05, 0.1);
}

TEST(IceFieldBlock, AllStagesOfAStepSeeTheSameHeldWrench) {
  const verification::BoxFloe b;
  const auto sea = regular_wave(b, 0.05, 40.0);
  ice::IceFieldParams p = undamped(b);
  p.hydro_interval_s = 0.05;
  p.hold_restoring_correction = false;
  const ice::IceFieldBlock block("ice", box_field(b), p, sea);
  std::vector<double> x(block.state_size()), dx0(x.size()), dx1(x.size());
  block.initial_state(core::StateView(x, block.state_segments()));
  const std::vector<core::PortInfo> none;
  const auto deriv = [&](double t, double start, std::vector<double>& xs, std::vector<double>& d) {
    const core::StepContext c(t, start, 0.01, {}, none);
    block.derivatives(c, core::ConstStateView(xs, block.state_segments()),
                      core::StateView(d, block.state_segments()));
  };
  deriv(0.0, 0.0, x, dx0);
  std::vector<double> x1 = x;
  x1[2] -= 0.001;  // a later stage of the same step sees another state and time
  deriv(0.005, 0.0, x1, dx1);
  EXPECT_EQ(dx0[9], dx1[9]) << "held heave acceleration";
  deriv(0.05, 0.05, x1, dx1);  // next interval: recomputed at the new state
  EXPECT_NE(dx0[9], dx1[9]);
}

core::BlockRegistry registry() { return ice_testing::ice_registry(); }

const char* kScenario = R"(simulation:
  duration: 0.4
  output_interval: 0.1
  seed: 11
  integrator: {method: rk4, step: 0.05}
environment:
  waves: {spectrum: jonswap, hs: 1.0, tp: 6.0, components: 30}
  current: {velocity: [0.3, 0.1, 0.0]}
blocks:
  - type: ice_field
    name: ice
    field:
      generate: {width: 40, length: 30, concentration: 0.4, floe_size: 8, thickness: 0.4,
                 offset: [10, -5]}
    drift_velocity: [0.2, 0.0]
    panel_size: 0
)";

struct RunResult {
  std::vector<double> x;
  std::size_t floes = 0;
};

RunResult run_scenario(const std::string& text, const std::vector<std::string>& sets,
                       const std::string& h5) {
  const core::BlockRegistry reg = registry();
  core::Scenario sc = core::load_scenario_text(text, "floes.yaml", sets, reg);
  core::Recorder rec(h5, *sc.system, core::RunMetadata{});
  core::run_simulation(*sc.system, sc.settings, &rec, nullptr);
  rec.finish(0.0);
  RunResult r;
  const long i = sc.system->find("ice");
  const auto& blk = dynamic_cast<const ice::IceFieldBlock&>(sc.system->block(i));
  r.floes = blk.floe_count();
  // Final state from the file: the last row of each state segment.
  const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0);
  for (const char* seg :
       {"floe_position", "floe_orientation", "floe_velocity", "floe_angular_velocity"}) {
    const hid_t d = H5Dopen2(f, (std::string("/ice/state/") + seg).c_str(), H5P_DEFAULT);
    EXPECT_GE(d, 0) << seg;
    const hid_t s = H5Dget_space(d);
    hsize_t dims[2] = {0, 0};
    EXPECT_EQ(H5Sget_simple_extent_ndims(s), 2);
    H5Sget_simple_extent_dims(s, dims, nullptr);
    EXPECT_EQ(dims[0], 5u);  // t = 0, 0.1, ..., 0.4
    const std::size_t width = std::string(seg) == "floe_orientation" ? 4 : 3;
    EXPECT_EQ(dims[1], width * r.floes);
    std::vector<double> all(dims[0] * dims[1]);
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, all.data());
    r.x.insert(r.x.end(), all.end() - static_cast<long>(dims[1]), all.end());
    H5Sclose(s);
    H5Dclose(d);
  }
  H5Fclose(f);
  return r;
}

TEST(IceFieldBlock, ScenarioRunsRecordsAndReproducesFromTheSeed) {
  const std::string dir = ::testing::TempDir();
  const RunResult a = run_scenario(kScenario, {}, dir + "/floes_a.h5");
  const RunResult b = run_scenario(kScenario, {}, dir + "/floes_b.h5");
  const RunResult c = run_scenario(kScenario, {"simulation.seed=12"}, dir + "/floes_c.h5");
  EXPECT_GT(a.floes, 3u);
  EXPECT_EQ(a.x, b.x);  // same seed: bit-identical
  EXPECT_TRUE(a.floes != c.floes || a.x != c.x);
  // The floes moved with drift and waves and stayed afloat and finite.
  for (double v : a.x) EXPECT_TRUE(std::isfinite(v));
  for (const char* p : {"/floes_a.h5", "/floes_b.h5", "/floes_c.h5"})
    std::filesystem::remove(dir + p);
}

TEST(IceFieldBlock, ShippedExampleLoadsAndRuns) {
  const core::BlockRegistry reg = registry();
  core::Scenario sc = core::load_scenario(
      std::string(ICESIM_SOURCE_DIR) + "/scenarios/examples/floating_floes.yaml",
      {"simulation.duration=0.2", "simulation.output_interval=0.1"}, reg);
  const core::RunSummary r = core::run_simulation(*sc.system, sc.settings, nullptr, nullptr);
  EXPECT_FALSE(r.stopped_early) << r.stop_message;
  EXPECT_NEAR(r.end_time_s, 0.2, 1e-12);
  const auto& blk = dynamic_cast<const ice::IceFieldBlock&>(sc.system->block(0));
  EXPECT_GT(blk.floe_count(), 3u);
}

TEST(IceFieldBlock, BadParametersNameTheKey) {
  const core::BlockRegistry reg = registry();
  const auto error = [&](const std::string& from, const std::string& to) {
    std::string text = kScenario;
    text.replace(text.find(from), from.size(), to);
    try {
      core::load_scenario_text(text, "floes.yaml", {}, reg);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("panel_size: 0", "panel_size: -1").find("blocks[0].panel_size"),
            std::string::npos);
  EXPECT_NE(error("concentration: 0.4", "concentration: 1.5").find("concentration"),
            std::string::npos);
  EXPECT_NE(error("panel_size: 0", "panel_sise: 0").find("unknown key"), std::string::npos);
  EXPECT_NE(error("drift_velocity: [0.2, 0.0]", "drift_velocity: [0.2]").find("drift_velocity"),
            std::string::npos);
}

}  // namespace
}  // namespace icesim
