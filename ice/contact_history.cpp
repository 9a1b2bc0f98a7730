#include "ice/contact_history.hpp"

namespace icesim::ice {

ContactHistory::ContactHistory(std::size_t expected_pairs) {
  std::size_t cap = 16;
  while (cap < 2 * expected_pairs) cap *= 2;
  slots_.assign(cap, ContactRecord{});
  mask_ = cap - 1;
}

std::size_t ContactHistory::home(const PairKey& k) const {
  // 64-bit mix (splitmix64 finaliser, Steele et al. 2014) of the packed key.
  std::uint64_t h = (static_cast<std::uint64_t>(k.low) << 32) ^ k.high;
  h ^= static_cast<std::uint64_t>(k.panel) * 0x9e3779b97f4a7c15ull;
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  h ^= h >> 31;
  return static_cast<std::size_t>(h) & mask_;
}

ContactRecord& ContactHistory::find_or_insert(const PairKey& key, bool* inserted) {
  if (2 * (size_ + 1) > slots_.size()) grow();
  std::size_t i = home(key);
  while (slots_[i].stamp != 0) {
    if (slots_[i].key == key) {
      slots_[i].stamp = step_;
      if (inserted) *inserted = false;
      return slots_[i];
    }
    i = (i + 1) & mask_;
  }
  slots_[i] = ContactRecord{};
  slots_[i].key = key;
  slots_[i].stamp = step_;
  ++size_;
  if (inserted) *inserted = true;
  return slots_[i];
}

const ContactRecord* ContactHistory::find(const PairKey& key) const {
  std::size_t i = home(key);
  while (slots_[i].stamp != 0) {
    if (slots_[i].key == key) return &slots_[i];
    i = (i + 1) & mask_;
  }
  return nullptr;
}

void ContactHistory::erase_at(std::size_t i) {
  // Backward-shift deletion for linear probing (Knuth, TAOCP vol. 3, 6.4 Algorithm R): keeps every
  // remaining record reachable from its home slot without tombstones.
  std::size_t j = i;
  for (;;) {
    j = (j + 1) & mask_;
    if (slots_[j].stamp == 0) break;
    const std::size_t k = home(slots_[j].key);
    // Move j into the hole at i unless its home lies cyclically in (i, j].
    const bool in_range = (i <= j) ? (i < k && k <= j) : (i < k || k <= j);
    if (!in_range) {
      slots_[i] = slots_[j];
      i = j;
    }
  }
  slots_[i].stamp = 0;
  --size_;
}

std::size_t ContactHistory::drop_stale() {
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    // A shift can bring another stale record into slot i: look again until i is live or empty.
    while (slots_[i].stamp != 0 && slots_[i].stamp != step_) {
      erase_at(i);
      ++dropped;
    }
  }
  return dropped;
}

void ContactHistory::grow() {
  std::vector<ContactRecord> old;
  old.swap(slots_);
  slots_.assign(old.size() * 2, ContactRecord{});
  mask_ = slots_.size() - 1;
  for (const ContactRecord& r : old) {
    if (r.stamp == 0) continue;
    std::size_t i = home(r.key);
    while (slots_[i].stamp != 0) i = (i + 1) & mask_;
    slots_[i] = r;
  }
}

}  // namespace icesim::ice
