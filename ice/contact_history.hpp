#pragma once
// Per-pair contact memory keyed by (min body id, max body id, panel id): open addressing with
// linear probing over a power-of-two table, O(1) expected lookup, storage reused between steps.
// Each step: begin_step(), then find_or_insert() for every pair in contact, then drop_stale()
// removes pairs that were not touched (they separated). Storage grows only when the table passes
// half full; otherwise nothing allocates.
//
// Orientation: the stored vectors (normal, tangential force) are for A = the smaller id. A caller
// whose A is the larger id multiplies them by orientation_sign() (both are odd under A <-> B).
#include <cstdint>
#include <vector>

#include "core/types.hpp"
#include "ice/contact_law.hpp"

namespace icesim::ice {

inline constexpr std::uint32_t kNoPanel = 0xffffffffu;

struct PairKey {
  std::uint32_t low = 0;   // min body id
  std::uint32_t high = 0;  // max body id
  std::uint32_t panel = kNoPanel;
  friend bool operator==(const PairKey&, const PairKey&) = default;
};

inline PairKey make_pair_key(std::uint32_t id_a, std::uint32_t id_b,
                             std::uint32_t panel = kNoPanel) {
  return id_a < id_b ? PairKey{id_a, id_b, panel} : PairKey{id_b, id_a, panel};
}

// +1 if id_a is the key's low id (the stored orientation), -1 otherwise.
inline double orientation_sign(const PairKey& key, std::uint32_t id_a) {
  return id_a == key.low ? 1.0 : -1.0;
}

struct ContactRecord {
  PairKey key;
  ContactHistoryState law;                 // committed law history (for A = key.low)
  core::Vec3 normal = core::Vec3::Zero();  // last common-plane normal, low -> high (warm start)
  bool has_normal = false;
  std::uint64_t stamp = 0;  // last step the pair was touched; 0 = empty slot
};

class ContactHistory {
 public:
  explicit ContactHistory(std::size_t expected_pairs = 1024);

  void begin_step() { ++step_; }
  // The record for the pair, created empty if new; marks it alive in this step. The reference is
  // valid until the next find_or_insert() or drop_stale() (either may move records).
  ContactRecord& find_or_insert(const PairKey& key, bool* inserted = nullptr);
  const ContactRecord* find(const PairKey& key) const;
  // Removes every record not touched since the last begin_step(); returns how many.
  std::size_t drop_stale();
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return slots_.size(); }

 private:
  std::size_t home(const PairKey& k) const;
  void erase_at(std::size_t i);
  void grow();
  std::vector<ContactRecord> slots_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
  std::uint64_t step_ = 1;
};

}  // namespace icesim::ice
