// The ice-field block with the small-floe ("local plane") hydrodynamics: calm-water heave period,
// energy conservation, and the heave RAO in long waves against the panel model and against 1.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "core/block_registry.hpp"
#include "core/errors.hpp"
#include "core/integrator.hpp"
#include "core/scenario.hpp"
#include "core/system.hpp"
#include "hydro/sea_state.hpp"
#include "hydro/sea_state_reader.hpp"
#include "ice/floe_field_generator.hpp"
#include "ice/ice_field_block.hpp"
#include "ice/register_ice_blocks.hpp"
#include "tests/ice/box_floe_sim.hpp"
#include "verification/box_floe.hpp"

namespace icesim {
namespace {

using core::Vec2;
using core::Vec3;

using ice_testing::box_field;
using ice_testing::environment;
using ice_testing::regular_wave;
using ice_testing::Sim;

ice::IceFieldParams undamped(const verification::BoxFloe& b, hydro::FloeHydroModel model) {
  ice::IceFieldParams p = ice_testing::undamped(b);
  p.hydro.model = model;
  return p;
}

TEST(IceFieldLocalPlane, HeavePeriodAndEnergyInCalmWater) {
  const verification::BoxFloe b;
  const auto calm = std::make_shared<hydro::SeaState>(environment(b));
  const ice::IceFieldParams p = undamped(b, hydro::FloeHydroModel::local_plane);
  // Heave period: C33 = rho g A_wp is exact for the wall-sided box.
  {
    const double a33 = ice::IceFieldBlock("probe", box_field(b), p, calm)
                           .hydrodynamics()
                           .added_mass(0)
                           .translation_kg.z();
    const double period = b.heave_period_s(a33);
    Sim sim(box_field(b), p, calm, period / 200.0);
    const double z_eq = sim.z();
    EXPECT_NEAR(0.5 * b.thickness_m - z_eq, b.draught_m(), 1e-12);
    sim.segment(sim.block->position_id())[2] += 0.01;
    sim.start();
    std::vector<double> up;
    double prev = sim.z() - z_eq, prev_t = 0.0;
    while (sim.t < 3.6 * period) {
      sim.step();
      const double cur = sim.z() - z_eq;
      if (prev < 0.0 && cur >= 0.0)
        up.push_back(prev_t + (sim.t - prev_t) * (-prev) / (cur - prev));
      prev = cur;
      prev_t = sim.t;
    }
    ASSERT_GE(up.size(), 3u);
    const double measured = (up.back() - up.front()) / double(up.size() - 1);
    // RK4 at T/200 (phase error ~ (w dt)^4 / 120 ~ 2e-7) and the crossing interpolation (~1e-5).
    std::printf("local plane heave period: %.9g s, analytic %.9g s\n", measured, period);
    EXPECT_NEAR(measured / period, 1.0, 1e-4);
  }
  // Energy: the prism clip is exact in calm water, so the hydrostatic force is the gradient of
  // the potential and only RK4's O(dt^4) error remains (as the panel model's test).
  Sim sim(box_field(b), p, calm, 0.002);
  const double e_eq = sim.block->calm_potential_energy_j(sim.view(), 0);
  sim.segment(sim.block->position_id())[2] -= 0.015;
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
  sim.start();
  double worst = 0.0, max_ke = 0.0;
  while (sim.t < 10.0) {
    sim.step();
    worst = std::max(worst, std::abs(energy() - e0));
    max_ke = std::max(max_ke, sim.block->kinetic_energy_j(sim.view(), 0));
  }
  std::printf("local plane energy: E0 = %.6g J, worst |E - E0| / E0 = %.3g\n", e0, worst / e0);
  EXPECT_GT(max_ke, 0.5 * e0);
  EXPECT_LT(worst, 1e-6 * e0);
}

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

// Heave RAO |z| / a at the wave frequency, released from rest with the forced surge velocity
// (measured in a first pass, as tests/ice/test_ice_field_block.cpp explains).
double heave_rao(const verification::BoxFloe& b, const ice::IceFieldParams& p, double amplitude,
                 double wavelength, double t_end, double dt) {
  const auto sea = regular_wave(b, amplitude, wavelength);
  const double a33 = ice::IceFieldBlock("probe", box_field(b), p, sea)
                         .hydrodynamics()
                         .added_mass(0)
                         .translation_kg.z();
  const double omega = std::sqrt(b.gravity_m_s2 * 2.0 * M_PI / wavelength);
  const double omega_n = 2.0 * M_PI / b.heave_period_s(a33);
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
  const Eigen::VectorXd c = fit(t, z, {omega, omega_n});
  return std::hypot(c[1], c[2]) / amplitude;
}

TEST(IceFieldLocalPlane, LongWaveHeaveRaoMatchesThePanelModelAndTendsToOne) {
  const verification::BoxFloe b;
  const double a = 0.02;
  for (const double ratio : {20.0, 60.0}) {  // kL = 0.31 and 0.105
    const double lambda = ratio * b.length_m, kl = 2.0 * M_PI / ratio;
    const double panel =
        heave_rao(b, undamped(b, hydro::FloeHydroModel::panel), a, lambda, 24.0, 0.04);
    const double local =
        heave_rao(b, undamped(b, hydro::FloeHydroModel::local_plane), a, lambda, 24.0, 0.04);
    std::printf("lambda = %g L (kL = %.3f): heave RAO local plane %.5f, panel %.5f\n", ratio, kl,
                local, panel);
    // The excitation differs by O((kL)^2) (FloeLocalPlane.LongWaveForces...: below (kL)^2/10),
    // and well below resonance the RAO follows the excitation; the fit leaks ~1e-3.
    EXPECT_NEAR(local / panel, 1.0, kl * kl / 10.0 + 2e-3) << "lambda/L = " << ratio;
    // Long waves: the floe follows the surface, RAO -> 1 as (omega / omega_n)^2 -> 0 (here the
    // RAO differs from 1 by ~ (omega/omega_n)^2 (1 - ...) < 2 % at 20 L, < 1 % at 60 L).
    EXPECT_NEAR(local, 1.0, ratio < 30.0 ? 0.02 : 0.01) << "lambda/L = " << ratio;
  }
}

// A small generated field of 10 m floes in a JONSWAP sea at the crab cases' mean period, linear
// regime (Hs 1 m) and the band up to 2 omega_p (kL <= 1.1): heave and tilt of every floe with
// local_plane against the panel model as built (~20 panels a floe), released from rest.
TEST(IceFieldLocalPlane, FieldInJonswapWavesFollowsThePanelModel) {
  hydro::WaveSpectrumParams sp;
  sp.hs_m = 1.0;
  sp.period_s = 12.0;  // Tp; T1 ~ 11 s (crab cases), peak wavelength 225 m, kL = 0.28
  hydro::RealisationParams rp;
  rp.components = 50;
  rp.seed = 9;
  rp.duration_s = 600.0;
  rp.spreading_s = 8.0;
  rp.omega_max_rad_s = 2.0 * 2.0 * M_PI / sp.period_s;
  const auto sea = std::make_shared<hydro::SeaState>(sp, rp, hydro::SeaEnvironment{});
  ice::FloeFieldParams fp;
  fp.width_m = fp.length_m = 40.0;
  fp.concentration = 0.4;
  fp.floe_size_m = 10.0;
  fp.thickness_m = 0.5;
  fp.seed = 4;
  const ice::FloeField field = ice::generate_floe_field(fp).field;
  ice::IceFieldParams p;  // default drag and added mass
  p.hydro.panel_size_m = 0.0;
  std::vector<std::vector<double>> z[2], tilt[2];
  for (int m = 0; m < 2; ++m) {
    p.hydro.model = m == 0 ? hydro::FloeHydroModel::panel : hydro::FloeHydroModel::local_plane;
    Sim sim(field, p, sea, 0.05);
    sim.start();
    const std::size_t n = sim.block->floe_count();
    z[m].assign(n, {});
    tilt[m].assign(n, {});
    while (sim.t < 16.0) {
      sim.step();
      const auto pos = sim.view()[sim.block->position_id()];
      const auto q = sim.view()[sim.block->orientation_id()];
      for (std::size_t i = 0; i < n; ++i) {
        z[m][i].push_back(pos[3 * i + 2]);
        // Tilt: the angle of the body z axis from the vertical, 2 asin(sqrt(qx^2 + qy^2)).
        tilt[m][i].push_back(2.0 * std::asin(std::hypot(q[4 * i + 1], q[4 * i + 2]) /
                                             std::hypot(std::hypot(q[4 * i], q[4 * i + 1]),
                                                        std::hypot(q[4 * i + 2], q[4 * i + 3]))));
      }
    }
  }
  double dz = 0.0, rz = 0.0, dt = 0.0, rt = 0.0;
  for (std::size_t i = 0; i < z[0].size(); ++i) {
    for (std::size_t k = 0; k < z[0][i].size(); ++k) {
      dz = std::max(dz, std::abs(z[1][i][k] - z[0][i][k]));
      rz = std::max(rz, std::abs(z[0][i][k] - z[0][i][0]));
      dt = std::max(dt, std::abs(tilt[1][i][k] - tilt[0][i][k]));
      rt = std::max(rt, std::abs(tilt[0][i][k]));
    }
  }
  std::printf(
      "JONSWAP field (%zu floes, 16 s): max heave difference %.4f m of %.3f m range, max "
      "tilt difference %.5f rad of %.4f rad\n",
      z[0].size(), dz, rz, dt, rt);
  EXPECT_GE(z[0].size(), 5u);
  EXPECT_GT(rz, 0.3);  // the floes really ride the waves
  // Measured 1.1 % of the heave range and 6 % of the largest tilt. The excitations agree within
  // ~1e-3 up to kL = 1 (FloeLocalPlane.WaterplaneAverage...), but the reference is the coarse
  // as-built mesh (a fan of long bottom triangles under a 3-point rule, itself off by O((kL)^2)
  // at kL ~ 1), and the lightly damped pitch (T ~ 2 s) accumulates small differences over 16 s.
  // Tolerances: about twice the measured values.
  EXPECT_LT(dz, 0.03 * rz);
  EXPECT_LT(dt, 0.14 * rt);
}

TEST(IceFieldLocalPlane, ScenarioKeySelectsTheModel) {
  core::BlockRegistry reg;
  core::register_core_blocks(reg);
  ice::register_ice_blocks(reg);
  reg.set_environment(hydro::make_environment);
  const std::string text = R"(simulation:
  duration: 0.1
  integrator: {method: rk4, step: 0.05}
blocks:
  - type: ice_field
    name: ice
    field:
      generate: {width: 30, length: 30, concentration: 0.4, floe_size: 8, thickness: 0.4}
    hydro_model: local_plane
)";
  const core::Scenario sc = core::load_scenario_text(text, "floes.yaml", {}, reg);
  const auto& blk = dynamic_cast<const ice::IceFieldBlock&>(sc.system->block(0));
  EXPECT_EQ(blk.hydrodynamics().params().model, hydro::FloeHydroModel::local_plane);
  EXPECT_EQ(blk.hydrodynamics().panel_count(), 0u);
  const core::Scenario def =
      core::load_scenario_text(text, "floes.yaml", {"blocks[0].hydro_model=panel"}, reg);
  EXPECT_EQ(
      dynamic_cast<const ice::IceFieldBlock&>(def.system->block(0)).hydrodynamics().params().model,
      hydro::FloeHydroModel::panel);
  try {
    core::load_scenario_text(text, "floes.yaml", {"blocks[0].hydro_model=strip"}, reg);
    FAIL() << "accepted hydro_model: strip";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("blocks[0].hydro_model"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace icesim
