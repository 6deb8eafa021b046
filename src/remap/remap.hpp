#pragma once
// Element <-> grid transfer (PHYSICS §7).
//
// element -> grid: w_ec = area(disc_e ∩ cell_c) / area(disc_e ∩ ocean), summed over ocean
// cells only, so that sum_c w_ec = 1 for every mapped element and any extensive element
// quantity q_e maps to q_c = sum_e w_ec q_e with sum_c q_c = sum_e q_e (to round-off).
// The overlap areas are exact (closed form, disc_rect_overlap). W is a sparse
// (cells x elements) matrix rebuilt once per coupling step; on several ranks each rank holds
// the columns of its own elements and the grid sums add the ranks' parts reproducibly.
//
// grid -> element: smooth state fields (winds, currents, air temperature) are sampled
// bilinearly between ocean cell centres (GridSampler); fluxes use the transpose weights
// (RemapWeights::to_elements_per_ice_area) so that what the grid gives equals what the
// elements receive.
#include <Eigen/SparseCore>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <vector>

#include "elements/element_store.hpp"
#include "grid/grid.hpp"
#include "parallel/comm.hpp"
#include "parallel/slot_sums.hpp"

namespace floes {

/// Exact area (m2) of disc {|p - (cx, cy)| <= r} ∩ rectangle [x0, x1] x [y0, y1].
/// The area is the integral over x of the clipped chord length
///   L(x) = max(0, min(y1, cy + h(x)) - max(y0, cy - h(x))),  h(x) = sqrt(r^2 - (x - cx)^2),
/// split at the x where cy +- h(x) crosses y0 or y1, so that on every piece each chord end is
/// either a constant or +-h(x), whose primitive is
///   G(s) = (s sqrt(r^2 - s^2) + r^2 asin(s / r)) / 2,  s = x - cx.
double disc_rect_overlap(double cx, double cy, double r, double x0, double x1, double y0,
                         double y1);

/// What to do with a mobile element whose disc covers no ocean cell (outside the grid, or
/// entirely over land): Error throws floes::Error naming the element id and position; Skip
/// leaves it off the grid and lists it in RemapWeights::unmapped_ids().
enum class UnmappedPolicy { Error, Skip };

struct RemapParams {
  UnmappedPolicy unmapped = UnmappedPolicy::Error;
  bool include_fixed = false;  // fixed (coast) elements are not ice on the grid: skipped
  /// Periodic grid directions (Domain::periodic_x/y): a disc across the edge also covers the
  /// cells of its periodic image on the other side.
  bool periodic_x = false;
  bool periodic_y = false;
};

class RemapWeights {
 public:
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, std::int64_t>;

  /// Build W for the current element positions and radii (once per coupling step).
  /// Only the cells in each disc's bounding box are visited. With a communicator of several
  /// ranks, rank r builds the columns of its own elements only: the block [off[r], off[r+1])
  /// of block_offsets(n, size) in the store's order, which is the neighbor list's Morton
  /// order, so a block is a compact piece of space. The grid sums then add every rank's part
  /// (SlotSums: exact in a fixed-point window, so the same bits on any number of ranks and
  /// for any order of the elements), and the element values each rank computes for its block
  /// are gathered. Collective, like every method below that sums or gathers: an element that
  /// covers no ocean cell (UnmappedPolicy::Error) or has a non-finite position is reported by
  /// the same error on every rank. `comm` must outlive the weights (null: serial).
  void build(const Grid& grid, const ElementStore& store, const RemapParams& params = {},
             const Comm* comm = nullptr);

  /// (cells x own elements), column-major: column k holds the weights of element
  /// column_element(k) = own_begin() + k. Rows are ocean cells; skipped (fixed or unmapped)
  /// elements have empty columns.
  const Matrix& matrix() const { return w_; }
  std::size_t own_begin() const { return lo_; }
  std::size_t own_end() const { return lo_ + static_cast<std::size_t>(w_.cols()); }
  std::size_t column_element(std::size_t k) const { return lo_ + k; }
  /// w_ec for an own element (0 when the disc does not reach the cell, and for the elements
  /// of other ranks).
  double weight(std::size_t cell, std::size_t element) const {
    if (element < own_begin() || element >= own_end()) return 0.0;
    return w_.coeff(static_cast<std::int64_t>(cell), static_cast<std::int64_t>(element - lo_));
  }
  std::size_t cell_count() const { return static_cast<std::size_t>(w_.rows()); }
  std::size_t element_count() const { return n_; }
  /// True when own element e is on the grid (sum_c w_ec = 1).
  bool is_mapped(std::size_t e) const {
    return e >= own_begin() && e < own_end() && mapped_[e - lo_] != 0;
  }
  /// Ids of the elements left off the grid (UnmappedPolicy::Skip), of all ranks, ascending.
  const std::vector<std::int64_t>& unmapped_ids() const { return unmapped_ids_; }
  /// The communicator of the last build (the serial one before any build).
  const Comm& comm() const;

  /// q_c = sum_e w_ec q_e for an extensive element quantity (m2, m3, kg, kg m s-1, N, ...).
  /// q holds every element's value; each rank adds its own elements'.
  std::vector<double> to_grid(std::span<const double> element_values) const;
  /// The same for several quantities in one reduction.
  std::vector<std::vector<double>> to_grid(
      const std::vector<std::span<const double>>& element_values) const;
  std::vector<std::vector<double>> to_grid(
      std::initializer_list<std::span<const double>> element_values) const {
    return to_grid(std::vector<std::span<const double>>(element_values));
  }
  /// The same, for values given over the own elements only: own_values[f][k] is the value
  /// of element own_begin() + k. A caller that derives a quantity (a product, say) fills only
  /// its own block, in storage it keeps between coupling steps.
  std::vector<std::vector<double>> to_grid_own(const std::vector<const double*>& own_values) const;
  /// f_e = sum_c w_ec f_c: a flux per unit ice area on the grid (W m-2, N m-2, kg m-2 s-1)
  /// handed to elements with the transpose weights. Then sum_e A_e f_e = sum_c a_c f_c
  /// exactly, a_c = sum_e w_ec A_e the grid ice area.
  std::vector<double> to_elements_per_ice_area(const std::vector<double>& grid_values) const;
  /// Distribute cell totals Q_c (J, kg, ...) to elements in proportion to each element's
  /// share of the cell's ice area: q_e = A_e sum_c w_ec Q_c / a_c. sum_e q_e = sum_c Q_c over
  /// cells with ice; the total of Q_c in cells without ice is returned in *left_on_grid.
  std::vector<double> distribute_extensive(const std::vector<double>& cell_totals,
                                           std::span<const double> element_ice_area,
                                           double* left_on_grid) const;

 private:
  Matrix w_;  // own columns only
  std::size_t n_ = 0, lo_ = 0;
  std::vector<std::size_t> off_;  // every rank's block
  std::vector<std::uint8_t> mapped_;
  std::vector<std::int64_t> unmapped_ids_;
  const Comm* comm_ = nullptr;
  // The plan of the grid sums, made by build(): every cell is summed by the lowest rank whose
  // own elements reach it (its owner); the other ranks reaching it send their sums there.
  void plan_sums(std::size_t cells);
  std::vector<std::size_t> cells_;         // the cells the own columns reach, ascending
  std::vector<std::uint32_t> entry_slot_;  // per stored weight: its cell's index in cells_
  std::vector<std::size_t> owned_;         // slots of the cells this rank sums
  std::vector<std::vector<std::size_t>> send_, recv_;  // per rank: slots sent, slots received
  std::vector<std::size_t> gathered_cells_;            // every rank's owned cells, in rank order
  std::vector<std::size_t> owned_counts_;              // per rank
  mutable SlotSums sums_;  // to_grid's accumulators, kept between calls (no page faults)
};

/// Ice on the grid after element -> grid remap (PHYSICS §7). Extensive per cell; land cells 0.
struct GridIceState {
  std::vector<double> ice_area;     // a_c = sum w A_e, m2
  std::vector<double> ice_volume;   // m3
  std::vector<double> snow_volume;  // m3
  std::vector<double> mass;         // sum w m_e, kg
  std::vector<double> momentum_x;   // sum w m_e vx_e, kg m s-1
  std::vector<double> momentum_y;
  std::vector<double> concentration;  // min(a_c / cell_area, 1), fraction; 0 on land
  std::vector<double> thickness;      // volume / ice area, m; NaN where a_c = 0
  std::vector<double> u, v;           // momentum / mass, m s-1; NaN where mass = 0
  double clipped_area = 0.0;          // sum_c max(a_c - cell_area, 0), m2 (the capped amount)
  double max_concentration = 0.0;     // max_c a_c / cell_area before the cap
  double element_ice_area = 0.0;      // sum of A_e over mapped elements, m2
  double element_ice_volume = 0.0;    // m3
};

GridIceState remap_ice_state(const Grid& grid, const ElementStore& store,
                             const RemapWeights& weights);

/// Bilinear, land-aware sampling of cell-centred grid fields at points (element centres).
/// The four centres around a point get bilinear weights; land cells drop out and the rest
/// are renormalised. Beyond the outermost centres the stencil is clamped (constant
/// extrapolation to the grid edge). When all four are land, the nearest ocean cell centre
/// within two cells is used; when there is none, build() throws floes::Error naming the point.
/// In a periodic direction the stencil wraps between the last and the first centre instead.
class GridSampler {
 public:
  void build(const Grid& grid, std::span<const double> x, std::span<const double> y,
             bool periodic_x = false, bool periodic_y = false);
  /// Convenience: the centres of all elements of a store.
  void build(const Grid& grid, const ElementStore& store, bool periodic_x = false,
             bool periodic_y = false) {
    build(grid, store.x, store.y, periodic_x, periodic_y);
  }
  std::vector<double> sample(const std::vector<double>& grid_field) const;
  std::size_t point_count() const { return idx_.size() / 4; }

 private:
  std::vector<std::int64_t> idx_;  // 4 per point
  std::vector<double> w_;          // 4 per point
  std::size_t cells_ = 0;
};

}  // namespace floes
