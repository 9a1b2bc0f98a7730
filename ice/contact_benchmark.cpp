#include "ice/contact_benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>
#include <random>
#include <sstream>

#include "core/errors.hpp"
#include "ice/contact_pipeline.hpp"
#include "ice/floe_field_generator.hpp"
#include "ice/floe_shape.hpp"

namespace icesim::ice {

using core::Mat3;
using core::Vec3;

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kG = 9.81;
constexpr double kRhoWater = 1025.0;
constexpr double kRhoIce = 900.0;

}  // namespace

std::string ContactBenchmarkResult::report() const {
  std::ostringstream o;
  o << "floe-steps/s: " << floe_steps_per_core_s << " per core (threads: " << threads << ")\n";
  o << "floes: " << floes << ", concentration: " << concentration << ", steps: " << steps
    << ", step: " << step_s << " s, wall: " << wall_s << " s, cpu: " << cpu_s << " s\n";
  o << "ns per floe-step (per core): " << ns_per_floe_step << "\n";
  o << "candidate pairs per step: " << mean_candidate_pairs
    << ", contacts per step: " << mean_contacts << "\n";
  // Phase timers are wall-clock: shares of the wall time.
  auto pct = [&](double s) { return 100.0 * s / std::max(wall_s, 1e-300); };
  o << "time split: pose " << pct(pose_s) << " %, broadphase " << pct(broadphase_s)
    << " %, narrowphase+laws " << pct(narrowphase_s) << " %, hulls " << pct(hull_s)
    << " %, reduction " << pct(reduce_s) << " %, history commit " << pct(commit_s)
    << " %, integration+hydrostatics " << pct(integration_s) << " %\n";
  return o.str();
}

ContactBenchmarkResult run_contact_benchmark(std::size_t n_floes, double concentration,
                                             std::size_t steps, int threads) {
  if (n_floes < 2)
    throw core::InputError("--floes: expected an integer >= 2, got " + std::to_string(n_floes));
  if (steps < 1) throw core::InputError("--steps: expected an integer >= 1, got 0");
  if (threads < 1)
    throw core::InputError("--threads: expected an integer >= 1, got " + std::to_string(threads));
  if (!(concentration >= 0.01 && concentration <= 0.9)) {
    throw core::InputError("--concentration: expected a number in [0.01, 0.9], got " +
                           std::to_string(concentration));
  }
  // Field side for N floes of mean area pi/4 D^2 (D = 10 m) at the concentration.
  FloeFieldParams fp;
  fp.concentration = concentration;
  fp.floe_size_m = 10.0;
  const double area = static_cast<double>(n_floes) * std::numbers::pi / 4.0 * 100.0 / concentration;
  fp.width_m = fp.length_m = std::sqrt(area);
  fp.seed = 1;
  const GeneratedFloeField gen = generate_floe_field(fp);
  const std::size_t n = gen.field.size();

  std::vector<core::ConvexPolyhedron> shapes;
  std::vector<double> mass(n), c33(n), z_eq(n);
  std::vector<Mat3> inertia(n), c_rot(n);
  std::vector<double> x(n), y(n), z(n), qw(n, 1.0), qx(n, 0.0), qy(n, 0.0), qz(n, 0.0);
  std::vector<double> vx(n), vy(n), vz(n, 0.0), wx(n, 0.0), wy(n, 0.0), wz(n, 0.0);
  shapes.reserve(n);
  std::mt19937_64 rng(12345);
  auto uniform = [&](double a, double b) { return a + (b - a) * uniform01(rng()); };
  for (std::size_t i = 0; i < n; ++i) {
    const FloeShape s(gen.field.outline(i), gen.field.thickness_m(i), kRhoIce);
    const double t = s.thickness_m();
    shapes.push_back(core::ConvexPolyhedron::from_prism(s.outline_m(), -0.5 * t, 0.5 * t));
    mass[i] = s.mass_kg();
    inertia[i] = s.inertia_kg_m2();
    // Linearised calm-water hydrostatics of a vertical-sided prism (e.g. Newman 1977, Marine
    // Hydrodynamics, sec. 6.16; Faltinsen 1990, eqs. 3.x): C33 = rho g A_wp,
    // C44/C55 = rho g I_wp - m g (z_G - z_B), with z_G - z_B = (t - T) / 2 for draught T.
    c33[i] = kRhoWater * kG * s.waterplane_area_m2();
    // The waterplane second moments from the prism's inertia: I_body(2x2) = rho_i t J_wp +
    // m t^2 / 12 Id, J_wp the area tensor (same sign convention, so off-diagonals carry over).
    const double draught = s.free_floating_draught_m(kRhoWater);
    Mat3 c = Mat3::Zero();
    c.topLeftCorner<2, 2>() =
        kRhoWater * kG / (kRhoIce * t) *
        (inertia[i].topLeftCorner<2, 2>() - mass[i] * t * t / 12.0 * Eigen::Matrix2d::Identity());
    c.topLeftCorner<2, 2>() -= mass[i] * kG * 0.5 * (t - draught) * Eigen::Matrix2d::Identity();
    c_rot[i] = c;
    z_eq[i] = s.free_floating_centre_height_m(kRhoWater);
    x[i] = s.outline_centroid_m().x();
    y[i] = s.outline_centroid_m().y();
    z[i] = z_eq[i];
    // Drift: 0.2 m/s in a random direction, so that floes meet.
    const double dir = uniform(0.0, 2.0 * std::numbers::pi);
    vx[i] = 0.2 * std::cos(dir);
    vy[i] = 0.2 * std::sin(dir);
  }
  ContactPipeline pipe(shapes, mass, inertia, ContactSettings{}, threads);
  std::string why;
  const double dt = std::min(0.01, pipe.stable_step_s(&why));

  ContactOutput out;
  const FloeSoA soa{x, y, z, qw, qx, qy, qz, vx, vy, vz, wx, wy, wz};
  double integration_s = 0.0, commit_total_s = 0.0;
  std::size_t contacts = 0;
  auto step = [&](bool timed) {
    const auto t0 = Clock::now();
    // One pass per step: forces at the current state, committed with this step's length.
    pipe.commit(soa, {}, {}, dt, &out);
    const auto t1 = Clock::now();
    contacts += out.floe_floe_contacts;
    // Semi-implicit (symplectic) Euler: velocities first, then positions with the new velocities.
    for (std::size_t i = 0; i < n; ++i) {
      const core::Quat q(qw[i], qx[i], qy[i], qz[i]);
      const Mat3 r = q.toRotationMatrix();
      const Vec3 ez = r.col(2);
      // Small-tilt rotation vector (global) from the body z axis: phi = e_z x (R e_z).
      const Vec3 phi(-ez.y(), ez.x(), 0.0);
      const Vec3 m_hyd = r * (-c_rot[i] * (r.transpose() * phi));
      const double fz =
          out.fz[i] - c33[i] * (z[i] - z_eq[i]);  // weight and buoyancy balance at z_eq
      vx[i] += dt * out.fx[i] / mass[i];
      vy[i] += dt * out.fy[i] / mass[i];
      vz[i] += dt * fz / mass[i];
      const Mat3 ig = r * inertia[i] * r.transpose();
      const Vec3 w(wx[i], wy[i], wz[i]);
      const Vec3 torque = Vec3(out.tx[i], out.ty[i], out.tz[i]) + m_hyd;
      // Euler's equations in the global frame: I dw/dt = T - w x (I w).
      const Vec3 dw = ig.ldlt().solve(torque - w.cross(ig * w));
      const Vec3 wn = w + dt * dw;
      wx[i] = wn.x();
      wy[i] = wn.y();
      wz[i] = wn.z();
      x[i] += dt * vx[i];
      y[i] += dt * vy[i];
      z[i] += dt * vz[i];
      // dq/dt = 1/2 [0, w] (x) q for a global angular velocity, then renormalise.
      const core::Quat dq(0.0, wn.x(), wn.y(), wn.z());
      core::Quat qn = q;
      qn.coeffs() += 0.5 * dt * (dq * q).coeffs();
      qn.normalize();
      qw[i] = qn.w();
      qx[i] = qn.x();
      qy[i] = qn.y();
      qz[i] = qn.z();
    }
    if (timed) {
      commit_total_s += std::chrono::duration<double>(t1 - t0).count();
      integration_s += std::chrono::duration<double>(Clock::now() - t1).count();
    }
  };
  for (int k = 0; k < 3; ++k) step(false);  // warm-up: buffers and history table reach size
  pipe.reset_timers();
  contacts = 0;
  // Core-seconds are the process CPU time (all threads): on a shared machine wall time also
  // counts other people's work.
  auto cpu_now = [] {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  const double cpu0 = cpu_now();
  const auto start = Clock::now();
  for (std::size_t k = 0; k < steps; ++k) step(true);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  const double cpu = cpu_now() - cpu0;

  ContactBenchmarkResult r;
  r.floes = n;
  r.concentration = concentration;
  r.steps = steps;
  r.threads = threads;
  r.step_s = dt;
  r.wall_s = wall;
  const double fs = static_cast<double>(n) * static_cast<double>(steps);
  r.floe_steps_per_s = fs / wall;
  r.cpu_s = cpu;
  r.floe_steps_per_core_s = fs / cpu;
  r.ns_per_floe_step = 1e9 * cpu / fs;
  const ContactTimers& tm = pipe.timers();
  r.pose_s = tm.pose_s;
  r.broadphase_s = tm.broadphase_s;
  r.narrowphase_s = tm.narrowphase_s;
  r.hull_s = tm.hull_s;
  r.reduce_s = tm.reduce_s;
  r.commit_s = std::max(0.0, commit_total_s - (tm.pose_s + tm.broadphase_s + tm.narrowphase_s +
                                               tm.hull_s + tm.reduce_s));
  r.integration_s = integration_s;
  r.mean_candidate_pairs = static_cast<double>(tm.candidate_pairs) / static_cast<double>(steps);
  r.mean_contacts = static_cast<double>(contacts) / static_cast<double>(steps);
  for (std::size_t i = 0; i < n; ++i)
    r.max_heave_m = std::max(r.max_heave_m, std::abs(z[i] - z_eq[i]));
  return r;
}

}  // namespace icesim::ice
