#pragma once
// BondTable: the Hopkins bonds of a scene as a structure of arrays (PHYSICS §4,
// ARCHITECTURE "Data"). Each bond is keyed by the global-id pair of its two elements (lower id
// first, as element i) so it survives element reordering and migration; local indices are a
// cache refreshed by refresh_indices() after the store is reordered.
//
// Order contract: refresh_indices() (called by HopkinsContact at every neighbor rebuild) leaves
// the bonds sorted by (lower local index, higher local index). Bond forces are accumulated
// into the elements in bond order, so the floating-point sums depend only on the element
// order: the same input order gives the same results bit for bit, whatever the order in which
// the bonds were created, restored or received.
//
// End points P1, P2 are stored in each element's body frame (four 2-vectors), so their motion
// is exact: world point = x + R(theta) p.
#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "bonds/pair_key.hpp"
#include "contact/hopkins_bond.hpp"
#include "core/domain.hpp"
#include "elements/element_store.hpp"

namespace floes {

/// A bond to create: local element indices and the bond width L (m); thickness h_b (m) is
/// min(h_i, h_j) when left negative.
struct BondSpec {
  std::size_t i = 0, j = 0;
  double width = 0;       // L, m
  double thickness = -1;  // h_b, m (< 0: min(h_i, h_j))
};

/// One recorded failure (partial or full) of a bond.
struct BondBreakEvent {
  double time = 0;                               // model time of the sub-step, s
  double x = 0, y = 0;                           // where the failing end moved to, m
  BondFailureMode mode = BondFailureMode::None;  // tension, compression or shear
  std::int64_t id_i = -1, id_j = -1;             // global ids (id_i < id_j)
  bool full = false;                             // true: the bond broke completely
};

/// Failure counts since the start (or the last reset_counts()).
struct BondBreakCounts {
  std::uint64_t full_tension = 0, full_compression = 0, full_shear = 0;
  std::uint64_t partial = 0;  // sub-steps in which an end moved without breaking the bond
  std::uint64_t full() const { return full_tension + full_compression + full_shear; }
};

class BondTable {
 public:
  // Per-bond state (structure of arrays, one entry per bond).
  std::vector<std::int64_t> id_i, id_j;  // global ids, id_i < id_j
  std::vector<std::uint32_t> i, j;       // local indices (cache; refresh_indices())
  std::vector<double> width;             // L, m
  std::vector<double> thickness;         // h_b, m
  std::vector<double> rest_length;       // l0 = |x_j - x_i| at creation, m
  // End points in the body frames: p1 and p2 of element i and of element j, m.
  std::vector<double> p1ix, p1iy, p2ix, p2iy, p1jx, p1jy, p2jx, p2jy;
  std::vector<double> chi1, chi2;    // intact span, 0 <= chi1 <= chi2 <= 1
  std::vector<std::uint8_t> intact;  // 1 while the bond holds, 0 once broken

  std::size_t size() const { return id_i.size(); }
  /// Bonds that still hold.
  std::size_t count_intact() const;

  /// Create one bond between elements s.i and s.j at their current positions (nearest image
  /// in a periodic domain). The bond centre lies on the centre line where the power-diagram
  /// (radical) edge crosses it, at a = (d^2 + r_i^2 - r_j^2) / (2 d) from x_i; P1,2 = c -+ (L/2) t,
  /// t = k x n. Throws floes::Error for a bond of an element with itself, a duplicate, a
  /// non-positive width or coincident elements. Returns the bond index.
  std::size_t add(const ElementStore& e, const Domain& domain, const BondSpec& s);
  /// Bonds from a list, e.g. the shared edges of the initial power diagram (width = edge length).
  void create_from_edges(const ElementStore& e, const Domain& domain,
                         const std::vector<BondSpec>& edges);
  /// Bonds from the shared edges of the initial power diagram where the discs (nearly) touch:
  /// an edge whose discs have a gap d - r_i - r_j above max_gap * min(r_i, r_j) is skipped,
  /// and a bond is at most 2 min(r_i, r_j) wide. Next to voids (land, dropped discs) the
  /// diagram joins discs far apart by long edges; bonded, they would tie ice across open water
  /// or land and, as wide levers on small discs, set the stable sub-step of the whole run.
  /// Returns the number of bonds created.
  std::size_t create_from_tessellation(const ElementStore& e, const Domain& domain,
                                       const std::vector<BondSpec>& edges, double max_gap);
  /// Bonds between every pair of discs whose gap d - r_i - r_j is below
  /// gap_tolerance + relative_tolerance * min(r_i, r_j) (m), with width
  /// L = width_factor * 2 min(r_i, r_j) (PHYSICS §4 default: factor 1).
  /// Fixed-fixed pairs are not bonded. Returns the number of bonds created.
  std::size_t create_by_gap(const ElementStore& e, const Domain& domain, double gap_tolerance,
                            double width_factor = 1.0, double relative_tolerance = 0.0);

  /// Refresh the local indices i, j from the global ids after the store was reordered or
  /// compacted. Bonds whose elements are gone are removed (returns how many). Then the bonds
  /// are sorted by element order (sort_by_elements).
  std::size_t refresh_indices(const ElementStore& e);
  /// Bond order: sort the bonds by (min(i, j), max(i, j)) of their local indices. Bond forces
  /// are accumulated into the elements in bond order, so after each refresh_indices() (every
  /// neighbor rebuild) that order, and the summation order of every element's force, depends
  /// only on the element order: results are deterministic for a given element order (and the
  /// bond loop reads and writes the element arrays nearly sequentially). No-op when sorted.
  void sort_by_elements();
  /// Drop broken bonds from the arrays (indices of the remaining bonds change).
  void compact();
  /// The bonds keep[0], keep[1], ... (ascending indices of this table), in that order, with
  /// element indices mapped to local_of[i] (for a rank's local elements in a parallel window).
  /// No events; counts zero. spare: a table no longer needed whose arrays' storage the subset
  /// takes over (window_pack::recycle), or null.
  BondTable subset(const std::vector<std::uint32_t>& keep,
                   const std::vector<std::int64_t>& local_of, BondTable* spare = nullptr) const;
  /// The index of the bond between two global ids, or -1.
  std::int64_t find(std::int64_t id_a, std::int64_t id_b) const;

  /// Changes whenever bonds are added, removed or reordered (for derived per-bond caches).
  std::uint64_t version() const { return version_; }

  // Failure record: full failures are logged (events()) and counted by mode; a partial one
  // (an end moved, on every sub-step it moves) is only counted.
  void record(const BondBreakEvent& ev);
  void count_partial(std::uint64_t n = 1) { counts_.partial += n; }
  const std::vector<BondBreakEvent>& events() const { return events_; }
  /// Hand over the events recorded so far (for output) and forget them; counts are kept.
  std::vector<BondBreakEvent> take_events();
  const BondBreakCounts& counts() const { return counts_; }
  void reset_counts() { counts_ = {}; }
  /// For an exact restart: after the public arrays are set, put back the version, the counts
  /// and the pending events (the id lookup is rebuilt from id_i, id_j).
  void restore_bookkeeping(std::uint64_t version, const BondBreakCounts& counts,
                           std::vector<BondBreakEvent> events) {
    version_ = version;
    counts_ = counts;
    events_ = std::move(events);
    rebuild_lookup();
  }

  void clear();

 private:
  void push_back_raw();
  void rebuild_lookup() const;
  mutable std::unordered_map<IdPair, std::uint32_t, IdPairHash> lookup_;
  mutable bool lookup_stale_ = false;
  std::vector<BondBreakEvent> events_;
  BondBreakCounts counts_;
  std::uint64_t version_ = 0;
};

}  // namespace floes
