#pragma once
// The `hopkins` ContactModel (PHYSICS §4 and §5): Hopkins bonds for bonded pairs (a contiguous
// loop over the BondTable), the unbonded elastic-plastic contact with Coulomb friction for
// every other touching pair of the PairList, ridging after the position update, and bond
// failure (partial and full) checked at both ends of the intact span every sub-step.
#include <cstdint>
#include <limits>
#include <string_view>
#include <utility>
#include <vector>

#include "bonds/bond_table.hpp"
#include "contact/contact_model.hpp"
#include "contact/hopkins_bond.hpp"
#include "contact/hopkins_ridge.hpp"
#include "neighbors/isa.hpp"
#include "parallel/exact_sum.hpp"

namespace floes {

class Schema;
class Config;

enum class BondCalibration { Hexagonal, Direct };
enum class StrengthLaw { Constant, PowerLaw };

/// Parameters of the hopkins contact model (config keys contact.hopkins.*).
struct HopkinsParams {
  double E = 1.0e9;  // continuum Young's modulus of the ice, Pa
  double nu = 0.3;   // continuum Poisson ratio, 1
  BondCalibration calibration = BondCalibration::Hexagonal;
  double sigma_t0 = 5.0e5;  // tensile strength, Pa (sigma_t = sigma_t0 h_b, N m-1)
  double sigma_c0 = 2.5e6;  // compressive strength, Pa
  double friction_angle = 0.5235987755982988;  // Mohr-Coulomb friction angle phi, rad
  StrengthLaw strength = StrengthLaw::Constant;
  double strength_h_ref = 1.0;      // reference thickness of the power law, m
  double strength_exponent = -0.5;  // n in sigma = sigma_0 (h_b / h_ref)^n, 1
  double zeta_b = 0.2;              // bond damping ratio of the pair's critical damping, 1
  double chi_eps = 1e-3;            // the bond breaks when chi2 - chi1 < chi_eps, 1
  bool failure = true;              // false: bonds never fail (calibration, elastic tests)
  double mu = 0.5;                  // Coulomb friction of unbonded contacts, 1
  double c_r = 2.6e4;               // ridging strength per unit thickness, N m-2
  double zeta_c = 0.2;              // damping ratio of unbonded contacts, 1
  bool ridging = true;     // false: unbonded contacts stay elastic (no cap, no plastic overlap)
  double bond_gap = 0.01;  // random packings: bond discs with gap < bond_gap min(r_i, r_j), 1
  // initial_bonds = tessellation: neighbours with a gap above tessellation_gap min(r_i, r_j)
  // are not bonded, and a bond is at most 2 min(r_i, r_j) wide (an edge across a void), 1
  double tessellation_gap = 0.1;

  double shear_modulus() const { return E / (2.0 * (1.0 + nu)); }  // Pa
  /// Kernel parameters; without ridging the contact is purely elastic (no P_r cap).
  HopkinsContactParams contact_params() const {
    return {E, shear_modulus(), ridging ? c_r : std::numeric_limits<double>::infinity(), mu,
            zeta_c};
  }
};

class HopkinsContact final : public ContactModel {
 public:
  explicit HopkinsContact(const HopkinsParams& p);

  /// Declares contact.hopkins.{E, nu, calibration, sigma_t0, sigma_c0, friction_angle, strength,
  /// strength_h_ref, strength_exponent, zeta_b, chi_eps, failure, mu, c_r, zeta_c, ridging,
  /// bond_gap}.
  static void declare_config(Schema& schema);
  /// Reads and cross-checks the keys (throws ConfigError naming the key).
  static HopkinsParams params_from_config(const Config& config);

  std::string_view name() const override { return "hopkins"; }
  void on_rebuild(const ElementStore& elements, const PairList& pairs) override;
  void add_forces(ElementStore& elements, const PairList& pairs, const Domain& domain,
                  double dt) override;
  double max_stiffness(const ElementStore& elements) const override;
  void after_substep(ElementStore& elements, const PairList& pairs, const Domain& domain,
                     double dt) override;
  /// Parallel windows: the local copy holds the bonds with an owned element, their constants
  /// and the pair state exactly as this model has them. Packed per window: the canonical
  /// pairs' history, the canonical bonds' failure events and final spans, and the exact sum of
  /// the canonical pairs' ridged area (merged exactly: the serial bits on any rank count).
  std::unique_ptr<ContactModel> localize(const ElementStore& full_elements,
                                         const PairList& full_pairs,
                                         const ElementStore& local_elements,
                                         const PairList& local_pairs, const LocalView& view,
                                         ContactModel* spare) const override;
  void pack_window(const ElementStore& local_elements, const PairList& local_pairs,
                   const LocalView& view, std::vector<char>& out) const override;
  // pack_bytes_per_pair: none given. Only pairs in contact (or with a plastic overlap) carry
  // a history, and in a bonded sheet most listed pairs are bonded ones without: sizing the
  // buffers for every pair (32 bytes each) would hold ~0.14 GB per rank at 1M elements (3.0M
  // pairs on 2 ranks) that the packs never use.
  void unpack_window(const ElementStore& full_elements, const PairList& full_pairs,
                     const std::vector<std::span<const char>>& packed) override;
  std::vector<AlignedVector<double>*> deferred_halo_fields(ElementStore& local_elements) override;
  void after_halo(ElementStore& local_elements, const PairList& local_pairs) override;
  /// Two passes in a window (contact_model.hpp). The local copy orders its bonds with both
  /// elements owned first; the owned pass runs those and the unbonded contacts between owned
  /// elements, the ghost pass the bonds and contacts with a ghost. Each *border* element (an
  /// owned element with a bond or pair to a ghost) gets its sums in the ghost pass, from the
  /// kept results of both passes, in the serial order (the full table's runs of bonds, then
  /// the unbonded contacts in list order); every other owned element gets them in the owned
  /// pass as in add_forces. The owned pass reads no ghost value: the ridged footprints that
  /// come with the halo enter only pairs with a ghost (after_halo adjusts only those).
  bool splits_forces() const override { return true; }
  bool changes_footprints() const override { return p_.ridging; }
  bool needs_force_split() const override { return false; }
  void add_forces_owned(ElementStore& local_elements, const PairList& local_pairs,
                        const ForceSplit& split, const Domain& domain, double dt) override;
  void add_forces_ghost(ElementStore& local_elements, const PairList& local_pairs,
                        const ForceSplit& split, const Domain& domain, double dt) override;

  /// Initial bonds of a random packing: every pair with gap below bond_gap * min(r_i, r_j),
  /// width 2 min(r_i, r_j). Returns the number created.
  std::size_t create_bonds_by_gap(const ElementStore& e, const Domain& domain) {
    return bonds_.create_by_gap(e, domain, 0.0, 1.0, p_.bond_gap);
  }
  /// Initial bonds from the shared power-diagram edges (width = edge length) of discs no
  /// farther apart than tessellation_gap * min(r_i, r_j) (BondTable::create_from_tessellation).
  std::size_t create_bonds_from_tessellation(const ElementStore& e, const Domain& domain,
                                             const std::vector<BondSpec>& edges) {
    return bonds_.create_from_tessellation(e, domain, edges, p_.tessellation_gap);
  }
  /// World-frame end points of bond b (rotations cos/sin of the two elements' angles) and
  /// the nearest-image centre separation x_j − x_i.
  static BondWorld bond_world(const BondTable& t, std::size_t b, const ElementStore& e,
                              const Domain& domain, double ci, double si, double cj, double sj);
  /// The bond table. The bond pass caches which blocks of bonds are intact over their whole
  /// width and the bonds' constants: after changing spans, bonds or elements through this
  /// reference (other than by adding bonds), call on_rebuild() (or restore()).
  BondTable& bonds() { return bonds_; }
  const BondTable& bonds() const { return bonds_; }
  const HopkinsParams& params() const { return p_; }

  /// Model time stamped on failure events (s). after_substep advances it by dt; the Model may
  /// set it to its clock at any time.
  void set_time(double t) { time_ = t; }
  double time() const { return time_; }

  /// Instruction-set level of the bond mechanics and the element sincos (neighbors/isa.hpp):
  /// the best the CPU supports at construction (the baseline when built with
  /// -DFLOES_BOND_DISPATCH=OFF). Every level gives the same results bit for bit. set_isa throws
  /// ConfigError for a level the CPU lacks.
  Isa isa() const { return isa_; }
  void set_isa(Isa isa);

  /// Per-bond stiffnesses and strengths derived from the parameters and h_b, L, l0.
  BondStiffness stiffness(std::size_t bond) const;
  BondStrength strength(std::size_t bond) const;

  /// Elastic energy stored in the intact bonds (J), and in unbonded contacts' normal springs.
  double elastic_energy(const ElementStore& elements, const Domain& domain) const;
  /// Ice area removed by ridging since construction (m2): an exact sum of the pairs' losses,
  /// rounded once, so it does not depend on the order in which pairs are visited.
  double ridged_area() const { return ridged_.value(); }
  /// Per-pair plastic overlap of the current pair list (m), aligned with the PairList.
  const std::vector<HopkinsContactHistory>& pair_history() const { return hist_; }

  /// Bonds, per-bond constants, per-pair history and clocks, for an exact restart.
  struct State {
    BondTable bonds;
    std::vector<double> kn, ks, sig_t, sig_c, cn, cs;
    std::uint64_t bond_version = ~0ull;
    std::vector<IdPair> keys;
    std::vector<HopkinsContactHistory> hist;
    std::vector<std::int32_t> pair_bond, bond_pair;
    std::vector<std::uint32_t> free_pairs;
    double time = 0;
    ExactSum ridged_area;  // exact: the same for any split of the pairs over ranks
  };
  State state() const {
    return {bonds_, kn_,   ks_,        sig_t_,     sig_c_,      cn_,   cs_,    bond_version_,
            keys_,  hist_, pair_bond_, bond_pair_, free_pairs_, time_, ridged_};
  }
  void restore(State s) {
    bonds_ = std::move(s.bonds);
    kn_ = std::move(s.kn);
    ks_ = std::move(s.ks);
    sig_t_ = std::move(s.sig_t);
    sig_c_ = std::move(s.sig_c);
    cn_ = std::move(s.cn);
    cs_ = std::move(s.cs);
    bond_version_ = s.bond_version;
    keys_ = std::move(s.keys);
    hist_ = std::move(s.hist);
    pair_bond_ = std::move(s.pair_bond);
    bond_pair_ = std::move(s.bond_pair);
    free_pairs_ = std::move(s.free_pairs);
    time_ = s.time;
    ridged_ = s.ridged_area;
    flags_valid_ = false;  // the spans may differ from the cached block flags
    ridge_valid_ = false;  // no contact pass has seen this state yet
  }

 private:
  void refresh_bond_constants(const ElementStore& e);
  /// sin, cos of every element's angle (update_trig_range over all of them).
  void update_trig(const ElementStore& e) const;
  BondWorld world(const ElementStore& e, const Domain& domain, std::size_t b) const {
    return bond_world(bonds_, b, e, domain, cos_[bonds_.i[b]], sin_[bonds_.i[b]], cos_[bonds_.j[b]],
                      sin_[bonds_.j[b]]);
  }
  /// kAll: every bond or contact, scattered into e.fx, e.fy, e.torque. In a window's two
  /// passes: kOwned scatters too and keeps the results of those with a border element; kStore
  /// (the bonds and contacts with a ghost) only keeps them.
  enum class Pass { kAll, kOwned, kStore };
  /// The bonds [begin, end), block by block: gather, branch-free force, torques and failure
  /// flag per bond, the scalar path for flagged bonds, scatter in bond order.
  template <Pass P>
  void bond_pass(ElementStore& e, const Domain& domain, std::size_t begin, std::size_t end);
  /// The unbonded contacts of `list` (pair indices).
  template <Pass P>
  void contact_pass(ElementStore& e, const PairList& pairs, const std::vector<std::uint32_t>& list,
                    double dt);
  /// The block of bond b: a window's ghost bonds start a block of their own.
  std::size_t block_of(std::size_t b) const;
  /// sin, cos of the elements [lo, hi) (a window's passes: the owned ones, then the ghosts).
  void update_trig_range(const ElementStore& e, std::size_t lo, std::size_t hi) const;
  /// The plastic overlap of pair k takes up its elements' radius changes dr_.
  void adjust_plastic_overlap(const PairList& pairs, std::size_t k);
  /// Local copy: the split of localize() (bond order, border elements, the replay terms).
  void build_split(const PairList& local_pairs);
  /// Which blocks of bonds are all intact over their full width (the fast path).
  void refresh_block_flags();
  /// Whether k_s / k_n, sigma_c / sigma_t, c_s / c_n are global constants (to 8 ulp), and
  /// their values: the bond pass then reads fewer arrays.
  bool check_ratios(double r[3]) const;
  /// One bond by the reference path: failure check (partial/full, recorded), then force.
  /// Returns false when the bond broke.
  bool bond_scalar(const ElementStore& e, const Domain& domain, std::size_t b, BondForce& out);

  HopkinsParams p_;
  HopkinsContactParams cp_;
  double tan_phi_;
  Isa isa_;
  BondTable bonds_;
  // derived per-bond constants (valid for bonds_.version() == bond_version_)
  std::vector<double> kn_, ks_, sig_t_, sig_c_;
  // bond damping coefficients per unit intact fraction: c = 2 zeta_b sqrt(m_red k L), N s m-1
  // (masses as of the last refresh: on_rebuild, or when bonds were added or removed)
  std::vector<double> cn_, cs_;
  std::uint64_t bond_version_ = ~0ull;
  // per-pair state aligned with the PairList given to on_rebuild
  std::vector<IdPair> keys_;
  std::vector<HopkinsContactHistory> hist_;
  std::vector<std::int32_t> pair_bond_;    // bond index of the pair, -1 when not bonded
  std::vector<std::int32_t> bond_pair_;    // pair index of the bond, -1 when not listed
  std::vector<std::uint32_t> free_pairs_;  // pairs without an intact bond (contact loops)
  // per pair: the plastic overlap's growth that the last contact pass found
  // (hopkins_ridge_increment of the pair's overlap then; 0 apart or within yield). The ridging
  // pass that follows applies it and skips the others. ridge_valid_: set by the contact
  // passes, cleared by after_substep (which otherwise computes every pair itself).
  std::vector<double> ridge_inc_;
  bool ridge_valid_ = false;
  // scratch
  mutable std::vector<double> cos_, sin_;  // cos, sin of each element's angle (scratch)
  std::vector<double> dA_;
  AlignedVector<double> dr_;
  // localize()'s maps from full bonds and pairs to a window's (scratch, kept for the next)
  mutable std::vector<std::int32_t> bond_local_scratch_;
  mutable std::vector<std::int64_t> pair_local_scratch_;
  // ridging: one element's footprint shrinks by dA (returns the radius change); the pairs'
  // plastic overlaps take up the radius changes dr_
  static double shrink_footprint(ElementStore& e, std::size_t n, double dA);
  void adjust_plastic_overlaps(const PairList& pairs);
  // 1 for a block of bonds that are all intact with chi1 = 0, chi2 = 1 (derived from the table;
  // valid while flags_valid_ and bonds_.version() == flags_version_; cleared when a span moves)
  std::vector<std::uint8_t> block_full_;
  std::uint64_t flags_version_ = ~0ull;
  bool flags_valid_ = false;
  bool ratios_ok_ = false;  // k_s / k_n, sigma_c / sigma_t, c_s / c_n the same for every bond
  double ratios_[3] = {0, 0, 0};
  double time_ = 0;
  ExactSum ridged_;  // area lost to ridging, m2 (exact sum over pairs and sub-steps)

  // ---- a local copy in a parallel window (localize); all empty/false in the full model
  bool window_ = false;
  std::vector<std::uint8_t> run_break_;  // 1: the full table has other bonds before this one
  bool inherit_ratios_ = false;          // the kernel choice of the full table, not this subset
  bool inherited_ok_ = false;
  double inherited_[3] = {0, 0, 0};
  std::vector<std::uint8_t> owned_;       // local element owned by this rank
  std::vector<std::uint32_t> ghosts_;     // the local elements it does not own
  bool ridged_here_ = false;              // owned footprints changed since the last after_halo()
  std::vector<std::uint32_t> event_bond_;    // the local bond of each logged (full) failure
  std::vector<std::uint8_t> span_moved_;     // per local bond: 1 = failed in this window
  std::vector<std::uint32_t> span_partial_;  // per local bond: its partial failures here
  std::vector<std::uint32_t> moved_bonds_;   // the bonds with span_moved_, in order of failure
  std::vector<std::uint32_t> bond_full_;   // local bond -> its index in the full table
  // Two passes (add_forces_owned / add_forces_ghost): the bonds [0, split_at_) have both
  // elements owned, the rest a ghost (SIZE_MAX in the full model: one block layout)
  std::size_t split_at_ = std::numeric_limits<std::size_t>::max();
  std::size_t own_lo_ = 0, own_hi_ = 0;      // the owned elements, contiguous
  std::vector<std::uint8_t> border_;         // per local element: 1 = a border element
  std::vector<std::uint32_t> border_list_;   // the border elements
  std::vector<std::uint32_t> border_bonds_;  // bonds < split_at_ with a border element (ascending)
  // One end's term of a bond in the border sums, in the full table's order: kTermJ, or a
  // bond of a run of element i (kTermFirst starts the run's sum, kTermLast adds it).
  struct BondTerm {
    std::uint32_t n, slot, kind;
  };
  static constexpr std::uint32_t kTermJ = 1, kTermFirst = 2, kTermLast = 4;
  std::vector<BondTerm> bond_terms_;
  std::vector<BondForce> bond_res_;              // kept: border_bonds_, then the ghost bonds
  std::vector<std::int32_t> pair_slot_;          // per local pair: its kept result, -1: none needed
  std::vector<std::uint8_t> pair_ghost_;         // per local pair: 1 = a ghost end
  std::vector<std::uint32_t> ghost_pairs_;       // the pairs with a ghost end
  std::vector<std::uint32_t> free_ghost_;        // unbonded contacts with a ghost end
  std::vector<std::uint32_t> free_border_;       // unbonded contacts with a border end, list order
  std::vector<BondForce> pair_res_;              // kept contact results, by pair_slot_
  std::size_t free_mark_ = 0, border_mark_ = 0;  // list lengths before this sub-step's breaks
};

}  // namespace floes
