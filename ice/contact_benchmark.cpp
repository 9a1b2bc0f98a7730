#include "ice/contact_benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <numbers>
#include <random>
#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "core/huge_page_allocator.hpp"
#include "ice/common_plane.hpp"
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

bool ContactBenchmarkResult::pack_still_settling() const {
  const double a = contacts_per_floe_first_tenth, b = contacts_per_floe_last_tenth;
  return std::abs(b - a) > 0.05 * std::max(a, b);
}

std::string ContactBenchmarkResult::report() const {
  std::ostringstream o;
  o << "floe-steps/s: " << floe_steps_per_core_s << " per core (threads: " << threads << ")\n";
  o << "floes: " << floes << ", concentration: " << concentration << ", steps: " << steps
    << " (after " << settle_steps << " untimed), step: " << step_s << " s, wall: " << wall_s
    << " s, cpu: " << cpu_s << " s, narrowphase kernels: " << narrowphase_isa << "\n";
  o << "ns per floe-step (per core): " << ns_per_floe_step << "\n";
  const double nf = static_cast<double>(std::max<std::size_t>(floes, 1));
  o << "candidate pairs per floe-step: " << mean_candidate_pairs / nf
    << ", contacts per floe-step: " << mean_contacts / nf << " (per step: " << mean_candidate_pairs
    << " candidates, " << mean_contacts << " contacts)\n";
  o << "candidate pairs kept apart by the motion bound alone, per floe-step: "
    << mean_pairs_apart_by_bound / nf << "\n";
  // Cost per contact, to compare fields whose packs close to different contact densities.
  if (mean_contacts > 0.0)
    o << "ns per contact (whole step, per core): "
      << 1e9 * cpu_s / (mean_contacts * static_cast<double>(steps)) << "\n";
  o << "contacts per floe-step in the first and last tenth of the timed steps: "
    << contacts_per_floe_first_tenth << ", " << contacts_per_floe_last_tenth << "\n";
  if (pack_still_settling()) {
    o << "note: the pack was still settling while timed (its contacts per floe-step changed by "
         "more than 5 %), so this is not the settled pack's figure; more --settle steps give "
         "that\n";
  }
  // Phase timers are wall-clock: shares of the wall time.
  auto pct = [&](double s) { return 100.0 * s / std::max(wall_s, 1e-300); };
  o << "time split: pose " << pct(pose_s) << " %, broadphase " << pct(broadphase_s)
    << " %, narrowphase+laws " << pct(narrowphase_s) << " %, hulls " << pct(hull_s)
    << " %, reduction " << pct(reduce_s) << " %, history commit " << pct(commit_s)
    << " %, integration+hydrostatics " << pct(integration_s) << " %\n";
  return o.str();
}

ContactBenchmarkResult run_contact_benchmark(std::size_t n_floes, double concentration,
                                             std::size_t steps, int threads,
                                             std::size_t settle_steps) {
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
  // States in huge pages, as a simulation's large state vectors are (core/huge_page_allocator).
  using States = core::HugePageVector<double>;
  States x(n), y(n), z(n), qw(n, 1.0), qx(n, 0.0), qy(n, 0.0), qz(n, 0.0);
  States vx(n), vy(n), vz(n, 0.0), wx(n, 0.0), wy(n, 0.0), wz(n, 0.0);
  shapes.reserve(n);
  std::mt19937_64 rng(12345);
  auto uniform = [&](double a, double b) { return a + (b - a) * uniform01(rng()); };
  // Compaction: the generator shrinks every power-diagram cell about its centroid by the same
  // factor s = sqrt(c) (cell areas within 1e-3 of their targets, docs/ice_field.md), so scaling
  // the floe positions about the field centre by s turns the floes back into the scaled cells,
  // which tile the scaled rectangle: every floe touches its neighbours (to a few mm). A pack
  // pushed together against a boundary, as in a coastal or ridging field.
  const double sigma = std::sqrt(gen.stats.achieved_concentration);
  const double cx = 0.5 * fp.width_m, cy = 0.5 * fp.length_m;
  // Confinement keeps the pack together: a body force towards the centre, linear in the
  // distance (a harmonic pressure), 0.01 m/s^2 at the pack's edge.
  const double half = 0.5 * sigma * fp.width_m;
  const double confine_per_s2 = 0.01 / half;
  // Spatial order: floes sorted by the Morton (Z-order) code of their centroid, so that floes
  // near in space are near in memory (states, shapes, history) and the narrowphase's neighbour
  // accesses stay in cache at any N (Morton 1966; the usual locality sort of particle codes).
  std::vector<std::uint64_t> code(n);
  {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    std::vector<core::Vec2> c(n);
    for (std::size_t i = 0; i < n; ++i) {
      const core::Polygon2 o = gen.field.outline(i);
      core::Vec2 m = core::Vec2::Zero();
      for (const core::Vec2& v : o) m += v / static_cast<double>(o.size());
      c[i] = m;
      x0 = std::min(x0, m.x());
      y0 = std::min(y0, m.y());
      x1 = std::max(x1, m.x());
      y1 = std::max(y1, m.y());
    }
    const auto spread = [](std::uint64_t v) {  // interleave: bit k goes to bit 2k
      v &= 0xffffffffull;
      v = (v | (v << 16)) & 0x0000ffff0000ffffull;
      v = (v | (v << 8)) & 0x00ff00ff00ff00ffull;
      v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0full;
      v = (v | (v << 2)) & 0x3333333333333333ull;
      v = (v | (v << 1)) & 0x5555555555555555ull;
      return v;
    };
    const double scale = 65535.0 / std::max({x1 - x0, y1 - y0, 1e-9});
    for (std::size_t i = 0; i < n; ++i) {
      const auto qx = static_cast<std::uint64_t>((c[i].x() - x0) * scale);
      const auto qy = static_cast<std::uint64_t>((c[i].y() - y0) * scale);
      code[i] = spread(qx) | (spread(qy) << 1);
    }
  }
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return code[a] < code[b]; });
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t g = order[i];
    const FloeShape s(gen.field.outline(g), gen.field.thickness_m(g), kRhoIce);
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
    x[i] = cx + sigma * (s.outline_centroid_m().x() - cx);
    y[i] = cy + sigma * (s.outline_centroid_m().y() - cy);
    z[i] = z_eq[i];
    // Drift: 0.05 m/s in a random direction, so that contacts open, close and slide.
    const double dir = uniform(0.0, 2.0 * std::numbers::pi);
    vx[i] = 0.05 * std::cos(dir);
    vy[i] = 0.05 * std::sin(dir);
  }
  std::vector<Mat3> inertia_inv(n);
  for (std::size_t i = 0; i < n; ++i) inertia_inv[i] = inertia[i].inverse();
  ContactPipeline pipe(shapes, mass, inertia, ContactSettings{}, threads);
  std::string why;
  const double dt = std::min(0.01, pipe.stable_step_s(&why));

  ContactOutput out;
  const FloeSoA soa{x, y, z, qw, qx, qy, qz, vx, vy, vz, wx, wy, wz};
  double integration_s = 0.0, commit_total_s = 0.0;
  std::vector<std::size_t> contacts_per_step;  // floe-floe contacts of each timed step
  contacts_per_step.reserve(steps);
  auto step = [&](bool timed) {
    const auto t0 = Clock::now();
    // One pass per step: forces at the current state, committed with this step's length.
    pipe.commit(soa, {}, {}, dt, &out);
    const auto t1 = Clock::now();
    if (timed) contacts_per_step.push_back(out.floe_floe_contacts);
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
      vx[i] += dt * (out.fx[i] / mass[i] - confine_per_s2 * (x[i] - cx));
      vy[i] += dt * (out.fy[i] / mass[i] - confine_per_s2 * (y[i] - cy));
      vz[i] += dt * fz / mass[i];
      const Vec3 w(wx[i], wy[i], wz[i]);
      const Vec3 torque = Vec3(out.tx[i], out.ty[i], out.tz[i]) + m_hyd;
      // Euler's equations in the global frame, I dw/dt = T - w x (I w), with I = R I_b R^T
      // applied in the body frame (the body-frame inverse computed once).
      const Vec3 wb = r.transpose() * w;
      const Vec3 dw = r * (inertia_inv[i] * (r.transpose() * torque - wb.cross(inertia[i] * wb)));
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
  // Settling (untimed): the pack pushes its millimetre overlaps apart and the confinement closes
  // it again (thousands of steps: report() says when the timed steps still saw it settle), and
  // the buffers and the history table reach their size.
  for (std::size_t k = 0; k < settle_steps; ++k) step(false);
  pipe.reset_timers();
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
  r.narrowphase_isa = narrowphase_isa_name(narrowphase_isa());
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
  r.mean_pairs_apart_by_bound =
      static_cast<double>(tm.pairs_apart_by_bound) / static_cast<double>(steps);
  std::size_t contacts = 0;
  for (const std::size_t c : contacts_per_step) contacts += c;
  r.mean_contacts = static_cast<double>(contacts) / static_cast<double>(steps);
  for (std::size_t i = 0; i < n; ++i)
    r.max_heave_m = std::max(r.max_heave_m, std::abs(z[i] - z_eq[i]));
  r.settle_steps = settle_steps;
  // A tenth of the timed steps, at least one.
  const std::size_t tenth = std::max<std::size_t>(1, steps / 10);
  const auto per_floe_step = [&](std::size_t begin) {
    std::size_t sum = 0;
    for (std::size_t k = begin; k < begin + tenth; ++k) sum += contacts_per_step[k];
    return static_cast<double>(sum) / (static_cast<double>(tenth) * static_cast<double>(n));
  };
  r.contacts_per_floe_first_tenth = per_floe_step(0);
  r.contacts_per_floe_last_tenth = per_floe_step(steps - tenth);
  return r;
}

}  // namespace icesim::ice
