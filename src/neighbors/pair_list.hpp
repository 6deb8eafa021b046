#pragma once
// A half list of candidate pairs (each unordered pair once), built by the neighbor search.
// For pair k: element indices i[k], j[k] (local indices into the ElementStore), and, in a
// periodic domain, the image shift that is added to x_j, y_j to get the nearest image
// (shift_x/shift_y are empty when no direction is periodic).
// shifted_begin splits the list: pairs [0, shifted_begin) have a zero shift (kernels may skip
// reading it), pairs [shifted_begin, size()) cross a periodic side. When there are no shifts,
// shifted_begin is size().
// Order (NeighborList guarantees it, kernels and the parallel exchange rely on it): every pair
// has i < j, and within each of the two parts the pairs are sorted by (i, j) ascending, so the
// pairs of one i are consecutive and a kernel that adds pair contributions in list order adds
// them to each element in a fixed order (deterministic sums).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/aligned_vector.hpp"

namespace floes {

struct PairList {
  AlignedVector<std::uint32_t> i, j;
  AlignedVector<double> shift_x, shift_y;
  std::size_t shifted_begin = 0;
  std::size_t size() const { return i.size(); }
  bool has_shifts() const { return !shift_x.empty(); }
  void clear() {
    i.clear();
    j.clear();
    shift_x.clear();
    shift_y.clear();
    shifted_begin = 0;
  }
};

}  // namespace floes
