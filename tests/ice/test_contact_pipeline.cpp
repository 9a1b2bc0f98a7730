// The contact pipeline's protocol and bookkeeping: thread-count independence, evaluate() leaving
// the history alone, commit() creating and dropping pairs, the stable step, the settings reader,
// and the hull's triangle grid against a brute-force search.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "contact_test_bodies.hpp"
#include "core/errors.hpp"
#include "ice/contact_pipeline.hpp"
#include "ice/hull_contact_model.hpp"
#include "random_shapes.hpp"

namespace icesim {
namespace {

using core::Vec3;

struct Field {
  std::vector<core::ConvexPolyhedron> shapes;
  std::vector<double> mass;
  std::vector<core::Mat3> inertia;
  std::vector<double> x, y, z, qw, qx, qy, qz, vx, vy, vz, wx, wy, wz;
  ice::FloeSoA soa() const { return {x, y, z, qw, qx, qy, qz, vx, vy, vz, wx, wy, wz}; }
};

// n random prisms on a jittered grid of 2.5 m pitch (radii up to ~2 m): many overlapping pairs.
Field random_field(int side, std::uint64_t seed) {
  testing::Rng rng(seed);
  Field f;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      f.shapes.push_back(testing::random_prism(rng));
      f.mass.push_back(rng.uniform(500, 2000));
      f.inertia.push_back(core::Mat3::Identity() * 1000.0);
      f.x.push_back(2.5 * i + rng.uniform(-0.3, 0.3));
      f.y.push_back(2.5 * j + rng.uniform(-0.3, 0.3));
      f.z.push_back(rng.uniform(-0.1, 0.1));
      const core::Quat q(Eigen::AngleAxisd(rng.uniform(0, 6.3), Vec3::UnitZ()));
      f.qw.push_back(q.w());
      f.qx.push_back(q.x());
      f.qy.push_back(q.y());
      f.qz.push_back(q.z());
      f.vx.push_back(rng.uniform(-1, 1));
      f.vy.push_back(rng.uniform(-1, 1));
      f.vz.push_back(rng.uniform(-0.1, 0.1));
      f.wx.push_back(0.0);
      f.wy.push_back(0.0);
      f.wz.push_back(rng.uniform(-0.2, 0.2));
    }
  return f;
}

ice::ContactSettings default_settings() {
  ice::ContactSettings s;
  return s;
}

TEST(ContactPipeline, ResultsDoNotDependOnTheThreadCount) {
  const Field f = random_field(24, 7);  // 576 floes, well above the parallel threshold
  ice::ContactOutput o1, o3;
  std::vector<core::Pose> hp(1);
  hp[0].position = Vec3(30, 30, 0);
  const std::vector<core::Twist> ht{core::Twist{Vec3(1, 0, 0), Vec3::Zero()}};
  ice::ContactPipeline p1(f.shapes, f.mass, f.inertia, default_settings(), 1);
  ice::ContactPipeline p3(f.shapes, f.mass, f.inertia, default_settings(), 3);
  // A tetrahedral hull (normals outward) in the middle of the field.
  const core::TriangleMesh hull({{-8, -3, -2}, {8, -3, -2}, {0, 5, -2}, {0, 0, 3}},
                                {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}});
  p1.add_hull(hull);
  p3.add_hull(hull);
  for (int step = 0; step < 3; ++step) {
    p1.evaluate(f.soa(), hp, ht, 1e-3, o1);
    p3.evaluate(f.soa(), hp, ht, 1e-3, o3);
    p1.commit(f.soa(), hp, ht, 1e-3);
    p3.commit(f.soa(), hp, ht, 1e-3);
  }
  ASSERT_GT(o1.floe_floe_contacts, 200u);
  ASSERT_GT(o1.floe_hull_contacts, 0u);
  EXPECT_EQ(o1.floe_floe_contacts, o3.floe_floe_contacts);
  EXPECT_EQ(o1.floe_hull_contacts, o3.floe_hull_contacts);
  for (std::size_t i = 0; i < f.x.size(); ++i) {  // bit for bit
    ASSERT_EQ(o1.fx[i], o3.fx[i]) << i;
    ASSERT_EQ(o1.fy[i], o3.fy[i]) << i;
    ASSERT_EQ(o1.fz[i], o3.fz[i]) << i;
    ASSERT_EQ(o1.tz[i], o3.tz[i]) << i;
  }
  EXPECT_EQ(o1.hull_wrench[0].force, o3.hull_wrench[0].force);
  EXPECT_EQ(p1.history_size(), p3.history_size());
}

// A field large enough that the pair loop prefetches partners (some 8 000 prisms and up): the
// prefetch runs up to eight pairs ahead of each thread's range end, and the results are still
// those of any other split of the pairs (run under ASan in CI, so the lookahead stays in bounds).
TEST(ContactPipeline, LargeFieldPrefetchesPartnersAndKeepsItsResults) {
  const Field f = random_field(110, 5);  // 12 100 floes
  ice::ContactPipeline p1(f.shapes, f.mass, f.inertia, default_settings(), 1);
  ice::ContactPipeline p2(f.shapes, f.mass, f.inertia, default_settings(), 2);
  ASSERT_TRUE(p1.prefetches_partners());
  ice::ContactPipeline small(random_field(4, 5).shapes, std::vector<double>(16, 1000.0),
                             std::vector<core::Mat3>(16, core::Mat3::Identity() * 1000.0),
                             default_settings(), 1);
  EXPECT_FALSE(small.prefetches_partners());
  ice::ContactOutput o1, o2;
  for (int step = 0; step < 2; ++step) {
    p1.commit(f.soa(), {}, {}, 1e-3, &o1);
    p2.commit(f.soa(), {}, {}, 1e-3, &o2);
  }
  ASSERT_GT(o1.floe_floe_contacts, 5000u);
  EXPECT_EQ(o1.floe_floe_contacts, o2.floe_floe_contacts);
  for (std::size_t i = 0; i < f.x.size(); ++i) {  // bit for bit
    ASSERT_EQ(o1.fx[i], o2.fx[i]) << i;
    ASSERT_EQ(o1.fy[i], o2.fy[i]) << i;
    ASSERT_EQ(o1.tz[i], o2.tz[i]) << i;
  }
}

// A pair found apart along a cached axis is not tested again while the motion bound proves that
// its floes cannot have closed the gap (ice/support_motion_bound.hpp). A stick spinning about its
// centre sweeps its tip into a square that it never touched before: the bound must account for
// the rotation (about 2 cm per run at the tip), so that the contact starts in the very run in
// which the cold common plane finds it. A bound from the translation alone would keep the pair
// apart for ever.
TEST(ContactPipeline, MotionBoundKeepsApartOnlyPairsThatCannotHaveClosed) {
  const std::vector<core::ConvexPolyhedron> shapes{testing::box_shape(4.0, 0.4, 0.5),
                                                   testing::box_shape(2.0, 2.0, 0.5)};
  ice::ContactPipeline p(shapes, {1000.0, 1000.0},
                         {core::Mat3::Identity() * 1000.0, core::Mat3::Identity() * 1000.0},
                         default_settings());
  std::vector<double> x{0.0, 2.8}, y{0.0, 0.0}, z{0.0, 0.0}, qw(2), qx{0.0, 0.0}, qy{0.0, 0.0},
      qz(2), zero{0.0, 0.0};
  const ice::FloeSoA f{x, y, z, qw, qx, qy, qz, zero, zero, zero, zero, zero, zero};
  int first_contact = -1;
  for (int run = 0; run < 200 && first_contact < 0; ++run) {
    // The stick turns from along y towards the square by 0.01 rad per run; the square stays.
    const core::Quat q(Eigen::AngleAxisd(0.5 * std::numbers::pi - 0.01 * run, Vec3::UnitZ()));
    qw = {q.w(), 1.0};
    qz = {q.z(), 0.0};
    ice::ContactOutput o;
    p.commit(f, {}, {}, 1e-3, &o);
    // No contact yet, so no warm start: the pipeline's common plane is the cold one.
    const bool touching = p.probe_pair(f, 0, 1).in_contact;
    ASSERT_EQ(o.floe_floe_contacts, touching ? 1u : 0u) << "run " << run;
    if (touching) first_contact = run;
  }
  // The tip's corner (2.01 m out) reaches the square's face at x = 1.8 m after about a hundred
  // runs (at 32 degrees from the x axis).
  EXPECT_GT(first_contact, 50);
  // Most runs before it were decided by the bound alone.
  EXPECT_GT(p.timers().pairs_apart_by_bound, 30u);
}

// The pipeline poses floes from its packed copy of the shapes: it must give the very bits that
// ConvexPolyhedron::transform_into gives (results may not depend on where the data lives).
TEST(ContactPipeline, PackedPosingIsBitIdenticalToTransformInto) {
  Field f = random_field(4, 11);
  f.shapes[3] = core::ConvexPolyhedron::from_points(
      {Vec3(0, 0, 0), Vec3(1.2, 0, 0.1), Vec3(0, 1.1, 0), Vec3(0.2, 0.3, 0.9), Vec3(1, 1, 0.5)});
  testing::Rng rng(4);
  for (std::size_t i = 0; i < f.x.size(); ++i) {  // tilted and turned, off unit length
    const core::Quat q = core::Quat(Eigen::AngleAxisd(rng.uniform(0, 6.3), Vec3::UnitZ())) *
                         core::Quat(Eigen::AngleAxisd(rng.uniform(-0.3, 0.3), Vec3::UnitX()));
    f.qw[i] = 1.001 * q.w();
    f.qx[i] = 1.001 * q.x();
    f.qy[i] = 1.001 * q.y();
    f.qz[i] = 1.001 * q.z();
  }
  const ice::ContactPipeline p(f.shapes, f.mass, f.inertia, default_settings());
  // The prisms take the compact layout (ring as (x, y), side normals as (x, y, offset)), the
  // general polyhedron the full one: both are compared below.
  for (std::size_t i = 0; i < f.x.size(); ++i)
    EXPECT_EQ(ice::ContactPipeline::packs_as_prism(f.shapes[i]), i != 3) << i;
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    core::PosedPolyhedron a, b;
    p.pose_floe(f.soa(), i, a);
    f.shapes[i].transform_into(f.soa().pose(i), b);
    ASSERT_EQ(a.num_vertices, b.num_vertices);
    ASSERT_EQ(a.num_faces, b.num_faces);
    ASSERT_EQ(a.num_edge_dirs, b.num_edge_dirs);
    ASSERT_EQ(a.ring_vertices, b.ring_vertices);
    ASSERT_EQ(a.prism_sides, b.prism_sides);
    for (int k = 0; k < a.num_vertices; ++k) {
      ASSERT_EQ(a.x[k], b.x[k]);
      ASSERT_EQ(a.y[k], b.y[k]);
      ASSERT_EQ(a.z[k], b.z[k]);
    }
    for (int k = 0; k < a.num_faces; ++k) {
      ASSERT_EQ(a.face_normal[k], b.face_normal[k]);
      ASSERT_EQ(a.face_offset[k], b.face_offset[k]);
    }
    for (int k = 0; k < a.num_edge_dirs; ++k) ASSERT_EQ(a.edge_dir[k], b.edge_dir[k]);
    ASSERT_EQ(a.centre, b.centre);
    ASSERT_EQ(a.extrude, b.extrude);
  }
}

TEST(ContactPipeline, EvaluateLeavesHistoryAloneAndCommitTracksPairs) {
  const Field f = random_field(6, 3);
  ice::ContactPipeline p(f.shapes, f.mass, f.inertia, default_settings());
  ice::ContactOutput a, b;
  p.evaluate(f.soa(), {}, {}, 0.0, a);
  EXPECT_EQ(p.history_size(), 0u);
  p.evaluate(f.soa(), {}, {}, 1e-3, b);
  EXPECT_EQ(p.history_size(), 0u);
  ASSERT_GT(a.floe_floe_contacts, 5u);
  p.commit(f.soa(), {}, {}, 1e-3);
  EXPECT_EQ(p.history_size(), a.floe_floe_contacts);
  // Repeated trial evaluations give identical answers (the history did not move).
  p.evaluate(f.soa(), {}, {}, 5e-4, a);
  p.evaluate(f.soa(), {}, {}, 5e-4, b);
  for (std::size_t i = 0; i < f.x.size(); ++i) ASSERT_EQ(a.fx[i], b.fx[i]);
  // Move every floe far apart: the next commit drops all pairs.
  Field apart = f;
  for (std::size_t i = 0; i < apart.x.size(); ++i) apart.x[i] = 100.0 * static_cast<double>(i);
  p.commit(apart.soa(), {}, {}, 1e-3);
  EXPECT_EQ(p.history_size(), 0u);
  EXPECT_EQ(p.committed_output().floe_floe_contacts, 0u);
}

TEST(ContactPipeline, TangentialHistoryIsCommittedAndWarmStartsTheSpring) {
  // A floe sliding slowly on a horizontal panel under a fixed overlap: the tangential force grows
  // by k_ts v dt per committed step until the Coulomb cap (Hopkins' incremental spring).
  ice::ViscoelasticPlasticParams vp;
  vp.normal_damping_n_s_m = 0.0;
  vp.tangential_stiffness_n_m = 1e6;
  vp.friction = 0.5;
  ice::ContactSettings s;
  s.ice_hull = ice::ViscoelasticPlasticLaw{vp};
  const double m = 1800;
  ice::ContactPipeline p({testing::box_shape(2, 2, 0.5)}, {m}, {core::Mat3::Identity() * 600.0}, s);
  p.add_hull(core::TriangleMesh({{-50, -50, 0}, {100, -50, 0}, {-50, 100, 0}}, {{0, 1, 2}}));
  const std::vector<core::Pose> hp(1);
  const std::vector<core::Twist> ht(1);
  const double d = 1e-3, v = 0.01, dt = 1e-3;
  std::vector<double> x{0}, y{0}, z{0.25 - d}, qw{1}, zero{0}, vx{v};
  const ice::FloeSoA f{x, y, z, qw, zero, zero, zero, vx, zero, zero, zero, zero, zero};
  ice::ContactOutput o;
  const double fn = vp.normal_stiffness_n_m * d;
  for (int k = 1; k <= 20; ++k) {
    p.commit(f, hp, ht, dt, &o);
    const double expected = std::min(vp.tangential_stiffness_n_m * v * dt * k, 0.5 * fn);
    EXPECT_NEAR(-o.fx[0], expected, 1e-9 * fn) << "step " << k;
    // A trial stage half a step on sees the committed spring plus half an increment.
    p.evaluate(f, hp, ht, 0.5 * dt, o);
    const double trial = std::min(vp.tangential_stiffness_n_m * v * dt * (k + 0.5), 0.5 * fn);
    EXPECT_NEAR(-o.fx[0], trial, 1e-9 * fn) << "step " << k;
  }
}

// A flat square of hull, 40 m x 40 m, meshed as n x n squares of two triangles each.
core::TriangleMesh flat_hull(int n) {
  std::vector<Vec3> v;
  std::vector<core::TriangleMesh::Triangle> t;
  const double h = 40.0 / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.emplace_back(-20.0 + h * i, -20.0 + h * j, 0.0);
  const auto id = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return core::TriangleMesh(std::move(v), std::move(t));
}

// The force on a floe pressed into a flat hull does not depend on how the hull is meshed: each
// touching panel's spring and dashpot get its share A_i / sum A of the floe's contact area, so a
// box floe 1 mm into the plane meets k_ns d (+ damping) whether it touches 2 triangles or 30
// (to 1e-9: only the area sums' rounding differs). Without the share the force was 2x, 6x and
// 10x k_ns d on the 1 x 1, 4 x 4 and 20 x 20 meshes, and the stable step did not know it.
// The same holds for a restitution (each panel's dashpot 2 zeta sqrt(k_i m s_i) sums to
// 2 zeta sqrt(K m)) and for the area-scaled spring of a yield overlap (s_c A_i / d_y sums to
// s_c A / d_y, A = 6 m^2 the box's face).
TEST(ContactPipeline, HullForceDoesNotDependOnTheMeshing) {
  const double d = 1e-3, m = 1800.0;
  ice::ViscoelasticPlasticParams fixed;
  fixed.normal_damping_n_s_m = 1e4;
  fixed.compressive_strength_pa = 1e9;  // elastic here
  ice::ViscoelasticPlasticParams with_e = fixed;
  with_e.set_restitution(0.3);
  ice::ViscoelasticPlasticParams area = with_e;
  area.yield_overlap_m = 100.0;  // s_c A / d_y = 6e7 N/m > k_ns: the area term rules
  const double zeta = with_e.damping_ratio;
  const double k_area = 1e9 * 6.0 / 100.0;
  const std::vector<std::pair<ice::ViscoelasticPlasticParams, double>> cases{
      {fixed, 1e7 * d + 1e4 * 0.02},
      {with_e, 1e7 * d + 2.0 * zeta * std::sqrt(1e7 * m) * 0.02},
      {area, k_area * d + 2.0 * zeta * std::sqrt(k_area * m) * 0.02}};
  const core::Quat q(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  std::vector<double> x{0.7}, y{-0.4}, z{0.25 - d}, qw{q.w()}, qz{q.z()}, zero{0}, vz{-0.02};
  const ice::FloeSoA f{x, y, z, qw, zero, zero, qz, zero, zero, vz, zero, zero, zero};
  const std::vector<core::Pose> hp(1);
  const std::vector<core::Twist> ht(1);
  for (const auto& [vp, expected] : cases) {
    ice::ContactSettings s;
    s.ice_hull = ice::ViscoelasticPlasticLaw{vp};
    for (const int n : {1, 4, 20}) {
      ice::ContactPipeline p({testing::box_shape(3, 2, 0.5)}, {m}, {core::Mat3::Identity() * 600.0},
                             s);
      p.add_hull(flat_hull(n));
      ice::ContactOutput o;
      p.evaluate(f, hp, ht, 1e-3, o);
      EXPECT_NEAR(o.fz[0], expected, 1e-9 * expected)
          << n << " x " << n << " squares, e " << vp.restitution << ", d_y " << vp.yield_overlap_m;
      if (n == 20) {
        EXPECT_GT(o.floe_hull_contacts, 8u);  // the floe does span many panels
      }
    }
  }
}

TEST(ContactPipeline, StableStepFollowsTheLightestFloeAndTheHull) {
  const Field f = random_field(3, 5);
  ice::ContactSettings s;
  ice::ViscoelasticPlasticParams stiff;
  stiff.normal_stiffness_n_m = 1e8;  // a hull law 10x stiffer than the ice-ice default
  s.ice_hull = ice::ViscoelasticPlasticLaw{stiff};
  ice::ContactPipeline p(f.shapes, f.mass, f.inertia, s);
  const double m = *std::min_element(f.mass.begin(), f.mass.end());
  std::string why;
  const double c = 1e5;
  // Belytschko, Liu & Moran (2000) sec. 6.2, safety factor 0.2.
  auto crit = [&](double k, double me) {
    const double w = std::sqrt(k / me), z = c / (2 * std::sqrt(k * me));
    return 0.2 * 2.0 / w * (std::sqrt(1 + z * z) - z);
  };
  // Ice-ice: the lightest floe against an equal one, m_eff = m / 2.
  EXPECT_NEAR(p.stable_step_s(&why), crit(1e7, m / 2), 1e-15);
  EXPECT_NE(why.find("ice-ice"), std::string::npos) << why;
  p.add_hull(core::TriangleMesh({{-50, -50, 0}, {100, -50, 0}, {-50, 100, 0}}, {{0, 1, 2}}));
  // Against the immovable hull m_eff = m, but the stiffer law wins here.
  ASSERT_LT(crit(1e8, m), crit(1e7, m / 2));
  EXPECT_NEAR(p.stable_step_s(&why), crit(1e8, m), 1e-15);
  EXPECT_NE(why.find("ice-hull"), std::string::npos) << why;
}

// With a restitution the dashpot is 2 zeta sqrt(k m_eff) for the pair the limit is about: the
// damped factor sqrt(1 + zeta^2) - zeta is then the same for every floe.
TEST(ContactPipeline, StableStepWithRestitutionUsesTheLightestPairsDashpot) {
  const Field f = random_field(3, 5);
  ice::ContactSettings s;
  ice::ViscoelasticPlasticParams vp;
  vp.set_restitution(0.4);
  s.ice_ice = ice::ViscoelasticPlasticLaw{vp};
  ice::ContactPipeline p(f.shapes, f.mass, f.inertia, s);
  const double m = *std::min_element(f.mass.begin(), f.mass.end());
  const double z = vp.damping_ratio, w = std::sqrt(1e7 / (m / 2));
  EXPECT_NEAR(z, 0.3555, 1e-3);  // e = 0.4 (table in docs/contact.md)
  EXPECT_NEAR(p.stable_step_s(nullptr), 0.2 * 2.0 / w * (std::sqrt(1 + z * z) - z), 1e-15);
}

// With a yield overlap the spring of a contact is up to s_c A_max / d_y, A_max half the floe's
// surface area (no plane section of a convex body is larger): the limit is the floe with the
// largest A_max / m, not necessarily the lightest, and the hull (m_eff = m) can set it.
TEST(ContactPipeline, StableStepWithAYieldOverlapFollowsTheLargestContactArea) {
  const Field f = random_field(4, 7);
  ice::ContactSettings s;
  ice::ViscoelasticPlasticParams vp;
  vp.set_restitution(0.4);
  vp.yield_overlap_m = 0.05;
  ice::ViscoelasticPlasticParams hull = vp;
  hull.yield_overlap_m = 0.01;  // five times stiffer: against the hull (m_eff = m) it rules
  s.ice_ice = ice::ViscoelasticPlasticLaw{vp};
  s.ice_hull = ice::ViscoelasticPlasticLaw{hull};
  ice::ContactPipeline p(f.shapes, f.mass, f.inertia, s);
  const double z = vp.damping_ratio, factor = std::sqrt(1 + z * z) - z;
  double expected = 1e300, expected_hull = 1e300;
  for (std::size_t i = 0; i < f.shapes.size(); ++i) {
    // A prism's surface: two faces of area A plus the sides, perimeter x thickness.
    const auto& v = f.shapes[i].vertices();
    const int n = f.shapes[i].prism_sides();
    ASSERT_GT(n, 2);
    double plan = 0.0, perimeter = 0.0;
    for (int k = 0; k < n; ++k) {
      const Vec3& a = v[k];
      const Vec3& b = v[(k + 1) % n];
      plan += 0.5 * (a.x() * b.y() - b.x() * a.y());
      perimeter += (b - a).norm();
    }
    const double h = f.shapes[i].prism_z_top_m() - f.shapes[i].prism_z_bottom_m();
    EXPECT_NEAR(f.shapes[i].surface_area_m2(), 2.0 * plan + perimeter * h, 1e-9);
    const double a_max = plan + 0.5 * perimeter * h;
    const double k = std::max(1e7, 2e6 * a_max / 0.05), k_h = std::max(1e7, 2e6 * a_max / 0.01);
    expected = std::min(expected, 0.2 * 2.0 / std::sqrt(k / (0.5 * f.mass[i])) * factor);
    expected_hull = std::min(expected_hull, 0.2 * 2.0 / std::sqrt(k_h / f.mass[i]) * factor);
  }
  std::string why;
  EXPECT_NEAR(p.stable_step_s(&why), expected, 1e-12 * expected);
  EXPECT_NE(why.find("ice-ice"), std::string::npos) << why;
  // The yield overlap does stiffen these floes: the fixed k_ns alone allowed a longer step.
  ice::ContactSettings plain;
  ice::ViscoelasticPlasticParams no_dy = vp;
  no_dy.yield_overlap_m = 0.0;
  plain.ice_ice = ice::ViscoelasticPlasticLaw{no_dy};
  EXPECT_LT(expected,
            0.5 * ice::ContactPipeline(f.shapes, f.mass, f.inertia, plain).stable_step_s(nullptr));
  p.add_hull(core::TriangleMesh({{-50, -50, 0}, {100, -50, 0}, {-50, 100, 0}}, {{0, 1, 2}}));
  ASSERT_LT(expected_hull, expected);
  EXPECT_NEAR(p.stable_step_s(&why), expected_hull, 1e-12 * expected_hull);
  EXPECT_NE(why.find("ice-hull"), std::string::npos) << why;
}

core::ParamReader reader_of(const std::string& text) {
  auto src = std::make_shared<core::ParamSource>();
  src->file_name = "scenario.yaml";
  return core::ParamReader(YAML::Load(text), src, YAML::Node(YAML::NodeType::Map));
}

TEST(ContactSettings, ReadsPerPairLawsAndNamesBadKeys) {
  const core::ParamReader r = reader_of(
      "contact:\n"
      "  ice_ice: {law: hertz_mindlin, youngs_modulus: [2e9, 3e9], poisson_ratio: 0.33,\n"
      "            restitution: 0.2, friction: 0.1}\n"
      "  ice_hull: {law: viscoelastic_plastic, normal_stiffness: 2e7, friction: 0.131}\n"
      "  safety_factor: 0.1\n");
  const ice::ContactSettings s = ice::read_contact_settings(r.child("contact"));
  ASSERT_EQ(ice::law_name(s.ice_ice), "hertz_mindlin");
  const auto& hm = std::get<ice::HertzMindlinLaw>(s.ice_ice).params;
  EXPECT_EQ(hm.youngs_modulus_a_pa, 2e9);
  EXPECT_EQ(hm.youngs_modulus_b_pa, 3e9);
  EXPECT_EQ(hm.poisson_ratio_b, 0.33);
  EXPECT_EQ(hm.restitution, 0.2);
  const auto& vp = std::get<ice::ViscoelasticPlasticLaw>(s.ice_hull).params;
  EXPECT_EQ(vp.normal_stiffness_n_m, 2e7);
  EXPECT_EQ(vp.friction, 0.131);
  EXPECT_EQ(vp.normal_damping_n_s_m, 1e5);  // default
  EXPECT_EQ(s.stable_step.safety_factor, 0.1);

  const core::ParamReader bad = reader_of("contact:\n  ice_hull: {normal_stiffness: -1}\n");
  try {
    ice::read_contact_settings(bad.child("contact"));
    FAIL() << "expected InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("contact.ice_hull.normal_stiffness"), std::string::npos)
        << e.what();
  }
  const core::ParamReader with_e =
      reader_of("contact:\n  ice_ice: {law: viscoelastic_plastic, restitution: 0.4}\n");
  const ice::ContactSettings se = ice::read_contact_settings(with_e.child("contact"));
  const auto& ve = std::get<ice::ViscoelasticPlasticLaw>(se.ice_ice).params;
  EXPECT_EQ(ve.restitution, 0.4);
  EXPECT_NEAR(ice::no_attraction_restitution(ve.damping_ratio), 0.4, 1e-12);
  const core::ParamReader with_dy =
      reader_of("contact:\n  ice_hull: {law: viscoelastic_plastic, yield_overlap: 0.05}\n");
  const ice::ContactSettings sd = ice::read_contact_settings(with_dy.child("contact"));
  EXPECT_EQ(std::get<ice::ViscoelasticPlasticLaw>(sd.ice_hull).params.yield_overlap_m, 0.05);
  try {
    ice::read_contact_settings(
        reader_of("contact:\n  ice_hull: {yield_overlap: -1}\n").child("contact"));
    FAIL() << "expected InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("contact.ice_hull.yield_overlap"), std::string::npos)
        << e.what();
  }
  for (const char* text : {"contact:\n  ice_ice: {restitution: 0.4, normal_damping: 1e5}\n",
                           "contact:\n  ice_ice: {restitution: 0.1}\n"}) {
    try {
      ice::read_contact_settings(reader_of(text).child("contact"));
      FAIL() << "expected InputError for " << text;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("scenario.yaml:2:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("contact.ice_ice.restitution"), std::string::npos)
          << e.what();
    }
  }
  const core::ParamReader bad_law = reader_of("contact:\n  ice_ice: {law: elastic}\n");
  EXPECT_THROW(ice::read_contact_settings(bad_law.child("contact")), core::InputError);
}

TEST(HullContactModel, TriangleGridFindsExactlyTheOverlappingTriangles) {
  // A random triangle soup of 2000 triangles in a 40 m box against random query boxes.
  testing::Rng rng(11);
  std::vector<Vec3> v;
  std::vector<core::TriangleMesh::Triangle> t;
  for (std::uint32_t k = 0; k < 2000; ++k) {
    const Vec3 c(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-5, 5));
    for (int j = 0; j < 3; ++j)
      v.push_back(c + Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
    t.push_back({3 * k, 3 * k + 1, 3 * k + 2});
  }
  const core::TriangleMesh mesh(v, t);
  const ice::HullContactModel hull(mesh);
  std::vector<std::uint32_t> out, stamp(mesh.triangle_count(), 0);
  std::uint32_t sv = 0;
  for (int q = 0; q < 200; ++q) {
    const Vec3 c(rng.uniform(-25, 25), rng.uniform(-25, 25), rng.uniform(-7, 7));
    const Vec3 r = Vec3::Constant(rng.uniform(0.1, 4));
    out.clear();
    hull.query(c - r, c + r, out, stamp, ++sv);
    std::vector<std::uint32_t> brute;
    for (std::uint32_t k = 0; k < mesh.triangle_count(); ++k) {
      Vec3 lo = v[3 * k], hi = v[3 * k];
      for (int j = 1; j < 3; ++j) {
        lo = lo.cwiseMin(v[3 * k + j]);
        hi = hi.cwiseMax(v[3 * k + j]);
      }
      if ((lo.array() <= (c + r).array()).all() && (hi.array() >= (c - r).array()).all())
        brute.push_back(k);
    }
    ASSERT_EQ(out, brute) << "query " << q;
  }
}

}  // namespace
}  // namespace icesim
