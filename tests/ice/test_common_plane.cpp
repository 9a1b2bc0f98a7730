// Common-plane detection: depth and normal against libccd's GJK+EPA penetration on random prism
// pairs, separation, warm versus cold start, exact areas, and the body-versus-triangle case.
#include <ccd/ccd.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/convex_polyhedron.hpp"
#include "core/errors.hpp"
#include "core/polygon.hpp"
#include "ice/common_plane.hpp"
#include "tests/ice/random_shapes.hpp"

namespace icesim::ice {
namespace {

using core::ConvexPolyhedron;
using core::Pose;
using core::PosedPolyhedron;
using core::Vec3;

void ccd_support(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto* p = static_cast<const PosedPolyhedron*>(obj);
  const Vec3 d(ccdVec3X(dir), ccdVec3Y(dir), ccdVec3Z(dir));
  int best = 0;
  double bs = -1e300;
  for (int i = 0; i < p->num_vertices; ++i) {
    const double s = d.dot(p->vertex(i));
    if (s > bs) {
      bs = s;
      best = i;
    }
  }
  ccdVec3Set(out, p->x[best], p->y[best], p->z[best]);
}

void ccd_center(const void* obj, ccd_vec3_t* c) {
  const auto* p = static_cast<const PosedPolyhedron*>(obj);
  ccdVec3Set(c, p->centre.x(), p->centre.y(), p->centre.z());
}

ccd_t make_ccd() {
  ccd_t c;
  CCD_INIT(&c);
  c.support1 = ccd_support;
  c.support2 = ccd_support;
  c.center1 = ccd_center;
  c.center2 = ccd_center;
  c.max_iterations = 1000;
  c.epa_tolerance = 1e-12;
  c.dist_tolerance = 1e-12;
  return c;
}

struct Pair {
  ConvexPolyhedron a, b;
  Pose pa, pb;
  PosedPolyhedron wa, wb;
};

// B placed along a random direction at the touching distance (found by bisection with libccd's GJK
// intersection test, independent of the code under test) minus `overlap` (plus if negative).
Pair make_pair(testing::Rng& rng, double overlap) {
  Pair p{testing::random_prism(rng), testing::random_prism(rng), {}, {}, {}, {}};
  p.pa.orientation = rng.rotation();
  p.pa.position = Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-1, 1));
  p.pb.orientation = rng.rotation();
  p.a.transform_into(p.pa, p.wa);
  const Vec3 u = rng.unit_vector();
  const ccd_t c = make_ccd();
  const auto place = [&](double s) {
    // Put B's centre at A's centre + s u.
    p.pb.position = Vec3::Zero();
    p.b.transform_into(p.pb, p.wb);
    p.pb.position = p.wa.centre + s * u - p.wb.centre;
    p.b.transform_into(p.pb, p.wb);
  };
  double lo = 0.0, hi = p.a.bounding_radius_m() + p.b.bounding_radius_m() + 1e-6;
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    place(mid);
    (ccdGJKIntersect(&p.wa, &p.wb, &c) ? lo : hi) = mid;
  }
  place(lo - overlap);
  return p;
}

// EPA on these well-conditioned shapes converges to about 1e-9 m (its tolerance is relative to
// the polytope distances, and the expansion stops on the plane it can no longer improve); our
// answer is exact up to round-off, so a 1e-7 m band (1e-7 of the ~1 m body size) is a real test.
constexpr double kDepthTol = 1e-7;

TEST(CommonPlane, DepthAndNormalAgreeWithLibccdEpaOn300RandomPrismPairs) {
  testing::Rng rng(20241214);
  const ccd_t c = make_ccd();
  double max_err = 0.0, min_dot = 1.0;
  int compared = 0;
  for (int k = 0; k < 300; ++k) {
    const double overlap = rng.uniform(0.002, 0.05);
    Pair p = make_pair(rng, overlap);
    ccd_real_t depth;
    ccd_vec3_t dir, pos;
    ASSERT_EQ(ccdGJKPenetration(&p.wa, &p.wb, &c, &depth, &dir, &pos), 0) << "pair " << k;
    const CommonPlaneResult r = common_plane(p.wa, p.wb);
    ASSERT_TRUE(r.in_contact) << "pair " << k;
    const double err = std::abs(r.depth_m - depth);
    max_err = std::max(max_err, err);
    EXPECT_LT(err, kDepthTol) << "pair " << k << " depth " << r.depth_m << " vs " << depth;
    // EPA's direction is the minimum-translation direction: B moves by depth * dir to touch.
    const Vec3 d(ccdVec3X(&dir), ccdVec3Y(&dir), ccdVec3Z(&dir));
    const double dot = r.normal.dot(d.normalized());
    min_dot = std::min(min_dot, dot);
    EXPECT_GT(dot, 1.0 - 1e-6) << "pair " << k;
    EXPECT_LE(r.depth_m, overlap + 1e-9);  // the MTD never exceeds the placing translation
    EXPECT_GE(r.area_m2, 0.0);
    ++compared;
  }
  EXPECT_EQ(compared, 300);
  std::printf("[ measured ] max |d - d_EPA| = %.3g m, min n.n_EPA = %.12f\n", max_err, min_dot);
}

TEST(CommonPlane, SeparatedPairsReportNoContact) {
  testing::Rng rng(7);
  const ccd_t c = make_ccd();
  for (int k = 0; k < 200; ++k) {
    Pair p = make_pair(rng, -rng.uniform(1e-4, 0.05));
    ASSERT_FALSE(ccdGJKIntersect(&p.wa, &p.wb, &c));
    EXPECT_FALSE(common_plane(p.wa, p.wb).in_contact) << "pair " << k;
  }
}

TEST(CommonPlane, WarmStartedPairThatSeparatesReportsNoContact) {
  // A contact followed by a step that opens a gap: warm-started from the last contact normal.
  testing::Rng rng(8);
  const ccd_t c = make_ccd();
  for (int k = 0; k < 200; ++k) {
    Pair p = make_pair(rng, rng.uniform(1e-4, 0.01));
    const CommonPlaneResult prev = common_plane(p.wa, p.wb);
    ASSERT_TRUE(prev.in_contact);
    // Moving B along the normal by more than the depth opens a gap of the excess.
    p.pb.position += (prev.depth_m + rng.uniform(1e-5, 1e-3)) * prev.normal;
    p.b.transform_into(p.pb, p.wb);
    ASSERT_FALSE(ccdGJKIntersect(&p.wa, &p.wb, &c));
    EXPECT_FALSE(common_plane(p.wa, p.wb, &prev.normal).in_contact) << "pair " << k;
  }
}

TEST(CommonPlane, WarmStartAgreesWithColdStartAfterASmallMotion) {
  testing::Rng rng(99);
  int agreed = 0, switched = 0;
  for (int k = 0; k < 200; ++k) {
    Pair p = make_pair(rng, rng.uniform(0.005, 0.05));
    const CommonPlaneResult prev = common_plane(p.wa, p.wb);
    ASSERT_TRUE(prev.in_contact);
    // One step of relative motion: ~1 mm and ~1 mrad.
    p.pb.position += 1e-3 * rng.unit_vector();
    p.pb.orientation = (Eigen::AngleAxisd(1e-3, rng.unit_vector()) * p.pb.orientation).normalized();
    p.b.transform_into(p.pb, p.wb);
    const CommonPlaneResult cold = common_plane(p.wa, p.wb);
    const CommonPlaneResult warm = common_plane(p.wa, p.wb, &prev.normal);
    ASSERT_EQ(cold.in_contact, warm.in_contact) << "pair " << k;
    if (!cold.in_contact) continue;
    const double cone = CommonPlaneOptions{}.warm_cone_cos;
    if (cold.normal.dot(prev.normal) < cone) {
      // The global minimum jumped to another branch (a tie between two faces was crossed, e.g. a
      // corner equally deep in two directions). Warm start stays on the continuous branch, as
      // FCP does; its depth is then no smaller than the global one.
      EXPECT_GE(warm.depth_m, cold.depth_m - 1e-12) << "pair " << k;
      EXPECT_GE(warm.normal.dot(prev.normal), cone) << "pair " << k;
      ++switched;
      continue;
    }
    // Otherwise the warm candidates contain the global optimum: identical results.
    EXPECT_NEAR(warm.depth_m, cold.depth_m, 1e-12) << "pair " << k;
    EXPECT_GT(warm.normal.dot(cold.normal), 1.0 - 1e-12) << "pair " << k;
    EXPECT_NEAR(warm.area_m2, cold.area_m2, 1e-9) << "pair " << k;
    EXPECT_LT((warm.point - cold.point).norm(), 1e-9) << "pair " << k;
    ++agreed;
  }
  std::printf("[ measured ] warm == cold on %d pairs, branch switches %d\n", agreed, switched);
  EXPECT_LE(switched, 10);  // ties are rare: a 1 mm step crosses one in a few percent of pairs
  EXPECT_GT(agreed, 150);
}

// The prism fast paths (support values from the bottom ring plus the extrusion, sections cut by
// edge index) against the general path on the same bodies built as general polyhedra
// (from_points: no prism flag, so every vertex is searched and the edge list is walked). Level,
// slightly tilted (1 mrad, as floes on waves) and strongly tilted (0.4 rad) pairs, cold and warm
// starts. The fast paths hold for any orientation (the top ring is always the bottom ring moved by
// R (0, 0, h)), so there is no tilt threshold to fall back at; the strongly tilted set checks that.
TEST(CommonPlane, PrismFastPathsMatchTheGeneralPathAtAnyTilt) {
  testing::Rng rng(2024);
  int compared = 0, normal_ties = 0;
  double worst_depth = 0.0, worst_area = 0.0, worst_point = 0.0;
  for (const double tilt : {0.0, 1e-3, 0.4}) {
    for (int trial = 0; trial < 120; ++trial) {
      const ConvexPolyhedron pa = testing::random_prism(rng), pb = testing::random_prism(rng);
      const ConvexPolyhedron ga = ConvexPolyhedron::from_points(pa.vertices());
      const ConvexPolyhedron gb = ConvexPolyhedron::from_points(pb.vertices());
      ASSERT_GT(pa.prism_sides(), 0);
      ASSERT_EQ(ga.prism_sides(), 0);
      const auto tilted = [&] {
        const Vec3 axis(rng.uniform(-1, 1), rng.uniform(-1, 1), 0.0);
        return core::Quat(Eigen::AngleAxisd(rng.uniform(0, 6.3), Vec3::UnitZ())) *
               core::Quat(Eigen::AngleAxisd(tilt * rng.uniform(0.5, 1.0), axis.normalized()));
      };
      Pose posa, posb;
      posa.orientation = tilted();
      posb.orientation = tilted();
      const double phi = rng.uniform(0, 6.3);
      const double dist =
          0.8 * rng.uniform(0.5, 1.0) * (pa.bounding_radius_m() + pb.bounding_radius_m());
      posb.position = Vec3(dist * std::cos(phi), dist * std::sin(phi), rng.uniform(-0.2, 0.2));
      PosedPolyhedron fa, fb, sa, sb;
      pa.transform_into(posa, fa);
      pb.transform_into(posb, fb);
      ga.transform_into(posa, sa);
      gb.transform_into(posb, sb);
      ASSERT_LT(fa.ring_vertices, fa.num_vertices);
      ASSERT_EQ(sa.ring_vertices, sa.num_vertices);
      const CommonPlaneResult cold_fast = common_plane(fa, fb);
      const CommonPlaneResult cold_gen = common_plane(sa, sb);
      ASSERT_EQ(cold_fast.in_contact, cold_gen.in_contact);
      if (!cold_fast.in_contact) continue;
      // A warm start from a normal 0.1 rad off the cold one (a persisting contact).
      const Vec3 warm = (cold_gen.normal + 0.1 * cold_gen.normal.unitOrthogonal()).normalized();
      const CommonPlaneResult warm_fast = common_plane(fa, fb, &warm);
      const CommonPlaneResult warm_gen = common_plane(sa, sb, &warm);
      for (const auto& [f, g] : {std::pair{cold_fast, cold_gen}, std::pair{warm_fast, warm_gen}}) {
        ASSERT_EQ(f.in_contact, g.in_contact);
        if (!f.in_contact) continue;
        ++compared;
        // Round-off: support values of ~2 m coordinates summed in a different order, 1e-15 m.
        worst_depth = std::max(worst_depth, std::abs(f.depth_m - g.depth_m));
        if ((f.normal - g.normal).norm() > 1e-9) {
          ++normal_ties;  // another candidate with the same gap (a tie) won by round-off
          continue;
        }
        worst_area =
            std::max(worst_area, std::abs(f.area_m2 - g.area_m2) / std::max(g.area_m2, 1e-6));
        worst_point = std::max(worst_point, (f.point - g.point).norm());
      }
    }
  }
  std::printf("[ measured ] %d contacts: depth %.2e m, area %.2e rel, point %.2e m, ties %d\n",
              compared, worst_depth, worst_area, worst_point, normal_ties);
  EXPECT_GT(compared, 300);
  EXPECT_LT(worst_depth, 1e-12);  // 1000 x the round-off of the support values
  // The same section polygons up to round-off; a section vertex moves by round-off / sin(angle
  // between edge and plane), so allow 1e-9 (relative area) and 1e-9 m (point).
  EXPECT_LT(worst_area, 1e-9);
  EXPECT_LT(worst_point, 1e-9);
  EXPECT_LE(normal_ties, 3);
}

// The warm search in the order docs/contact.md gives, one candidate at a time with the posed
// bodies' own support functions: the reference for the batched search of common_plane.
struct SequentialSearch {
  bool separated = false;
  Vec3 normal = Vec3::UnitX();
  double gap = -1e300;
  // Takes candidate n with gap g; true if it separates the bodies (the search ends).
  bool take(const Vec3& n, double g) {
    if (g > gap) {
      gap = g;
      normal = n;
    }
    return separated = g > 0.0;
  }
};

// Replaces p's bodies by general polyhedra, hulls of 24 points on a 1.5 m sphere (44 faces), with
// B's centre at a distance in [lo, hi] from A's in a random direction.
void make_sphere_hull_pair(testing::Rng& rng, double lo, double hi, Pair& p) {
  std::vector<Vec3> pts_a, pts_b;
  for (int k = 0; k < 24; ++k) pts_a.push_back(1.5 * rng.unit_vector());
  for (int k = 0; k < 24; ++k) pts_b.push_back(1.5 * rng.unit_vector());
  p.a = ConvexPolyhedron::from_points(pts_a);
  p.b = ConvexPolyhedron::from_points(pts_b);
  p.pb.position = p.pa.position + rng.uniform(lo, hi) * rng.unit_vector();
  p.a.transform_into(p.pa, p.wa);
  p.b.transform_into(p.pb, p.wb);
}
SequentialSearch sequential_warm_search(const PosedPolyhedron& a, const PosedPolyhedron& b,
                                        const Vec3& warm, double cone) {
  SequentialSearch s;
  const auto take = [&s](const Vec3& n, double g) { return s.take(n, g); };
  const Vec3 n0 = warm.normalized();
  if (take(n0, b.min_dot(n0) - a.max_dot(n0))) return s;
  for (int f = 0; f < a.num_faces; ++f) {
    const Vec3& n = a.face_normal[f];
    if (n.dot(n0) >= cone && take(n, b.min_dot(n) - a.face_offset[f])) return s;
  }
  for (int f = 0; f < b.num_faces; ++f) {
    const Vec3 n = -b.face_normal[f];
    if (n.dot(n0) >= cone && take(n, -b.face_offset[f] - a.max_dot(n))) return s;
  }
  const double band = std::sqrt(std::max(0.0, 1.0 - cone * cone));
  for (int i = 0; i < a.num_edge_dirs; ++i) {
    if (std::abs(a.edge_dir[i].dot(n0)) > band) continue;
    for (int j = 0; j < b.num_edge_dirs; ++j) {
      if (std::abs(b.edge_dir[j].dot(n0)) > band) continue;
      Vec3 n = a.edge_dir[i].cross(b.edge_dir[j]);
      const double len2 = n.squaredNorm();
      if (len2 < 1e-12) continue;
      const double c = n.dot(n0);
      if (c * c < cone * cone * len2) continue;
      if (c < 0.0) n = -n;
      n *= 1.0 / std::sqrt(len2);
      if (take(n, b.min_dot(n) - a.max_dot(n))) return s;
    }
  }
  return s;
}

// r found the reference's normal bit for bit, and when the reference separated, r is apart with
// the same gap.
void expect_same_search(const CommonPlaneResult& r, const SequentialSearch& ref, int trial) {
  ASSERT_EQ(r.normal.x(), ref.normal.x()) << trial;
  ASSERT_EQ(r.normal.y(), ref.normal.y()) << trial;
  ASSERT_EQ(r.normal.z(), ref.normal.z()) << trial;
  if (ref.separated) {
    ASSERT_FALSE(r.in_contact) << trial;
    ASSERT_EQ(r.depth_m, -ref.gap) << trial;
  }
}

// The cold search as it would run one candidate at a time: face normals of A, reversed face
// normals of B, then the edge pairs oriented by the centre-to-centre vector.
SequentialSearch sequential_cold_search(const PosedPolyhedron& a, const PosedPolyhedron& b) {
  SequentialSearch s;
  const auto take = [&s](const Vec3& n, double g) { return s.take(n, g); };
  for (int f = 0; f < a.num_faces; ++f) {
    if (take(a.face_normal[f], b.min_dot(a.face_normal[f]) - a.face_offset[f])) return s;
  }
  for (int f = 0; f < b.num_faces; ++f) {
    const Vec3 n = -b.face_normal[f];
    if (take(n, -b.face_offset[f] - a.max_dot(n))) return s;
  }
  const Vec3 ab = b.centre - a.centre;
  for (int i = 0; i < a.num_edge_dirs; ++i) {
    for (int j = 0; j < b.num_edge_dirs; ++j) {
      Vec3 n = a.edge_dir[i].cross(b.edge_dir[j]);
      const double len2 = n.squaredNorm();
      if (len2 < 1e-12) continue;
      if (n.dot(ab) < 0.0) n = -n;
      n *= 1.0 / std::sqrt(len2);
      if (take(n, b.min_dot(n) - a.max_dot(n))) return s;
    }
  }
  return s;
}

// The cold search, whose edge pairs are batched, gives the sequential one's normal and gap bit
// for bit: prisms touching or apart (edge-edge separations included: corners approaching at a
// slant), and general polyhedra, whose hundreds of edge pairs fill many batches.
TEST(CommonPlane, BatchedColdSearchEqualsTheSequentialSearchBitForBit) {
  testing::Rng rng(78);
  int contacts = 0, separated = 0, edge_separated = 0, large = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Pair p = make_pair(rng, rng.uniform(-0.05, 0.1));
    if (trial % 4 == 3) {
      make_sphere_hull_pair(rng, 2.6, 3.1, p);
      large += 1;
    }
    const SequentialSearch ref = sequential_cold_search(p.wa, p.wb);
    const CommonPlaneResult r = common_plane(p.wa, p.wb);
    ASSERT_NO_FATAL_FAILURE(expect_same_search(r, ref, trial));
    if (ref.separated) {
      ++separated;
      // Not a face normal of either body: an edge pair separated them.
      bool face = false;
      for (int f = 0; f < p.wa.num_faces; ++f) face = face || ref.normal == p.wa.face_normal[f];
      for (int f = 0; f < p.wb.num_faces; ++f) face = face || ref.normal == -p.wb.face_normal[f];
      edge_separated += face ? 0 : 1;
    } else {
      // In contact the depth comes from the section's support values, not the search's gap.
      ASSERT_NEAR(r.depth_m, -ref.gap, 1e-12);
      contacts += r.in_contact ? 1 : 0;
    }
  }
  EXPECT_GT(contacts, 150);
  EXPECT_GT(separated, 50);
  EXPECT_GT(edge_separated, 0);
  EXPECT_GT(large, 50);
  std::printf("[ measured ] cold search: %d contacts, %d separated (%d by an edge pair)\n",
              contacts, separated, edge_separated);
}

// The batched warm search gives the sequential one's normal and gap bit for bit: touching and
// separated pairs (the first separating candidate ends both), prisms and general polyhedra,
// the default cone and a half-space cone whose hundreds of candidates fill many batches.
TEST(CommonPlane, BatchedWarmSearchEqualsTheSequentialSearchBitForBit) {
  testing::Rng rng(77);
  int contacts = 0, separated = 0, large = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Pair p = make_pair(rng, rng.uniform(-0.05, 0.1));
    if (trial % 3 == 2) make_sphere_hull_pair(rng, 2.5, 3.2, p);
    const CommonPlaneResult cold = common_plane(p.wa, p.wb);
    for (const double cone : {0.9, 0.0}) {
      const Vec3 warm = (cold.normal + rng.uniform(0.0, 0.3) * rng.unit_vector()).normalized();
      const SequentialSearch ref = sequential_warm_search(p.wa, p.wb, warm, cone);
      const CommonPlaneResult r = common_plane(p.wa, p.wb, &warm, CommonPlaneOptions{cone});
      ASSERT_NO_FATAL_FAILURE(expect_same_search(r, ref, trial));
      if (ref.separated) {
        ++separated;
      } else {
        contacts += r.in_contact ? 1 : 0;
      }
      large += cone == 0.0 && p.wa.num_faces + p.wb.num_faces > 32 ? 1 : 0;
    }
  }
  // The trials cover both outcomes and searches of more than one batch (32 candidates).
  EXPECT_GT(contacts, 200);
  EXPECT_GT(separated, 50);
  EXPECT_GT(large, 50);
}

// Every bit of a result: the kernel copies must agree exactly, not to a tolerance.
bool same_bits(const CommonPlaneResult& x, const CommonPlaneResult& y) {
  const auto eq = [](double u, double v) {
    return std::bit_cast<std::uint64_t>(u) == std::bit_cast<std::uint64_t>(v);
  };
  const auto eq3 = [&](const Vec3& u, const Vec3& v) {
    return eq(u.x(), v.x()) && eq(u.y(), v.y()) && eq(u.z(), v.z());
  };
  return x.in_contact == y.in_contact && x.panel == y.panel && eq(x.depth_m, y.depth_m) &&
         eq(x.area_m2, y.area_m2) && eq(x.plane_offset_m, y.plane_offset_m) &&
         eq3(x.normal, y.normal) && eq3(x.point, y.point);
}

// The AVX copy of the kernels (used where the CPU has AVX) against the baseline copy: the same
// results bit for bit on cold and warm searches of touching, separated, prism and many-faced
// pairs, so a run does not depend on the machine it runs on.
TEST(CommonPlane, AvxKernelsEqualTheBaselineBitForBit) {
  ASSERT_TRUE(narrowphase_isa_available(NarrowphaseIsa::kBaseline));
  if (!narrowphase_isa_available(NarrowphaseIsa::kAvx)) GTEST_SKIP() << "this CPU has no AVX";
  EXPECT_EQ(narrowphase_isa(), NarrowphaseIsa::kAvx);  // the best available is the one in use
  testing::Rng rng(4711);
  int contacts = 0, compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Pair p = make_pair(rng, rng.uniform(-0.05, 0.1));
    if (trial % 3 == 2) make_sphere_hull_pair(rng, 2.5, 3.2, p);
    const CommonPlaneOptions options;
    const CommonPlaneResult cold =
        common_plane(p.wa, p.wb, nullptr, options, NarrowphaseIsa::kBaseline);
    const Vec3 warm = (cold.normal + rng.uniform(0.0, 0.3) * rng.unit_vector()).normalized();
    for (const Vec3* w : {static_cast<const Vec3*>(nullptr), &warm}) {
      const CommonPlaneResult base =
          common_plane(p.wa, p.wb, w, options, NarrowphaseIsa::kBaseline);
      const CommonPlaneResult avx = common_plane(p.wa, p.wb, w, options, NarrowphaseIsa::kAvx);
      ASSERT_TRUE(same_bits(base, avx)) << "trial " << trial << (w ? " warm" : " cold");
      // The default entry point is the AVX copy here.
      ASSERT_TRUE(same_bits(common_plane(p.wa, p.wb, w, options), avx)) << "trial " << trial;
      ++compared;
      contacts += base.in_contact ? 1 : 0;
    }
  }
  EXPECT_EQ(compared, 600);
  EXPECT_GT(contacts, 250);  // both outcomes, many of them contacts with sections and regions
  EXPECT_LT(contacts, 590);
  // A floe against hull triangles through its middle (the triangle path: section clipped to the
  // panel).
  int panel_contacts = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const ConvexPolyhedron floe = testing::random_prism(rng);
    Pose pose;
    pose.orientation = rng.rotation();
    PosedPolyhedron b;
    floe.transform_into(pose, b);
    const Vec3 c = b.centre + 0.3 * rng.unit_vector();
    const Vec3 t0 = c + 3.0 * rng.unit_vector(), t1 = c + 3.0 * rng.unit_vector(),
               t2 = c + 3.0 * rng.unit_vector();
    const CommonPlaneResult base =
        common_plane_triangle(t0, t1, t2, 5, b, NarrowphaseIsa::kBaseline);
    const CommonPlaneResult avx = common_plane_triangle(t0, t1, t2, 5, b, NarrowphaseIsa::kAvx);
    ASSERT_TRUE(same_bits(base, avx)) << "triangle trial " << trial;
    ASSERT_TRUE(same_bits(common_plane_triangle(t0, t1, t2, 5, b), avx)) << "trial " << trial;
    panel_contacts += base.in_contact ? 1 : 0;
  }
  EXPECT_GT(panel_contacts, 50);
}

using core::Polygon2;

// The largest distance from a point of p to the nearest point of q.
double farthest_from(const Polygon2& p, const Polygon2& q) {
  double worst = 0.0;
  for (const auto& a : p) {
    double best = 1e300;
    for (const auto& b : q) best = std::min(best, (a - b).norm());
    worst = std::max(worst, best);
  }
  return worst;
}

// A section as the common plane cuts a level floe side on: about a rectangle, 2 hu by 2 hw,
// centred at (cu, cw), turned by `angle`, each corner moved by up to `jitter`; counter-clockwise
// from the least (u, w) (hull order, as the sections are given), or from corner `start` if >= 0.
Polygon2 near_rectangle(testing::Rng& rng, double cu, double cw, double hu, double hw, double angle,
                        double jitter, int start = -1) {
  const double c = std::cos(angle), s = std::sin(angle);
  Polygon2 p;
  for (const auto& [x, y] :
       {std::pair{-hu, -hw}, std::pair{hu, -hw}, std::pair{hu, hw}, std::pair{-hu, hw}}) {
    p.emplace_back(cu + c * x - s * y + rng.uniform(-jitter, jitter),
                   cw + s * x + c * y + rng.uniform(-jitter, jitter));
  }
  size_t first = 0;
  for (size_t i = 1; i < 4; ++i) {
    if (p[i].x() < p[first].x() || (p[i].x() == p[first].x() && p[i].y() < p[first].y())) first = i;
  }
  if (start >= 0) first = static_cast<size_t>(start);
  std::rotate(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(first), p.end());
  return p;
}

// The contact region's near-rectangle path gives the general clip's region: the same polygon
// (every corner of one within 1e-9 m of a corner of the other), area and centroid, on pairs of
// floe-like sections (0.4-1.2 m by 4-12 m, 300 m from the origin as in a field, turned by up to
// 0.4 rad) overlapping, nested, crossing and apart. The path must apply to most overlapping pairs
// (else this tests nothing) and hand the others to the clip: lines crossing inside the region
// (pentagons), turns beyond 26.6 degrees, starts other than the hull's. Its results are the same
// bit for bit in both instruction sets.
TEST(CommonPlane, NearRectangleRegionIsTheClipsRegion) {
  testing::Rng rng(1717);
  int trials = 0, overlapping = 0, fast = 0, fast_overlapping = 0;
  double worst_corner = 0.0, worst_area = 0.0, worst_centroid = 0.0;
  for (int trial = 0; trial < 4000; ++trial) {
    const double cu = rng.uniform(-1.0, 1.0), cw = rng.uniform(-300.0, 300.0);
    const double max_angle = trial % 4 == 3 ? 0.8 : 0.2;
    const int start_a = trial % 5 == 4 ? rng.integer(0, 3) : -1;
    const double hu = rng.uniform(0.2, 0.6), hw = rng.uniform(2.0, 6.0);
    const double angle_a = rng.uniform(-max_angle, max_angle);
    const Polygon2 a = near_rectangle(rng, cu, cw, hu, hw, angle_a, 0.01, start_a);
    // B turned like A to within 0.01 rad (two floes of a level pack), or independently.
    const double angle_b =
        trial % 3 == 2 ? rng.uniform(-max_angle, max_angle) : angle_a + rng.uniform(-0.01, 0.01);
    const Polygon2 b =
        near_rectangle(rng, cu + rng.uniform(-0.8, 0.8), cw + rng.uniform(-10.0, 10.0),
                       rng.uniform(0.2, 0.6), rng.uniform(2.0, 6.0), angle_b, 0.01);
    bool used = false, unused = true;
    const Polygon2 clip =
        convex_polygon_intersection(a, b, false, unused, NarrowphaseIsa::kBaseline);
    ASSERT_FALSE(unused);
    const Polygon2 region =
        convex_polygon_intersection(a, b, true, used, NarrowphaseIsa::kBaseline);
    if (narrowphase_isa_available(NarrowphaseIsa::kAvx)) {
      bool used_avx = false;
      const Polygon2 avx = convex_polygon_intersection(a, b, true, used_avx, NarrowphaseIsa::kAvx);
      ASSERT_EQ(used_avx, used) << trial;
      ASSERT_EQ(avx.size(), region.size()) << trial;
      for (size_t i = 0; i < avx.size(); ++i) {
        ASSERT_EQ(std::bit_cast<std::uint64_t>(avx[i].x()),
                  std::bit_cast<std::uint64_t>(region[i].x()))
            << trial;
        ASSERT_EQ(std::bit_cast<std::uint64_t>(avx[i].y()),
                  std::bit_cast<std::uint64_t>(region[i].y()))
            << trial;
      }
    }
    ++trials;
    const double ref_area = clip.size() >= 3 ? core::signed_area(clip) : 0.0;
    const bool overlaps = ref_area > 1e-6;
    overlapping += overlaps ? 1 : 0;
    fast += used ? 1 : 0;
    if (!used) continue;
    ASSERT_TRUE(overlaps) << trial;  // the path takes only proper regions
    ++fast_overlapping;
    ASSERT_EQ(region.size(), 4u);
    worst_corner =
        std::max({worst_corner, farthest_from(region, clip), farthest_from(clip, region)});
    worst_area = std::max(worst_area, std::abs(core::signed_area(region) - ref_area));
    worst_centroid =
        std::max(worst_centroid, (core::centroid(region) - core::centroid(clip)).norm());
  }
  std::printf(
      "[ measured ] %d pairs, %d overlapping, %d by the near-rectangle path: corners "
      "%.2e m, area %.2e m^2, centroid %.2e m\n",
      trials, overlapping, fast, worst_corner, worst_area, worst_centroid);
  // Coordinates up to 300 m carry a round-off of 6e-14 m, and a corner is a crossing of two
  // lines at least 37 degrees apart: a few times that. The area moves by about the perimeter
  // (up to 26 m) times that, 2e-12 m^2, and the centroid by about the corners' round-off.
  // 1e-9 m, 1e-10 m^2 and 1e-9 m leave 50 to 10^4 times the measured values (5.7e-14 m,
  // 5.3e-14 m^2, 6.2e-14 m) and are far below any contact's scale.
  EXPECT_LT(worst_corner, 1e-9);
  EXPECT_LT(worst_area, 1e-10);
  EXPECT_LT(worst_centroid, 1e-9);
  EXPECT_GT(fast_overlapping, overlapping / 2);    // the path applies to most
  EXPECT_LT(fast_overlapping, overlapping - 100);  // and hands many to the clip
}

// In common_plane, the near-rectangle region changes nothing but the round-off of the area and
// the point: level and tilted boxes side by side (face contacts, whose sections are
// near-rectangles) and random prism pairs, cold and warm; the search, and so the normal and the
// depth, are the same bit for bit.
TEST(CommonPlane, NearRectangleRegionGivesTheClipsAreaAndPoint) {
  testing::Rng rng(99);
  CommonPlaneOptions with, without;
  without.near_rectangle_region = false;
  int contacts = 0;
  double worst_area = 0.0, worst_point = 0.0;
  const auto compare = [&](const PosedPolyhedron& a, const PosedPolyhedron& b, const Vec3* warm) {
    const CommonPlaneResult f = common_plane(a, b, warm, with);
    const CommonPlaneResult g = common_plane(a, b, warm, without);
    ASSERT_EQ(f.in_contact, g.in_contact);
    ASSERT_EQ(f.normal, g.normal);
    ASSERT_EQ(f.depth_m, g.depth_m);
    if (!f.in_contact) return;
    ++contacts;
    worst_area = std::max(worst_area, std::abs(f.area_m2 - g.area_m2));
    worst_point = std::max(worst_point, (f.point - g.point).norm());
  };
  for (int trial = 0; trial < 600; ++trial) {
    const double lx = rng.uniform(2.0, 6.0), ly = rng.uniform(2.0, 6.0), t = rng.uniform(0.3, 1.0);
    const double mx = rng.uniform(2.0, 6.0), my = rng.uniform(2.0, 6.0), s = rng.uniform(0.3, 1.0);
    const ConvexPolyhedron box_a = ConvexPolyhedron::from_prism(
        {{-lx, -ly}, {lx, -ly}, {lx, ly}, {-lx, ly}}, -0.9 * t, 0.1 * t);
    const ConvexPolyhedron box_b = ConvexPolyhedron::from_prism(
        {{-mx, -my}, {mx, -my}, {mx, my}, {-mx, my}}, -0.9 * s, 0.1 * s);
    const double tilt = std::array{0.0, 1e-3, 0.05}[trial % 3];
    const auto turned = [&](double yaw) {
      const Vec3 axis(rng.uniform(-1, 1), rng.uniform(-1, 1), 0.0);
      return core::Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) *
             core::Quat(Eigen::AngleAxisd(tilt * rng.uniform(0.5, 1.0), axis.normalized()));
    };
    const double yaw = rng.uniform(0.0, 6.3);
    Pose pa, pb;
    pa.position = Vec3(rng.uniform(-300, 300), rng.uniform(-300, 300), 0.0);
    pa.orientation = turned(yaw);
    pb.orientation = turned(yaw + rng.uniform(-0.05, 0.05));
    // B beside A's +x face, overlapping it by up to 5 cm, slid along it and in height.
    const Vec3 along = pa.orientation * Vec3::UnitX(), side = pa.orientation * Vec3::UnitY();
    pb.position = pa.position + (lx + mx - rng.uniform(1e-4, 0.05)) * along +
                  rng.uniform(-(ly + my), ly + my) * side + Vec3(0, 0, rng.uniform(-0.3, 0.3));
    PosedPolyhedron a, b;
    box_a.transform_into(pa, a);
    box_b.transform_into(pb, b);
    compare(a, b, nullptr);
    const CommonPlaneResult cold = common_plane(a, b);
    if (cold.in_contact) compare(a, b, &cold.normal);
    // And a random prism pair (general sections).
    Pair p = make_pair(rng, rng.uniform(-0.02, 0.08));
    compare(p.wa, p.wb, nullptr);
  }
  std::printf("[ measured ] %d contacts: area %.2e m^2, point %.2e m\n", contacts, worst_area,
              worst_point);
  EXPECT_GT(contacts, 1000);
  // The round-off of coordinates up to 420 m (1e-13 m) times the region's perimeter (up to 14 m),
  // as in NearRectangleRegionIsTheClipsRegion: 1e-10 m^2 and 1e-9 m leave two orders of magnitude.
  EXPECT_LT(worst_area, 1e-10);
  EXPECT_LT(worst_point, 1e-9);
}

std::vector<Eigen::Vector2d> square(double half) {
  return {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
}

TEST(CommonPlane, FaceToFaceBoxesGiveExactDepthAreaAndPoint) {
  const ConvexPolyhedron box = ConvexPolyhedron::from_prism(square(0.5), 0.0, 1.0);
  PosedPolyhedron a, b;
  box.transform_into(Pose{}, a);
  Pose pb;
  pb.position = Vec3(1.0 - 0.01, 0.3, 0.2);
  box.transform_into(pb, b);
  const CommonPlaneResult r = common_plane(a, b);
  ASSERT_TRUE(r.in_contact);
  EXPECT_NEAR(r.depth_m, 0.01, 1e-14);
  EXPECT_NEAR(r.normal.x(), 1.0, 1e-14);
  EXPECT_NEAR(r.plane_offset_m, 0.495, 1e-14);
  // Overlap of the faces: y in [-0.2, 0.5], z in [0.2, 1.0].
  EXPECT_NEAR(r.area_m2, 0.7 * 0.8, 1e-13);
  EXPECT_LT((r.point - Vec3(0.495, 0.15, 0.6)).norm(), 1e-13);
}

TEST(CommonPlane, TiltedFaceContactPointIsTheOverlapVolumeCentroid) {
  // A 1.5 m square, 0.5 m thick box tilted by theta about y, resting on a 10 m slab. The overlap
  // depth under B's bottom face is linear, delta(x) = d0 + (x - x_c) tan(theta) (x_c below B's
  // bottom centre), so the depth-weighted centroid is shifted towards the deeper side by
  // tan(theta) Lc^2 / (12 d0), Lc = L cos(theta) the face's projected length: the centre of
  // pressure of a linear-pressure face contact. The plain area centroid would stay at x_c.
  const double L = 1.5, t = 0.5, theta = 2e-4, d0 = 1e-3;
  const ConvexPolyhedron slab = ConvexPolyhedron::from_prism(square(5.0), -1.0, 0.0);
  const ConvexPolyhedron box = ConvexPolyhedron::from_prism(square(0.5 * L), -0.5 * t, 0.5 * t);
  Pose pb;
  pb.orientation = core::Quat(Eigen::AngleAxisd(theta, Vec3::UnitY()));
  pb.position = Vec3(0.0, 0.0, 0.5 * t * std::cos(theta) - d0);
  PosedPolyhedron a, b;
  slab.transform_into(Pose{}, a);
  box.transform_into(pb, b);
  const CommonPlaneResult r = common_plane(a, b);
  ASSERT_TRUE(r.in_contact);
  EXPECT_NEAR(r.normal.z(), 1.0, 1e-14);
  const double lc = L * std::cos(theta);
  const double x_c = -0.5 * t * std::sin(theta);
  // Rotation about +y lowers the +x side: the deeper side is +x.
  const double shift = std::tan(theta) * lc * lc / (12.0 * d0);  // 0.0375 m
  // The section by the plane d/2 below the slab's top also cuts B's tilted side faces, which
  // moves the outline by O(theta d) = 1e-7 m: far below the 1e-6 m tolerance.
  EXPECT_NEAR(r.point.x(), x_c + shift, 1e-6);
  EXPECT_NEAR(r.point.y(), 0.0, 1e-12);
  // The area centroid is not the contact point any more, but the area is unchanged.
  EXPECT_NEAR(r.area_m2, lc * L, 1e-6);
  std::printf("[ measured ] tilted face: point shift %.9f m, analytic %.9f m\n", r.point.x() - x_c,
              shift);
}

TEST(CommonPlane, CornerIntoFaceAreaGrowsAsDepthSquared) {
  // A cube standing on a vertex (its diagonal along z) pressed a depth h into a flat slab. The
  // common plane lies h/2 above the apex; the cube's section there is an equilateral triangle of
  // side sqrt(6) h/2 and area (3 sqrt 3 / 2) (h/2)^2, inside the slab's section.
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const ConvexPolyhedron cube = ConvexPolyhedron::from_points(pts);
  EXPECT_EQ(cube.num_vertices(), 8);
  EXPECT_EQ(cube.num_faces(), 6);
  EXPECT_EQ(cube.num_edges(), 12);
  const ConvexPolyhedron slab = ConvexPolyhedron::from_prism(square(5.0), -1.0, 0.0);
  Pose pc;
  // Rotate the diagonal (1,1,1) onto -z so that vertex 0 is the lowest point.
  pc.orientation = core::Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), Vec3(0, 0, 1));
  const double h = 0.02;
  PosedPolyhedron a, b;
  slab.transform_into(Pose{}, a);
  pc.position = Vec3(0, 0, -h);
  cube.transform_into(pc, b);
  const CommonPlaneResult r = common_plane(a, b);
  ASSERT_TRUE(r.in_contact);
  EXPECT_NEAR(r.depth_m, h, 1e-14);
  EXPECT_NEAR(r.normal.z(), 1.0, 1e-12);
  EXPECT_NEAR(r.area_m2, (3.0 * std::sqrt(3.0) / 2.0) * 0.25 * h * h, 1e-14);
  EXPECT_NEAR(r.point.z(), -0.5 * h, 1e-14);
  EXPECT_NEAR(r.point.x(), 0.0, 1e-12);
  EXPECT_NEAR(r.point.y(), 0.0, 1e-12);
}

TEST(CommonPlane, HullFromPointsDropsInteriorPointsAndSatisfiesEuler) {
  testing::Rng rng(3);
  std::vector<Vec3> pts;
  for (int i = 0; i < 16; ++i) pts.push_back(rng.unit_vector());
  for (int i = 0; i < 10; ++i) pts.push_back(rng.unit_vector() * 0.5);  // interior
  const ConvexPolyhedron p = ConvexPolyhedron::from_points(pts);
  EXPECT_EQ(p.num_vertices(), 16);
  EXPECT_EQ(p.num_vertices() - p.num_edges() + p.num_faces(), 2);  // Euler's formula
  for (const Vec3& q : pts) {
    for (int f = 0; f < p.num_faces(); ++f) {
      EXPECT_LE(p.face_normals()[f].dot(q) - p.face_offsets()[f], 1e-9);
    }
  }
  EXPECT_THROW(
      ConvexPolyhedron::from_points({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)}),
      core::InputError);
  EXPECT_THROW(ConvexPolyhedron::from_prism(square(1.0), 0.0, -1.0), core::InputError);
  std::vector<Eigen::Vector2d> cw = square(1.0);
  std::reverse(cw.begin(), cw.end());
  EXPECT_THROW(ConvexPolyhedron::from_prism(cw, 0.0, 1.0), core::InputError);
}

TEST(CommonPlane, TransformMatchesPoseToGlobal) {
  testing::Rng rng(5);
  const ConvexPolyhedron p = testing::random_prism(rng);
  Pose pose;
  pose.orientation = rng.rotation();
  pose.position = Vec3(1, -2, 3);
  PosedPolyhedron w;
  p.transform_into(pose, w);
  for (int i = 0; i < p.num_vertices(); ++i) {
    EXPECT_LT((w.vertex(i) - pose.to_global(p.vertices()[i])).norm(), 1e-14);
  }
  EXPECT_LT((w.centre - pose.to_global(p.centre())).norm(), 1e-14);
}

TEST(CommonPlane, FloeOnHullTriangleReportsPanelDepthAndClippedArea) {
  const ConvexPolyhedron floe = ConvexPolyhedron::from_prism(square(1.0), 0.0, 1.0);  // 2x2x1
  const Vec3 t0(-10, -10, 0), t1(10, -10, 0), t2(0, 10, 0);  // normal +z (water side up)
  PosedPolyhedron b;
  Pose p;
  p.position = Vec3(0, 0, -0.05);
  floe.transform_into(p, b);
  CommonPlaneResult r = common_plane_triangle(t0, t1, t2, 17, b);
  ASSERT_TRUE(r.in_contact);
  EXPECT_EQ(r.panel, 17);
  EXPECT_NEAR(r.depth_m, 0.05, 1e-14);
  EXPECT_NEAR(r.area_m2, 4.0, 1e-12);
  EXPECT_LT((r.point - Vec3(0, 0, -0.025)).norm(), 1e-12);
  // Straddling the panel edge y = -10: half of the footprint lies over this panel.
  p.position = Vec3(0, -10, -0.05);
  floe.transform_into(p, b);
  r = common_plane_triangle(t0, t1, t2, 17, b);
  ASSERT_TRUE(r.in_contact);
  EXPECT_NEAR(r.area_m2, 2.0, 1e-12);
  EXPECT_NEAR(r.point.y(), -9.5, 1e-12);
  // Beside the panel, above it, or wholly behind its plane: no contact.
  for (const Vec3& pos : {Vec3(0, -12, -0.05), Vec3(0, 0, 0.01), Vec3(0, 0, -3.0)}) {
    p.position = pos;
    floe.transform_into(p, b);
    EXPECT_FALSE(common_plane_triangle(t0, t1, t2, 17, b).in_contact) << pos.transpose();
  }
}

}  // namespace
}  // namespace icesim::ice
