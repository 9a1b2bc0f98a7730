// Broadphase: the uniform grid and sort-and-sweep give exactly the brute-force pair set, in the
// same (i, j) order, on random fields (dense, sparse, mixed sizes), also after the bodies move.
#include <gtest/gtest.h>

#include <vector>

#include "ice/broadphase.hpp"
#include "ice/contact_history.hpp"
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
