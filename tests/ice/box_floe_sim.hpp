#pragma once
// Shared fixtures of the ice-field block tests: one box floe (tests/verification/box_floe.hpp)
// in calm water or a regular wave, stepped by fixed-step RK4 through a core::System.
#include <cmath>
#include <memory>
#include <span>
#include <vector>

#include "core/integrator.hpp"
#include "core/system.hpp"
#include "hydro/sea_state.hpp"
#include "ice/ice_field_block.hpp"
#include "verification/box_floe.hpp"

namespace icesim::ice_testing {

inline ice::FloeField box_field(const verification::BoxFloe& b,
                                core::Vec2 centre = core::Vec2::Zero()) {
  const double hl = 0.5 * b.length_m, hw = 0.5 * b.width_m;
  const std::vector<core::Vec2> o = {centre + core::Vec2(-hl, -hw), centre + core::Vec2(hl, -hw),
                                     centre + core::Vec2(hl, hw), centre + core::Vec2(-hl, hw)};
  ice::FloeField f;
  f.add_floe(o, b.thickness_m);
  return f;
}

inline hydro::SeaEnvironment environment(const verification::BoxFloe& b) {
  hydro::SeaEnvironment env;
  env.density_kg_m3 = b.water_density_kg_m3;
  env.gravity_m_s2 = b.gravity_m_s2;
  env.stretching = hydro::Stretching::none;
  return env;
}

// One deep-water Airy component along +x.
inline std::shared_ptr<const core::WaterKinematics> regular_wave(const verification::BoxFloe& b,
                                                                 double amplitude_m,
                                                                 double wavelength_m) {
  hydro::WaveComponents c;
  const double k = 2.0 * M_PI / wavelength_m;
  c.amplitude_m = {amplitude_m};
  c.k_rad_m = {k};
  c.omega_rad_s = {std::sqrt(b.gravity_m_s2 * k)};
  c.direction_rad = {0.0};
  c.phase_rad = {0.0};
  return std::make_shared<hydro::SeaState>(c, environment(b));
}

// No drag or skin friction; 0.5 m panels.
inline ice::IceFieldParams undamped(const verification::BoxFloe& b) {
  ice::IceFieldParams p;
  p.density_kg_m3 = b.ice_density_kg_m3;
  p.hydro.drag_coefficient = p.hydro.vertical_drag_coefficient = p.hydro.skin_friction_coefficient =
      0.0;
  p.hydro.panel_size_m = 0.5;
  return p;
}

// One ice-field block in a System, stepped with fixed-step RK4.
struct Sim {
  core::System system;
  ice::IceFieldBlock* block = nullptr;
  std::vector<double> x;
  std::unique_ptr<core::Integrator> integrator;
  double t = 0.0;

  Sim(const ice::FloeField& field, const ice::IceFieldParams& p,
      std::shared_ptr<const core::WaterKinematics> water, double dt) {
    auto b = std::make_unique<ice::IceFieldBlock>("ice", field, p, std::move(water));
    block = b.get();
    system.add(std::move(b));
    system.finalize();
    x.resize(system.state_size());
    system.initial_state(x);
    core::IntegratorSettings s;
    s.method = "rk4";
    s.step_s = dt;
    integrator = std::make_unique<core::Integrator>(system, s);
  }
  void start() { integrator->start(t, x); }
  void step() { t = integrator->step(1e300, x); }
  core::ConstStateView view() const { return core::ConstStateView(x, block->state_segments()); }
  std::span<double> segment(core::StateId id) {
    return core::StateView(x, block->state_segments())[id];
  }
  double z() const { return view()[block->position_id()][2]; }
};

}  // namespace icesim::ice_testing
