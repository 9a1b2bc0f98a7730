// Broadphase: the uniform grid and sort-and-sweep give exactly the brute-force pair set, in the
// same (i, j) order, on random fields (dense, sparse, mixed sizes), also after the bodies move.
#include <gtest/gtest.h>

#include <vector>

#include "ice/broadphase.hpp"
#include "ice/contact_history.hpp"
#include "ice/verlet_list_broadphase.hpp"
#include "tests/ice/random_shapes.hpp"

namespace icesim::ice {
namespace {

struct Field {
  std::vector<double> x, y, z, r;
  SphereSet set() const { return {x, y, z, r}; }
};

Field random_field(testing::Rng& rng, int n, double side, double rmin, double rmax) {
  Field f;
  for (int i = 0; i < n; ++i) {
    f.x.push_back(rng.uniform(0, side));
    f.y.push_back(rng.uniform(-side, 0));
    f.z.push_back(rng.uniform(-0.3, 0.3));
    f.r.push_back(rng.uniform(rmin, rmax));
  }
  return f;
}

void expect_same_as_brute_force(const Field& f) {
  std::vector<CandidatePair> ref, grid, sap;
  brute_force_pairs(f.set(), ref);
  UniformGridBroadphase g;
  SweepAndPruneBroadphase s;
  g.find_pairs(f.set(), grid);
  s.find_pairs(f.set(), sap);
  EXPECT_EQ(grid, ref);
  EXPECT_EQ(sap, ref);
}

TEST(Broadphase, DenseFieldMatchesBruteForce) {
  testing::Rng rng(11);
  const Field f = random_field(rng, 800, 60.0, 0.5, 2.0);  // ~ 70 % covered
  std::vector<CandidatePair> ref;
  brute_force_pairs(f.set(), ref);
  EXPECT_GT(ref.size(), 1000u);  // the test exercises many pairs
  expect_same_as_brute_force(f);
}

TEST(Broadphase, SparseFieldAndMixedSizesMatchBruteForce) {
  testing::Rng rng(12);
  expect_same_as_brute_force(random_field(rng, 500, 5000.0, 0.5, 30.0));  // cell enlarged
  Field f = random_field(rng, 600, 80.0, 0.2, 1.0);
  f.r[17] = 25.0;  // one big floe among small ones
  expect_same_as_brute_force(f);
  expect_same_as_brute_force(random_field(rng, 1, 10.0, 1.0, 1.0));
  expect_same_as_brute_force(Field{});
}

TEST(Broadphase, RepeatedCallsAfterMotionStayExact) {
  testing::Rng rng(13);
  Field f = random_field(rng, 700, 70.0, 0.5, 2.0);
  UniformGridBroadphase g;
  SweepAndPruneBroadphase s;
  std::vector<CandidatePair> ref, grid, sap;
  for (int step = 0; step < 20; ++step) {
    for (std::size_t i = 0; i < f.x.size(); ++i) {
      f.x[i] += rng.uniform(-0.3, 0.3);
      f.y[i] += rng.uniform(-0.3, 0.3);
    }
    brute_force_pairs(f.set(), ref);
    g.find_pairs(f.set(), grid);
    s.find_pairs(f.set(), sap);  // warm insertion sort of the previous order
    ASSERT_EQ(grid, ref) << step;
    ASSERT_EQ(sap, ref) << step;
  }
}

// The Verlet list gives the grid's pairs exactly, in the same order, however the spheres move:
// slowly (the list is reused), fast (it is rebuilt), one sphere jumping past the skin, a radius
// changing, the set shrinking. It is reused only while that is provably exact.
TEST(Broadphase, VerletListMatchesTheGridExactlyAndIsReused) {
  testing::Rng rng(14);
  Field f = random_field(rng, 700, 70.0, 0.5, 2.0);
  VerletListBroadphase verlet(0.1);  // skin 0.2 m for the largest radius 2 m: s/2 = 0.1 m
  std::vector<CandidatePair> ref, list;
  for (int step = 0; step < 200; ++step) {
    // Up to 0.01 m per step for 150 steps (a random walk: the list lasts tens of steps), then
    // 0.3 m (a rebuild at every call).
    const double move = step < 150 ? 0.01 : 0.3;
    for (std::size_t i = 0; i < f.x.size(); ++i) {
      f.x[i] += rng.uniform(-move, move);
      f.y[i] += rng.uniform(-move, move);
      f.z[i] += rng.uniform(-0.1 * move, 0.1 * move);
    }
    if (step == 60) f.x[5] += 0.5;  // one sphere jumps past the skin
    if (step == 80) f.r[9] *= 1.5;  // a radius changes
    brute_force_pairs(f.set(), ref);
    verlet.find_pairs(f.set(), list);
    ASSERT_EQ(list, ref) << step;
  }
  // Rebuilt at every call of the fast phase (50); in the slow phase at the first call, the jump,
  // the radius change and when the walk of the farthest sphere reaches s/2 (9 in all, measured).
  EXPECT_GE(verlet.rebuilds(), 50u + 3u);
  EXPECT_LE(verlet.rebuilds(), 50u + 30u);
  EXPECT_EQ(verlet.calls(), 200u);
  // A smaller set (other slots) after invalidate(); the size change alone also rebuilds.
  Field g = random_field(rng, 300, 40.0, 0.5, 2.0);
  verlet.invalidate();
  brute_force_pairs(g.set(), ref);
  verlet.find_pairs(g.set(), list);
  EXPECT_EQ(list, ref);
  verlet.find_pairs(Field{}.set(), list);
  EXPECT_TRUE(list.empty());
}

TEST(ContactHistory, LookupInsertAndStaleDropOverManySteps) {
  ContactHistory h(16);
  testing::Rng rng(21);
  // Keys alive at each step: a random subset; check the table against a plain reference set.
  std::vector<std::uint8_t> alive(3000, 0);
  for (int step = 0; step < 30; ++step) {
    h.begin_step();
    std::vector<std::uint8_t> now(alive.size(), 0);
    for (std::size_t k = 0; k < alive.size(); ++k) {
      if (rng.uniform() < 0.3) {
        const std::uint32_t a = static_cast<std::uint32_t>(k % 97), b = 100 + k / 97 % 31;
        const std::uint32_t panel = k % 3 == 0 ? kNoPanel : static_cast<std::uint32_t>(k % 5);
        bool inserted = false;
        // Either orientation of the pair gives the same record.
        ContactRecord& r = h.find_or_insert(
            (k & 1) ? make_pair_key(a, b, panel) : make_pair_key(b, a, panel), &inserted);
        const std::uint32_t key_id = static_cast<std::uint32_t>(k);
        if (inserted) {
          EXPECT_FALSE(alive[k]);
          r.law.max_depth_m = key_id;
        } else {
          EXPECT_TRUE(alive[k]);
          EXPECT_EQ(r.law.max_depth_m, key_id);
        }
        now[k] = 1;
      }
    }
    h.drop_stale();
    alive = now;
    std::size_t n = 0;
    for (std::size_t k = 0; k < alive.size(); ++k) {
      const std::uint32_t a = static_cast<std::uint32_t>(k % 97), b = 100 + k / 97 % 31;
      const std::uint32_t panel = k % 3 == 0 ? kNoPanel : static_cast<std::uint32_t>(k % 5);
      const ContactRecord* r = h.find(make_pair_key(a, b, panel));
      EXPECT_EQ(r != nullptr, alive[k] != 0) << k;
      n += alive[k];
    }
    EXPECT_EQ(h.size(), n);
  }
}

}  // namespace
}  // namespace icesim::ice
