#include "contact/force_split.hpp"

#include <stdexcept>

#include "contact/window_pack.hpp"

namespace floes {

namespace {
// v[q] = v[order[q]], through `tmp` (which ends up holding v's old storage). tmp gets v's
// room first: the two trade storage at every split, and the pair arrays were reserved with
// room for a rebalance (model.cpp, open_window); a tmp sized for this split alone put the
// smaller storage in the pair list, and the next rebalance that grew the block reallocated it.
template <class V>
void permute(V& v, const std::vector<std::uint32_t>& order, V& tmp) {
  window_pack::reserve_at_least(tmp, v.capacity());
  window_pack::resize_growing(tmp, order.size());
  for (std::size_t q = 0; q < order.size(); ++q) tmp[q] = v[order[q]];
  v.swap(tmp);
}
}  // namespace

void split_pairs(PairList& p, std::vector<std::uint32_t>& pair_full,
                 const std::vector<std::uint8_t>& owned, ForceSplit& s, SplitScratch& sc) {
  const std::size_t n = p.size();
  const std::size_t sb = p.shifted_begin < n ? p.shifted_begin : n;
  if (pair_full.size() != n) throw std::logic_error("split_pairs: pair_full is not aligned");
  // (Every array grows with room to spare: window_pack::reserve_growing.)
  using window_pack::reserve_growing, window_pack::resize_growing;
  resize_growing(s.late, owned.size());
  for (std::size_t k = 0; k < owned.size(); ++k) s.late[k] = owned[k] ? 0 : 1;
  std::vector<std::uint8_t>& ghost = sc.ghost;
  resize_growing(ghost, n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = p.i[k], j = p.j[k];
    if (!owned[i] && !owned[j])
      throw std::logic_error("split_pairs: a pair without an owned element");
    ghost[k] = !owned[i] || !owned[j];
    if (ghost[k]) s.late[i] = s.late[j] = 1;
  }
  std::vector<std::uint32_t>& order = sc.order;
  order.clear();
  reserve_growing(order, n);
  auto part = [&](std::size_t b, std::size_t e, bool want_ghost) {
    for (std::size_t k = b; k < e; ++k)
      if (static_cast<bool>(ghost[k]) == want_ghost) order.push_back(static_cast<std::uint32_t>(k));
  };
  part(0, sb, false);
  s.owned_end = order.size();
  part(0, sb, true);
  part(sb, n, false);
  s.shifted_owned_end = order.size();
  part(sb, n, true);
  permute(p.i, order, sc.pair_u32);
  permute(p.j, order, sc.pair_u32);
  if (p.has_shifts()) {
    permute(p.shift_x, order, sc.f64);
    permute(p.shift_y, order, sc.f64);
  }
  permute(pair_full, order, sc.u32);
  // Where each pair's result is found in the ghost pass (in processing order of each pass).
  std::vector<std::int32_t>& source = sc.source;
  reserve_growing(source, n);
  source.assign(n, 0);
  auto has_late = [&](std::size_t q) { return s.late[p.i[q]] || s.late[p.j[q]]; };
  std::int32_t slot = 0, g = 0;
  for (std::size_t q = 0; q < s.owned_end; ++q)
    if (has_late(q)) source[q] = slot++;
  for (std::size_t q = sb; q < s.shifted_owned_end; ++q)
    if (has_late(q)) source[q] = slot++;
  for (std::size_t q = s.owned_end; q < sb; ++q) source[q] = -1 - g++;
  for (std::size_t q = s.shifted_owned_end; q < n; ++q) source[q] = -1 - g++;
  s.kept = static_cast<std::size_t>(slot);
  s.ghost_pairs = static_cast<std::size_t>(g);
  std::vector<std::uint32_t>& pos = sc.pos;
  resize_growing(pos, n);
  for (std::size_t q = 0; q < n; ++q) pos[order[q]] = static_cast<std::uint32_t>(q);
  s.late_terms.clear();
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t q = pos[k];
    if (!has_late(q)) continue;
    const std::uint32_t i = p.i[q], j = p.j[q];
    s.late_terms.push_back(
        {i, j, source[q], static_cast<std::uint32_t>(s.late[i] | s.late[j] << 1)});
  }
}

ForceSplit split_pairs(PairList& p, std::vector<std::uint32_t>& pair_full,
                       const std::vector<std::uint8_t>& owned) {
  ForceSplit s;
  SplitScratch scratch;
  split_pairs(p, pair_full, owned, s, scratch);
  return s;
}

}  // namespace floes
