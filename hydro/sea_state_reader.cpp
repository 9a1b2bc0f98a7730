#include "hydro/sea_state_reader.hpp"

#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace icesim::hydro {

namespace {

void read_waves(const core::ParamReader& w, SeaStateSpec& spec, std::uint64_t run_seed,
                double duration_s) {
  spec.has_waves = true;
  WaveSpectrumParams& s = spec.spectrum;
  const std::string kind = w.choice("spectrum", {"jonswap", "pierson_moskowitz", "pm"}, "jonswap");
  s.kind = kind == "jonswap" ? SpectrumKind::jonswap : SpectrumKind::pierson_moskowitz;
  s.hs_m = w.positive("hs");
  const int given =
      static_cast<int>(w.has("tp")) + static_cast<int>(w.has("tz")) + static_cast<int>(w.has("t1"));
  if (given != 1) w.fail("", "exactly one of tp, tz or t1 (s)");
  if (w.has("tp")) {
    s.period_kind = PeriodKind::peak;
    s.period_s = w.positive("tp");
  } else if (w.has("tz")) {
    s.period_kind = PeriodKind::zero_crossing;
    s.period_s = w.positive("tz");
  } else {
    s.period_kind = PeriodKind::mean;
    s.period_s = w.positive("t1");
  }
  s.gamma = s.kind == SpectrumKind::jonswap ? w.in_range("gamma", 1.0, 7.0, 3.3) : 1.0;
  s.normalise_hs = w.boolean("normalise_hs", false);
  RealisationParams& r = spec.realisation;
  r.components = static_cast<std::size_t>(w.integer("components", 1, 100000, 200));
  r.seed =
      static_cast<std::uint64_t>(w.integer("seed", 0, 4294967295L, static_cast<long>(run_seed)));
  r.omega_min_rad_s = w.non_negative("omega_min", 0.0);
  r.omega_max_rad_s = w.non_negative("omega_max", 0.0);
  if (r.omega_max_rad_s > 0 && r.omega_max_rad_s <= r.omega_min_rad_s)
    w.fail("omega_max", "a frequency above omega_min (rad/s)");
  r.duration_s = duration_s;
  r.direction_rad = w.angle_deg("direction", 0.0);
  if (w.has("spreading_s") && w.raw("spreading_s").IsScalar() &&
      w.raw("spreading_s").Scalar() == "off") {
    r.spreading_s = std::numeric_limits<double>::infinity();
  } else {
    r.spreading_s = w.positive("spreading_s", std::numeric_limits<double>::infinity());
  }
  const std::string stretching = w.choice("stretching", {"wheeler", "none"}, "wheeler");
  spec.environment.stretching = stretching == "wheeler" ? Stretching::wheeler : Stretching::none;
  try {
    s.validate();
    r.validate();
  } catch (const core::InputError& e) {
    throw core::InputError(w.location("") + ": " + w.path() + "." + e.what());
  }
}

}  // namespace

SeaStateSpec read_sea_state_spec(const core::ParamReader* env, std::uint64_t run_seed,
                                 double duration_s) {
  SeaStateSpec spec;
  if (!env) return spec;
  if (const auto water = env->optional_child("water")) {
    spec.environment.depth_m = water->positive("depth", std::numeric_limits<double>::infinity());
    spec.environment.density_kg_m3 = water->in_range("density", 900.0, 1100.0, 1025.0);
    spec.environment.gravity_m_s2 = water->in_range("gravity", 9.0, 10.5, 9.80665);
  }
  if (const auto current = env->optional_child("current"))
    spec.environment.current_m_s = current->vec3("velocity", core::Vec3::Zero());
  if (const auto waves = env->optional_child("waves"))
    read_waves(*waves, spec, run_seed, duration_s);
  return spec;
}

std::shared_ptr<const SeaState> make_sea_state(const SeaStateSpec& spec) {
  if (!spec.has_waves) return std::make_shared<const SeaState>(spec.environment);
  return std::make_shared<const SeaState>(spec.spectrum, spec.realisation, spec.environment);
}

std::shared_ptr<const core::WaterKinematics> make_environment(const core::ParamReader* environment,
                                                              core::BuildContext& context) {
  return make_sea_state(read_sea_state_spec(environment, context.seed, context.duration_s));
}

}  // namespace icesim::hydro
