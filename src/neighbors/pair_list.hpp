#pragma once
// A half list of candidate pairs (each unordered pair once), built by the neighbor search.
// For pair k: element indices i[k], j[k] (local indices into the ElementStore), and, in a
// periodic domain, the image shift that is added to x_j, y_j to get the nearest image
// (shift_x/shift_y are empty when no direction is periodic).
// offset is the CSR index by i when the list is grouped by i (NeighborList builds it so):
// the pairs of element e are k in [offset[e], offset[e+1]); empty when not grouped.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace floes {

struct PairList {
  std::vector<std::uint32_t> i, j;
  std::vector<double> shift_x, shift_y;
  std::vector<std::uint32_t> offset;
  std::size_t size() const { return i.size(); }
  bool has_shifts() const { return !shift_x.empty(); }
  void clear() {
    i.clear();
    j.clear();
    shift_x.clear();
    shift_y.clear();
    offset.clear();
  }
};

}  // namespace floes
