#pragma once
// Initial disc packings and the elements built from them (PHYSICS §1, §4).
//
// A packing is a set of discs (centre, footprint radius) inside the domain and in the ocean.
// Its power diagram (elements/power_diagram.hpp) gives each element its initial ice area A
// (the cell ∩ ocean area) and each neighbouring pair the shared edge length L used as the
// width of a bond. docs/user-guide-elements.md describes the packings and the element file.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/domain.hpp"
#include "elements/element_store.hpp"
#include "elements/power_diagram.hpp"

namespace floes {

class Schema;
class Config;

/// Disc centres and footprint radii, m.
struct Packing {
  std::vector<double> x, y, r;
  std::size_t size() const { return x.size(); }
  void push(double px, double py, double pr) {
    x.push_back(px);
    y.push_back(py);
    r.push_back(pr);
  }
};

/// True where (x, y) [m] is ocean. An empty predicate means: ocean everywhere.
using OceanPredicate = std::function<bool(double, double)>;

/// Where new discs may go.
struct Placement {
  /// Land as rectangles (e.g. the grid's land cells, land_rects_from_mask): tested exactly —
  /// with whole_disc_in_ocean a disc may not meet any rectangle, else its centre may not lie
  /// in one.
  std::vector<Rect> land;
  /// Land as a predicate, for shapes that are not rectangles: true where ocean (empty:
  /// everywhere). Tested at the centre and, with whole_disc_in_ocean, at 8 rim points (a
  /// land corner may then reach up to 0.3 r into a disc).
  OceanPredicate ocean;
  bool whole_disc_in_ocean = true;
  /// Existing elements (e.g. fixed coast elements) that new discs must not overlap.
  const Packing* existing = nullptr;
  /// Part of the domain to fill, m (default: the whole domain). A box narrower than the
  /// domain along a periodic direction is filled as if that direction were closed.
  std::optional<Rect> box;
};

/// Deterministic pseudo-random numbers, identical on every platform and compiler:
/// xoshiro256** (Blackman & Vigna 2018) seeded through splitmix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }

 private:
  std::uint64_t s_[4];
};

/// Hexagonal (triangular-lattice) packing of equal discs of radius r: rows a distance
/// sqrt(3) r apart, centres 2 r apart along a row, every other row shifted by r; the discs
/// touch their six neighbours. Along a closed direction as many rows / columns as fit are
/// laid, the block centred between the sides (the outermost discs are at least r inside).
/// Along a periodic side the lattice is laid from the side with spacing 2 r (and an even
/// number of rows along y); it wraps seamlessly when the period is a multiple of 2 r (x) or
/// of 2 sqrt(3) r (y), and otherwise leaves a gap narrower than one spacing at the seam.
struct HexagonalParams {
  double radius = 0;  // r, m
};
Packing hexagonal_packing(const Domain& domain, const HexagonalParams& params,
                          const Placement& placement = {});

/// Random polydisperse packing: radii uniform in [radius_min, radius_max]; centres drawn
/// uniformly until the disc area reaches area_fraction of the box (draws on land dropped);
/// then random sequential addition, largest first (each disc tries 30 more positions for
/// one clear of those placed); then overlaps are removed by Gauss–Seidel sweeps: each
/// overlapping pair is pushed apart along its centre line by its overlap (plus a small
/// gap), the smaller disc moving more (weights r_j^2 / (r_i^2 + r_j^2)); a move that would
/// leave the ocean is tried along x only and y only (sliding along a coast), halved and
/// quartered, then refused. Stops when every overlap is below overlap_tolerance *
/// radius_min; after max_iterations, discs still overlapping beyond it are removed (and counted).
/// Deterministic: the same seed gives the same packing bit for bit.
struct RandomPackingParams {
  double radius_min = 0;  // m
  double radius_max = 0;  // m
  std::uint64_t seed = 1;
  double area_fraction = 0.7;       // target sum(pi r^2) / box area, 1 (dense random ~0.84)
  double overlap_tolerance = 1e-3;  // largest overlap kept, as a fraction of radius_min, 1
  int max_iterations = 3000;
};
struct PackingStats {
  std::size_t drawn = 0;     // discs drawn
  std::size_t rejected = 0;  // draws refused (land, existing elements)
  std::size_t removed = 0;   // discs removed because an overlap stayed above tolerance
  int iterations = 0;        // relaxation sweeps made
  double max_overlap = 0;    // largest overlap left, as a fraction of radius_min, 1
  double area_fraction = 0;  // sum(pi r^2) / box area, 1
};
Packing random_packing(const Domain& domain, const RandomPackingParams& params,
                       const Placement& placement = {}, PackingStats* stats = nullptr);

/// Largest overlap r_i + r_j - |x_j - x_i| over all pairs (minimum image along periodic
/// directions), m; 0 when no discs overlap. Cell-list search, O(N).
double max_overlap(const Domain& domain, const Packing& packing);

// ---- elements from a packing -------------------------------------------------------------

/// Uniform initial ice state.
struct IceState {
  double thickness = 1.0;   // h0, m
  double snow_depth = 0.0;  // hs0, m
};

/// Optional per-element values (from an element file); an empty vector means "use the
/// uniform IceState / zero velocity / mobile / the power-diagram area".
struct ElementColumns {
  std::vector<double> thickness, snow_depth, vx, vy, area;  // m, m, m s-1, m s-1, m2
  std::vector<ElementKind> kind;
};

/// A neighbouring pair of new elements (store indices, i < j) and the length of the edge
/// their power-diagram cells share, m: the default bond width L (PHYSICS §4).
struct BondEdge {
  std::size_t i = 0, j = 0;
  double length = 0;
};

struct InitialElements {
  std::size_t first = 0;        // store index of the first new element
  std::size_t added = 0;        // elements added
  std::size_t dropped = 0;      // discs without ocean in their cell (not added)
  std::vector<BondEdge> edges;  // between new elements
  PackingStats packing;         // random packings only
};

/// Append one element per disc to `store`: A = the disc's cell ∩ ocean area (or the area
/// column), V = A h0, V_s = A hs0, radius r (the store sets eta = pi r^2 / A), kind Mobile
/// unless a kind column says otherwise. Fixed elements without an area column get
/// A = pi r^2. Discs whose cell has no ocean area are dropped (counted). `diagram` must
/// be the power diagram of exactly these discs (the first packing.size() cells of it).
/// Edges are renumbered to store indices.
InitialElements add_elements(ElementStore& store, const Packing& packing,
                             const PowerDiagram& diagram, const IceState& ice,
                             const ElementColumns& columns = {});

/// Pairs of store elements first..size()-1 whose gap |x_j - x_i| - r_i - r_j is at most
/// gap_tolerance (m; overlapping pairs included), with L = 2 min(r_i, r_j): the bond rule
/// PHYSICS §4 gives for random packings. Store indices, i < j, sorted; minimum image along
/// periodic directions.
std::vector<BondEdge> gap_pairs(const Domain& domain, const ElementStore& store, std::size_t first,
                                double gap_tolerance);

// ---- configuration -----------------------------------------------------------------------

/// Keys packing.* (kind, radius, radius_min, radius_max, seed, area_fraction,
/// overlap_tolerance, max_iterations, file, whole_disc_in_ocean, box) and ice.thickness,
/// ice.snow_depth.
void declare_packing_config(Schema& schema);

/// The scene's initial elements: the packing of packing.kind (hexagonal | random | file |
/// lammps | none) in `domain` outside `land`, its power diagram, the new elements appended to
/// `store`, and their shared-edge list for bonds. Elements already in `store` are obstacles
/// for placement; fixed ones (coast, on land cells) take no part in the power diagram, so
/// the new elements' areas add up to the ocean area (of packing.box); mobile ones keep their
/// cells. A relative packing.file is resolved
/// against the directory of the configuration file. Errors: ConfigError naming the key,
/// InputError naming the file and line.
InitialElements build_initial_elements(const Config& config, const Domain& domain,
                                       const std::vector<Rect>& land, ElementStore& store);

}  // namespace floes
