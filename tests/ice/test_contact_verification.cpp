// Verification of the contact pipeline against exact solutions, through ARKODE fixed-step RK4 and
// a test block that evaluates at every stage and commits after every accepted step
// (contact_test_bodies.hpp): restitution and momentum of a head-on collision, the plastic cap,
// stick and slip on an inclined plane, a stack at rest, a hull pushed through floes, and common-
// plane depths of posed shapes against libccd.
#include <ccd/ccd.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "contact_test_bodies.hpp"
#include "ice/contact_pipeline.hpp"
#include "random_shapes.hpp"

namespace icesim {
namespace {

using core::Vec3;
using testing::box_inertia;
using testing::box_shape;
using testing::ContactBodiesBlock;
using testing::TestFloe;
using testing::TestHullMotion;

constexpr double kG = 9.81;
constexpr double kRhoIce = 900.0;

ice::ContactSettings vep_settings(double k, double c, double sc, double kt, double mu) {
  ice::ViscoelasticPlasticParams p;
  p.normal_stiffness_n_m = k;
  p.normal_damping_n_s_m = c;
  p.compressive_strength_pa = sc;
  p.tangential_stiffness_n_m = kt;
  p.friction = mu;
  ice::ContactSettings s;
  s.ice_ice = ice::ViscoelasticPlasticLaw{p};
  s.ice_hull = ice::ViscoelasticPlasticLaw{p};
  return s;
}

// One triangle large enough to hold every contact of a test, rotated by q (normal q * z).
core::TriangleMesh big_triangle(const core::Quat& q) {
  return core::TriangleMesh({q * Vec3(-50, -50, 0), q * Vec3(100, -50, 0), q * Vec3(-50, 100, 0)},
                            {{0, 1, 2}});
}

// Closed box [lo, hi] with every face split into panels of about `panel_m`, normals outward.
core::TriangleMesh box_mesh(const Vec3& lo, const Vec3& hi, double panel_m) {
  std::vector<Vec3> v;
  std::vector<core::TriangleMesh::Triangle> t;
  const Vec3 e = hi - lo;
  const Vec3 X = Vec3::UnitX() * e.x(), Y = Vec3::UnitY() * e.y(), Z = Vec3::UnitZ() * e.z();
  auto face = [&](const Vec3& o, const Vec3& u, const Vec3& w) {  // u x w is outward
    const int nu = std::max(1, static_cast<int>(std::round(u.norm() / panel_m)));
    const int nw = std::max(1, static_cast<int>(std::round(w.norm() / panel_m)));
    const auto base = static_cast<std::uint32_t>(v.size());
    for (int j = 0; j <= nw; ++j)
      for (int i = 0; i <= nu; ++i) v.push_back(o + u * (double(i) / nu) + w * (double(j) / nw));
    auto id = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (nu + 1) + i); };
    for (int j = 0; j < nw; ++j)
      for (int i = 0; i < nu; ++i) {
        t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
  };
  face(lo, Z, Y);
  face(lo + X, Y, Z);
  face(lo, X, Z);
  face(lo + Y, Z, X);
  face(lo, Y, X);
  face(lo + Z, X, Y);
  return core::TriangleMesh(std::move(v), std::move(t));
}

// Coefficient of restitution of the non-attractive linear spring-dashpot (Schwager & Poeschel
// 2007, Granular Matter 9:465, eq. 37; docs/contact.md).
double restitution_non_attractive(double zeta) {
  const double s = std::sqrt(1.0 - zeta * zeta);
  return std::exp(-(zeta / s) *
                  (std::numbers::pi - std::atan(2.0 * zeta * s / (1.0 - 2.0 * zeta * zeta))));
}

TEST(ContactVerification, HeadOnCollisionRestitutionAndMomentum) {
  // Boxes 3 m and 2 m long (x), 2 m wide, 1 m thick: face-to-face along x, contact point on the
  // line of centres, so no torque. Approach 1 m/s after a 0.1 m gap.
  const double ma = kRhoIce * 3 * 2 * 1, mb = kRhoIce * 2 * 2 * 1;
  const double m_eff = ma * mb / (ma + mb);
  const double k = 1e7, zeta = 0.1;
  const double c = 2.0 * zeta * std::sqrt(k * m_eff);
  ice::ContactPipeline pipe({box_shape(3, 2, 1), box_shape(2, 2, 1)}, {ma, mb},
                            {box_inertia(ma, 3, 2, 1), box_inertia(mb, 2, 2, 1)},
                            vep_settings(k, c, 1e12, 0.0, 0.0));
  const double va = 0.7, vb = -0.3;
  std::vector<TestFloe> floes(2);
  floes[0] = {Vec3(-1.55, 0, 0), core::Quat::Identity(), Vec3(va, 0, 0), ma,
              box_inertia(ma, 3, 2, 1)};
  floes[1] = {Vec3(1.05, 0, 0), core::Quat::Identity(), Vec3(vb, 0, 0), mb,
              box_inertia(mb, 2, 2, 1)};
  core::System sys;
  auto* block = new ContactBodiesBlock(pipe, floes, {}, 0.0, false);
  sys.add(std::unique_ptr<core::Block>(block));
  sys.finalize();
  double worst_momentum = 0.0;
  long contact_steps = 0;
  block->on_commit = [&](double, const ice::ContactOutput& o) {
    contact_steps += o.floe_floe_contacts;
  };
  const double p0 = ma * va + mb * vb;
  // Contact lasts about pi / w = 0.046 s from t = 0.1 s; run to 0.3 s.
  const double dt = 2e-5;
  const std::vector<double> x =
      testing::run_rk4(sys, dt, 15000, [&](double, const std::vector<double>& s) {
        const double p = ma * ContactBodiesBlock::velocity(s, 0).x() +
                         mb * ContactBodiesBlock::velocity(s, 1).x();
        worst_momentum = std::max(worst_momentum, std::abs(p - p0));
      });
  const double ua = ContactBodiesBlock::velocity(x, 0).x(),
               ub = ContactBodiesBlock::velocity(x, 1).x();
  const double e = (ub - ua) / (va - vb);
  const double expected = restitution_non_attractive(zeta);  // 0.7441
  ASSERT_GT(contact_steps, 1000);  // the contact was resolved over many steps
  EXPECT_EQ(pipe.committed_output().floe_floe_contacts, 0u);  // separated at the end
  // The damping force jumps to c v at first touch; a fixed step misplaces that onset by up to one
  // step, an impulse error of at most c v dt = 0.8 N s against m* (1 + e) v = 3.8e3 N s: 2e-4.
  EXPECT_NEAR(e, expected, 1e-3) << "measured " << e << ", analytic " << expected;
  std::printf("head-on: e = %.6f, analytic %.6f, |dp| max %.3g N s\n", e, expected, worst_momentum);
  // Equal and opposite pair forces: momentum is conserved to round-off (|p0| ~ 1.3e3 N s).
  EXPECT_LT(worst_momentum, 1e-9);
  // No spurious rotation or lateral motion.
  EXPECT_LT(ContactBodiesBlock::angular_velocity(x, 0).norm(), 1e-12);
  EXPECT_LT(std::abs(ContactBodiesBlock::velocity(x, 1).y()), 1e-12);
}

TEST(ContactVerification, PlasticLimitCapsNormalForceInSlowCrushing) {
  // A 2 m x 2 m x 1 m floe driven slowly (1 cm/s, prescribed) into a vertical wall panel: the
  // contact area is its 2 m x 1 m face, so Fn = min(k d + c v, s_c A_c).
  const double k = 1e7, c = 1e5, sc = 1e5, v = 0.01;
  const double m = kRhoIce * 4;
  ice::ContactPipeline pipe({box_shape(2, 2, 1)}, {m}, {box_inertia(m, 2, 2, 1)},
                            vep_settings(k, c, sc, 5e6, 0.3));
  // Wall x = 0 facing -x: the big triangle rotated so its normal is -x.
  pipe.add_hull(big_triangle(core::Quat(Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitY()))));
  const std::vector<core::Pose> hp(1);
  const std::vector<core::Twist> ht(1);
  std::vector<double> x(1), y{0}, z{0}, qw{1}, q0{0}, vx{v}, zero{0};
  ice::ContactOutput out;
  int capped = 0, elastic = 0;
  for (int s = 1; s <= 100; ++s) {
    const double d = 5e-4 * s;  // up to 5 cm: the cap (s_c A_c = 2e5 N) engages near 1.9 cm
    x[0] = -1.0 + d;
    const ice::FloeSoA f{x, y, z, qw, q0, q0, q0, vx, zero, zero, zero, zero, zero};
    pipe.evaluate(f, hp, ht, 0.0, out);
    ASSERT_EQ(out.floe_hull_contacts, 1u) << "depth " << d;
    const double fn = -out.fx[0];
    const double expected = std::min(k * d + c * v, sc * 2.0);
    EXPECT_NEAR(fn, expected, 1e-9 * expected) << "depth " << d;
    EXPECT_NEAR(out.hull_wrench[0].force.x(), fn, 1e-9 * expected);
    (k * d + c * v > sc * 2.0 ? capped : elastic) += 1;
    EXPECT_EQ(out.plastic_contacts, k * d + c * v > sc * 2.0 ? 1u : 0u);
  }
  EXPECT_GT(capped, 50);
  EXPECT_GT(elastic, 30);
}

struct InclineResult {
  double max_displacement_m = 0.0;  // along the slope, from the start
  double acceleration_m_s2 = 0.0;   // along the slope, fitted late in the run
  long sliding_steps = 0;
};

// A 2 m x 2 m x 0.5 m floe on one large tilted panel, gravity only, started at the static normal
// overlap. Translation only: with one contact point per panel a box cannot carry the friction
// moment about its centre of mass the way a distributed pressure does, and rotation is not what
// this test verifies.
InclineResult incline(double angle, double mu, double kt) {
  const double k = 1e7, c = 1e5;
  const double m = kRhoIce * 2 * 2 * 0.5;
  ice::ContactPipeline pipe({box_shape(2, 2, 0.5)}, {m}, {box_inertia(m, 2, 2, 0.5)},
                            vep_settings(k, c, 1e12, kt, mu));
  const core::Quat q(Eigen::AngleAxisd(angle, Vec3::UnitY()));  // downslope: q * x
  pipe.add_hull(big_triangle(q));
  const double d = m * kG * std::cos(angle) / k;
  TestFloe f{q * Vec3(0, 0, 0.25 - d), q, Vec3::Zero(), m, box_inertia(m, 2, 2, 0.5)};
  TestHullMotion hull;
  core::System sys;
  auto* block = new ContactBodiesBlock(pipe, {f}, {hull}, kG, true);
  sys.add(std::unique_ptr<core::Block>(block));
  sys.finalize();
  InclineResult r;
  block->on_commit = [&](double, const ice::ContactOutput& o) {
    r.sliding_steps += o.sliding_contacts;
  };
  const Vec3 down = q * Vec3::UnitX();
  double v_early = 0.0;
  const double dt = 1e-4;
  testing::run_rk4(sys, dt, 10000, [&](double t, const std::vector<double>& s) {
    r.max_displacement_m =
        std::max(r.max_displacement_m,
                 std::abs((ContactBodiesBlock::position(s, 0) - f.position).dot(down)));
    const long step = std::lround(t / dt);
    if (step == 5000) v_early = ContactBodiesBlock::velocity(s, 0).dot(down);
    if (step == 10000)
      r.acceleration_m_s2 = (ContactBodiesBlock::velocity(s, 0).dot(down) - v_early) / 0.5;
  });
  return r;
}

TEST(ContactVerification, InclinedPlaneSticksBelowTheFrictionAngle) {
  // mu = 0.5 (friction angle 26.6 deg), slope 10 deg. The undamped tangential spring overshoots to
  // twice m g sin a = 0.35 m g cos a < mu m g cos a: it never slips, and the floe oscillates
  // within twice the static stretch x_s = m g sin a / k_ts.
  const double a = 10.0 * std::numbers::pi / 180.0, kt = 5e6;
  const InclineResult r = incline(a, 0.5, kt);
  const double xs = kRhoIce * 2 * kG * std::sin(a) / kt;
  EXPECT_EQ(r.sliding_steps, 0);
  EXPECT_LT(r.max_displacement_m, 2.0 * xs * 1.01) << "static stretch " << xs;
  EXPECT_GT(r.max_displacement_m, 1.9 * xs);  // the spring really carried the load
}

TEST(ContactVerification, InclinedPlaneSlidesAboveTheFrictionAngleWithAnalyticAcceleration) {
  const double a = 35.0 * std::numbers::pi / 180.0, mu = 0.5;
  const InclineResult r = incline(a, mu, 5e6);
  const double expected = kG * (std::sin(a) - mu * std::cos(a));  // 1.609 m/s^2
  EXPECT_GT(r.sliding_steps, 9000);
  // Started at the static normal overlap, the normal force stays m g cos a (no normal motion), so
  // the slip force is mu m g cos a exactly; RK4 is exact for constant acceleration: only
  // round-off remains.
  EXPECT_NEAR(r.acceleration_m_s2, expected, 1e-6 * expected);
  std::printf("incline 35 deg: a = %.9f, analytic %.9f m/s^2\n", r.acceleration_m_s2, expected);
}

TEST(ContactVerification, StackAtRestStaysAtRestFor1e5Steps) {
  // A 2 m x 2 m x 0.5 m floe on a fixed horizontal panel, a 1.5 m x 1.5 m x 0.5 m floe on it,
  // gravity, no water, started at the static overlaps, free to translate and rotate. The contact
  // point is the overlap-volume centroid (depth-weighted), so a tilt of either face shifts it to
  // the deeper side and the face contact has rotational stiffness (k / A_c) J. 1e5 RK4 steps of
  // 1 ms (100 s, 2 ms is the stable limit with the 0.2 safety factor): nothing may creep, tip or
  // gain energy.
  const double k = 1e7, c = 1e5;
  const double ma = kRhoIce * 2 * 2 * 0.5, mb = kRhoIce * 1.5 * 1.5 * 0.5;
  ice::ContactPipeline pipe({box_shape(2, 2, 0.5), box_shape(1.5, 1.5, 0.5)}, {ma, mb},
                            {box_inertia(ma, 2, 2, 0.5), box_inertia(mb, 1.5, 1.5, 0.5)},
                            vep_settings(k, c, 1e12, 5e6, 0.3));
  pipe.add_hull(big_triangle(core::Quat::Identity()));
  const double da = (ma + mb) * kG / k, db = mb * kG / k;
  const double za = 0.25 - da, zb = za + 0.25 - db + 0.25;
  std::vector<TestFloe> floes{
      {Vec3(0.3, -0.2, za), core::Quat::Identity(), Vec3::Zero(), ma, box_inertia(ma, 2, 2, 0.5)},
      {Vec3(0.3, -0.2, zb), core::Quat::Identity(), Vec3::Zero(), mb,
       box_inertia(mb, 1.5, 1.5, 0.5)}};
  std::string why;
  ASSERT_GT(pipe.stable_step_s(&why), 1e-3) << why;
  core::System sys;
  auto* block = new ContactBodiesBlock(pipe, floes, {TestHullMotion{}}, kG, false);
  sys.add(std::unique_ptr<core::Block>(block));
  sys.finalize();
  double max_drift = 0.0, max_kinetic = 0.0, max_angle = 0.0;
  long contacts = 0;
  block->on_commit = [&](double, const ice::ContactOutput& o) {
    contacts += o.floe_floe_contacts + o.floe_hull_contacts;
  };
  const long steps = 100000;
  testing::run_rk4(sys, 1e-3, steps, [&](double, const std::vector<double>& s) {
    for (std::size_t i = 0; i < 2; ++i) {
      max_drift =
          std::max(max_drift, (ContactBodiesBlock::position(s, i) - floes[i].position).norm());
      max_angle = std::max(
          max_angle, ContactBodiesBlock::orientation(s, i).angularDistance(core::Quat::Identity()));
      max_kinetic = std::max(
          max_kinetic, 0.5 * floes[i].mass_kg * ContactBodiesBlock::velocity(s, i).squaredNorm());
    }
  });
  EXPECT_EQ(contacts, 2 * steps);  // both contacts held at every step
  // Round-off of the vertex coordinates (1e-16 m) times k gives force errors of 1e-9 N: the
  // resulting motion is far below these bounds; creep or an energy-gaining integration would
  // grow past them over 100 s.
  EXPECT_LT(max_drift, 1e-9);
  EXPECT_LT(max_angle, 1e-9);
  EXPECT_LT(max_kinetic, 1e-12);
  std::printf("rest: drift %.3g m, kinetic %.3g J over %ld steps\n", max_drift, max_kinetic, steps);
}

TEST(ContactVerification, TiltedFloeOnAFloeRightsItselfInsteadOfTipping) {
  // The stack of the rest test with the upper floe started 2 mrad out of level (about x) and the
  // lower one held by its panel. With the depth-weighted contact point the face contact has the
  // rotational stiffness k_r = (k / A_c) J, J = a^4 / 12 the face's second moment (a = 1.5 m),
  // about the contact point 0.25 m below the upper floe's centre: the tilt must oscillate and
  // decay (normal damping acts at the same point), never grow. With the area centroid as the
  // point the same stack tipped by 0.6 rad within 100 s (docs/contact.md).
  const double k = 1e7, c = 1e5;
  const double ma = kRhoIce * 2 * 2 * 0.5, mb = kRhoIce * 1.5 * 1.5 * 0.5;
  ice::ContactPipeline pipe({box_shape(2, 2, 0.5), box_shape(1.5, 1.5, 0.5)}, {ma, mb},
                            {box_inertia(ma, 2, 2, 0.5), box_inertia(mb, 1.5, 1.5, 0.5)},
                            vep_settings(k, c, 1e12, 5e6, 0.3));
  pipe.add_hull(big_triangle(core::Quat::Identity()));
  const double da = (ma + mb) * kG / k, db = mb * kG / k;
  const double za = 0.25 - da, zb = za + 0.25 - db + 0.25;
  const double tilt0 = 2e-3;
  std::vector<TestFloe> floes{
      {Vec3(0.0, 0.0, za), core::Quat::Identity(), Vec3::Zero(), ma, box_inertia(ma, 2, 2, 0.5)},
      {Vec3(0.0, 0.0, zb), core::Quat(Eigen::AngleAxisd(tilt0, Vec3::UnitX())), Vec3::Zero(), mb,
       box_inertia(mb, 1.5, 1.5, 0.5)}};
  core::System sys;
  auto* block = new ContactBodiesBlock(pipe, floes, {TestHullMotion{}}, kG, false);
  sys.add(std::unique_ptr<core::Block>(block));
  sys.finalize();
  double max_angle = 0.0, last_angle = 0.0;
  const long steps = 10000;  // 10 s; the rocking period is about 0.03 s
  testing::run_rk4(sys, 1e-3, steps, [&](double, const std::vector<double>& s) {
    last_angle = ContactBodiesBlock::orientation(s, 1).angularDistance(core::Quat::Identity());
    max_angle = std::max(max_angle, last_angle);
  });
  // The rocking keeps within its initial amplitude (plus the small dip of the start) and damps.
  EXPECT_LT(max_angle, 1.5 * tilt0);
  EXPECT_LT(last_angle, 0.1 * tilt0);
  std::printf("tilted stack: max tilt %.3g rad, after 10 s %.3g rad (start %.3g)\n", max_angle,
              last_angle, tilt0);
}

TEST(ContactVerification, HullThroughFloesForceZeroBeforeContactAndPanelImpulsesSum) {
  // A 10 m x 4 m x 4 m box hull (1 m panels, 384 triangles) moving at 2 m/s in +x towards a
  // 3 x 3 group of 2 m x 2 m x 0.5 m floes, no gravity. Bow at x = 5, first floe face at x = 7:
  // first contact at t = 1 s exactly.
  const double m = kRhoIce * 2 * 2 * 0.5;
  std::vector<core::ConvexPolyhedron> shapes;
  std::vector<TestFloe> floes;
  for (double fx : {8.0, 11.0, 14.0})
    for (double fy : {-4.0, 0.0, 4.0}) {
      shapes.push_back(box_shape(2, 2, 0.5));
      floes.push_back(
          {Vec3(fx, fy, 0), core::Quat::Identity(), Vec3::Zero(), m, box_inertia(m, 2, 2, 0.5)});
    }
  ice::ContactPipeline pipe(shapes, std::vector<double>(9, m),
                            std::vector<core::Mat3>(9, box_inertia(m, 2, 2, 0.5)),
                            vep_settings(1e7, 1e5, 2e6, 5e6, 0.3));
  pipe.add_hull(box_mesh(Vec3(-10, -2, -2), Vec3(0, 2, 2), 1.0));
  ASSERT_EQ(pipe.hull(0).triangle_count(), 2u * (40 + 40 + 40 + 16 + 16 + 40) / 1);
  TestHullMotion hull{core::Pose{Vec3(5, 0, 0), core::Quat::Identity()}, Vec3(2, 0, 0)};
  core::System sys;
  auto* block = new ContactBodiesBlock(pipe, floes, {hull}, 0.0, false);
  sys.add(std::unique_ptr<core::Block>(block));
  sys.finalize();
  const double dt = 1e-3;
  double first_contact = -1.0, max_force_before = 0.0;
  Vec3 total_impulse = Vec3::Zero();
  block->on_commit = [&](double t, const ice::ContactOutput& o) {
    const Vec3& f = o.hull_wrench[0].force;
    if (t < 1.0 - 1e-9) max_force_before = std::max(max_force_before, f.norm());
    if (first_contact < 0 && f.norm() > 0) first_contact = t;
    total_impulse += f * dt;
  };
  testing::run_rk4(sys, dt, 2500);
  EXPECT_EQ(max_force_before, 0.0);
  EXPECT_NEAR(first_contact, 1.0, dt * 1.01);
  Vec3 panel_sum = Vec3::Zero();
  double normal_sum = 0.0;
  std::size_t panels_hit = 0;
  for (const ice::PanelLoads& p : pipe.panel_loads(0)) {
    panel_sum += p.impulse_n_s;
    normal_sum += p.normal_impulse_n_s;
    panels_hit += p.contact_steps > 0 ? 1 : 0;
  }
  ASSERT_GT(total_impulse.norm(), 100.0);  // the hull pushed the floes (N s)
  // Same samples, summed in a different order: round-off only.
  EXPECT_LT((panel_sum - total_impulse).norm(), 1e-10 * total_impulse.norm());
  std::printf(
      "hull: first contact %.4f s, impulse %.6g N s, panel-sum mismatch %.3g N s, %zu panels\n",
      first_contact, total_impulse.norm(), (panel_sum - total_impulse).norm(), panels_hit);
  EXPECT_GE(normal_sum, total_impulse.norm() * 0.5);
  EXPECT_GT(panels_hit, 1u);
  // Resistance: the ice pushes the hull backwards.
  EXPECT_LT(total_impulse.x(), 0.0);
}

// libccd support mapping over a posed polyhedron's vertices.
void ccd_support(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto* p = static_cast<const core::PosedPolyhedron*>(obj);
  const Vec3 d(ccdVec3X(dir), ccdVec3Y(dir), ccdVec3Z(dir));
  int best = 0;
  double bv = -1e300;
  for (int i = 0; i < p->num_vertices; ++i) {
    const double s = d.dot(p->vertex(i));
    if (s > bv) {
      bv = s;
      best = i;
    }
  }
  ccdVec3Set(out, p->x[best], p->y[best], p->z[best]);
}
void ccd_center(const void* obj, ccd_vec3_t* c) {
  const auto* p = static_cast<const core::PosedPolyhedron*>(obj);
  ccdVec3Set(c, p->centre.x(), p->centre.y(), p->centre.z());
}

TEST(ContactVerification, PipelineDepthsAgreeWithLibccdOnRandomPosedPairs) {
  testing::Rng rng(42);
  ccd_t c;
  CCD_INIT(&c);
  c.support1 = c.support2 = ccd_support;
  c.center1 = c.center2 = ccd_center;
  c.max_iterations = 1000;
  c.epa_tolerance = 1e-12;
  c.dist_tolerance = 1e-12;
  int checked = 0;
  double worst_depth = 0.0;
  const double k = 1e7;
  for (int trial = 0; trial < 400 && checked < 100; ++trial) {
    std::vector<core::ConvexPolyhedron> shapes{testing::random_prism(rng),
                                               testing::random_prism(rng)};
    // Bodies are posed about their vertex mean, the pipeline's centre of mass here.
    ice::ContactPipeline pipe(shapes, {1000.0, 1500.0},
                              {core::Mat3::Identity(), core::Mat3::Identity()},
                              vep_settings(k, 0.0, 1e12, 0.0, 0.0));
    const core::Quat qa = rng.rotation(), qb = rng.rotation();
    const Vec3 pa(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Vec3 u = rng.unit_vector();
    std::vector<double> x(2), y(2), z(2), qw{qa.w(), qb.w()}, qx{qa.x(), qb.x()},
        qy{qa.y(), qb.y()}, qz{qa.z(), qb.z()}, zero(2, 0.0);
    const ice::FloeSoA f{x, y, z, qw, qx, qy, qz, zero, zero, zero, zero, zero, zero};
    core::PosedPolyhedron wa, wb;
    auto place = [&](double s) {
      const Vec3 pb = pa + u * s;
      x = {pa.x(), pb.x()};
      y = {pa.y(), pb.y()};
      z = {pa.z(), pb.z()};
      pipe.pose_floe(f, 0, wa);
      pipe.pose_floe(f, 1, wb);
    };
    // Touching distance along u by bisection with libccd's GJK, then a contact-like overlap of
    // 1 mm to 5 cm (deep overlaps are not what the pipeline meets).
    double lo = 0.0, hi = 8.0;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      place(mid);
      (ccdGJKIntersect(&wa, &wb, &c) ? lo : hi) = mid;
    }
    place(lo - rng.uniform(1e-3, 5e-2));
    if (!ccdGJKIntersect(&wa, &wb, &c)) continue;
    ccd_real_t depth;
    ccd_vec3_t dir, pos;
    ASSERT_EQ(ccdGJKPenetration(&wa, &wb, &c, &depth, &dir, &pos), 0);
    const ice::CommonPlaneResult cp = pipe.probe_pair(f, 0, 1);
    ASSERT_TRUE(cp.in_contact);
    // libccd's EPA is converged to 1e-12; both are the minimum translation distance.
    EXPECT_NEAR(cp.depth_m, depth, 1e-9) << "pair " << trial;
    worst_depth = std::max(worst_depth, std::abs(cp.depth_m - depth));
    // evaluate() applies exactly k d to that depth (no damping, no velocity, no cap).
    ice::ContactOutput out;
    pipe.evaluate(f, {}, {}, 0.0, out);
    ASSERT_EQ(out.floe_floe_contacts, 1u);
    const Vec3 fa(out.fx[0], out.fy[0], out.fz[0]);
    EXPECT_NEAR(fa.norm(), k * depth, 1e-8 * k + 1e-9 * k * depth);
    EXPECT_NEAR(out.fx[0] + out.fx[1], 0.0, 1e-6);
    ++checked;
  }
  EXPECT_EQ(checked, 100);
  std::printf("libccd: worst depth difference %.3g m over %d pairs\n", worst_depth, checked);
}

}  // namespace
}  // namespace icesim
