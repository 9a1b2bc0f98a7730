// Contact throughput: narrowphase pair evaluations per second (cold and warm-started common plane,
// and a full warm pair step with history lookup and the viscoelastic-plastic law), and broadphase
// cost per floe at N = 1000 and 100 000 for the uniform grid, sort-and-sweep and FCL's dynamic AABB
// tree. Fields are at 70 % concentration (floe disc area / field area).
#include <benchmark/benchmark.h>
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/sphere.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "ice/broadphase.hpp"
#include "ice/common_plane.hpp"
#include "ice/contact_history.hpp"
#include "ice/contact_law.hpp"
#include "tests/ice/random_shapes.hpp"

namespace {

using namespace icesim;
using core::ConvexPolyhedron;
using core::Pose;
using core::PosedPolyhedron;
using core::Vec3;

// Floe-like pairs: level prisms of 5-8 sides, 0.5-1 m thick, 5-10 m across, touching side to side
// with a shallow overlap and a small tilt.
struct PairSet {
  std::vector<ConvexPolyhedron> shapes;
  std::vector<PosedPolyhedron> a, b;
  std::vector<Vec3> normals;
};

PairSet make_pairs(int count) {
  testing::Rng rng(42);
  PairSet s;
  s.shapes.reserve(2 * count);
  for (int k = 0; k < 2 * count; ++k) {
    const double r = rng.uniform(2.5, 5.0), h = rng.uniform(0.5, 1.0);
    s.shapes.push_back(ConvexPolyhedron::from_prism(
        testing::random_polygon(rng, rng.integer(5, 8), r, r * rng.uniform(0.7, 1.0)), -0.9 * h,
        0.1 * h));
  }
  s.a.resize(count);
  s.b.resize(count);
  s.normals.resize(count);
  for (int k = 0; k < count; ++k) {
    Pose pa, pb;
    pa.orientation = Eigen::AngleAxisd(rng.uniform(0, 6.3), Vec3::UnitZ()) *
                     Eigen::AngleAxisd(0.02, rng.unit_vector());
    pb.orientation = Eigen::AngleAxisd(rng.uniform(0, 6.3), Vec3::UnitZ()) *
                     Eigen::AngleAxisd(0.02, rng.unit_vector());
    s.shapes[2 * k].transform_into(pa, s.a[k]);
    const double ang = rng.uniform(0, 6.3);
    const Vec3 u(std::cos(ang), std::sin(ang), 0.0);
    // Slide B towards A along u until it first overlaps, then 2 cm further.
    double dist = s.shapes[2 * k].bounding_radius_m() + s.shapes[2 * k + 1].bounding_radius_m();
    for (;;) {
      pb.position = dist * u;
      s.shapes[2 * k + 1].transform_into(pb, s.b[k]);
      const ice::CommonPlaneResult r = ice::common_plane(s.a[k], s.b[k]);
      if (r.in_contact) break;
      dist -= 0.005;
    }
    pb.position = (dist - 0.02) * u;
    s.shapes[2 * k + 1].transform_into(pb, s.b[k]);
    s.normals[k] = ice::common_plane(s.a[k], s.b[k]).normal;
  }
  return s;
}

void BM_NarrowphaseCold(benchmark::State& state) {
  const PairSet s = make_pairs(256);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ice::common_plane(s.a[k], s.b[k]));
    k = (k + 1) & 255;
  }
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_NarrowphaseCold);

void BM_NarrowphaseWarm(benchmark::State& state) {
  const PairSet s = make_pairs(256);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ice::common_plane(s.a[k], s.b[k], &s.normals[k]));
    k = (k + 1) & 255;
  }
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_NarrowphaseWarm);

// One warm pair per step as the ice block will do it: history lookup, warm common plane, the
// viscoelastic-plastic law at a trial state, and the commit.
void BM_PairStepWarm(benchmark::State& state) {
  const PairSet s = make_pairs(256);
  ice::ContactHistory history(512);
  const ice::ViscoelasticPlasticLaw law{};
  history.begin_step();
  for (std::uint32_t k = 0; k < 256; ++k) {
    ice::ContactRecord& r = history.find_or_insert(ice::make_pair_key(2 * k, 2 * k + 1));
    r.normal = s.normals[k];
    r.has_normal = true;
  }
  std::uint32_t k = 0;
  for (auto _ : state) {
    ice::ContactRecord& r = history.find_or_insert(ice::make_pair_key(2 * k, 2 * k + 1));
    const ice::CommonPlaneResult cp = ice::common_plane(s.a[k], s.b[k], &r.normal);
    ice::ContactKinematics kin;
    kin.depth_m = cp.depth_m;
    kin.area_m2 = cp.area_m2;
    kin.normal = cp.normal;
    kin.relative_velocity_m_s = Vec3(-0.1, 0.05, 0.0);
    kin.dt_s = 1e-3;
    const ice::ContactForce f = law.evaluate(kin, r.law);
    benchmark::DoNotOptimize(f);
    r.normal = cp.normal;
    k = (k + 1) & 255;
  }
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PairStepWarm);

struct Field {
  std::vector<double> x, y, z, r, jitter;
  ice::SphereSet set() const { return {x, y, z, r}; }
};

// N floes of radius 2.5-5 m placed at random in a square sized for 70 % concentration.
Field make_field(std::size_t n) {
  testing::Rng rng(1234);
  Field f;
  double area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    f.r.push_back(rng.uniform(2.5, 5.0));
    area += std::numbers::pi * f.r.back() * f.r.back();
  }
  const double side = std::sqrt(area / 0.7);
  for (std::size_t i = 0; i < n; ++i) {
    f.x.push_back(rng.uniform(0, side));
    f.y.push_back(rng.uniform(0, side));
    f.z.push_back(rng.uniform(-0.05, 0.05));
    f.jitter.push_back(rng.uniform(-0.01, 0.01));
  }
  return f;
}

// Each iteration moves every floe by up to 1 cm (alternating sign) so incremental methods work.
void jitter(Field& f, int sign) {
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    f.x[i] += sign * f.jitter[i];
    f.y[i] -= sign * f.jitter[i];
  }
}

template <class Broadphase>
void BM_Broadphase(benchmark::State& state) {
  Field f = make_field(static_cast<std::size_t>(state.range(0)));
  Broadphase bp;
  std::vector<ice::CandidatePair> pairs;
  int sign = 1;
  for (auto _ : state) {
    jitter(f, sign);
    sign = -sign;
    bp.find_pairs(f.set(), pairs);
    benchmark::DoNotOptimize(pairs.data());
  }
  state.counters["pairs"] = static_cast<double>(pairs.size());
  state.counters["floes_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * state.range(0), benchmark::Counter::kIsRate);
  state.counters["ns_per_floe"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * state.range(0),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Broadphase<ice::UniformGridBroadphase>)->Arg(1000)->Arg(100000);
BENCHMARK(BM_Broadphase<ice::SweepAndPruneBroadphase>)->Arg(1000)->Arg(100000);

struct FclPairs {
  std::vector<ice::CandidatePair>* out;
  const Field* f;
};

bool fcl_callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto* d = static_cast<FclPairs*>(data);
  const auto i = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(o1->getUserData()));
  const auto j = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(o2->getUserData()));
  const Field& f = *d->f;
  const double dx = f.x[i] - f.x[j], dy = f.y[i] - f.y[j], dz = f.z[i] - f.z[j];
  const double r = f.r[i] + f.r[j];
  if (dx * dx + dy * dy + dz * dz <= r * r) d->out->push_back({std::min(i, j), std::max(i, j)});
  return false;  // keep going
}

void BM_BroadphaseFclDynamicAabbTree(benchmark::State& state) {
  Field f = make_field(static_cast<std::size_t>(state.range(0)));
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  std::vector<fcl::CollisionObjectd*> raw;
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    auto obj = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(f.r[i]));
    obj->setTranslation(fcl::Vector3d(f.x[i], f.y[i], f.z[i]));
    obj->computeAABB();
    obj->setUserData(reinterpret_cast<void*>(static_cast<std::uintptr_t>(i)));
    raw.push_back(obj.get());
    objects.push_back(std::move(obj));
  }
  fcl::DynamicAABBTreeCollisionManagerd manager;
  manager.registerObjects(raw);
  manager.setup();
  std::vector<ice::CandidatePair> pairs;
  FclPairs data{&pairs, &f};
  int sign = 1;
  for (auto _ : state) {
    jitter(f, sign);
    sign = -sign;
    for (std::size_t i = 0; i < f.x.size(); ++i) {
      raw[i]->setTranslation(fcl::Vector3d(f.x[i], f.y[i], f.z[i]));
      raw[i]->computeAABB();
    }
    manager.update();
    pairs.clear();
    manager.collide(&data, fcl_callback);
    benchmark::DoNotOptimize(pairs.data());
  }
  state.counters["pairs"] = static_cast<double>(pairs.size());
  state.counters["floes_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * state.range(0), benchmark::Counter::kIsRate);
  state.counters["ns_per_floe"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * state.range(0),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BroadphaseFclDynamicAabbTree)->Arg(1000)->Arg(100000);

}  // namespace

BENCHMARK_MAIN();
