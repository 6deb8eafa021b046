#pragma once
// The contact-model slot (STYLE rule 2): one model chosen by name at initialization.
// Kernels are stateless functions of named parameters; a ContactModel applies its kernel over
// the pair list and keeps the per-pair history (tangential spring, ...), keyed by the
// global-id pair so it survives neighbor rebuilds, reordering and migration.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "contact/force_split.hpp"
#include "core/domain.hpp"
#include "elements/element_store.hpp"
#include "neighbors/pair_list.hpp"

namespace floes {

/// One rank's part of the elements during a parallel dynamics window (ARCHITECTURE
/// "Parallelism", model.cpp): the elements the rank owns (a contiguous block of the full
/// element order) and its ghosts (every element that shares a pair or a bond with an owned
/// one), copied in the full order, and the full list's pairs that touch an owned element.
/// Because the local order is the full order restricted, every owned element meets its pairs
/// and bonds in the same order as in the full (serial) problem: same sums, same bits.
struct LocalView {
  const std::vector<std::uint32_t>* element_full = nullptr;  // local element -> full index
  const std::vector<std::uint32_t>* pair_full = nullptr;     // local pair -> full pair index
  const std::vector<std::uint8_t>* owned = nullptr;          // 1: the local element is owned
  const std::vector<std::int64_t>* local_of = nullptr;       // full element -> local, or -1
  /// The pair or bond (lower local order index a) is this rank's to report: exactly one rank
  /// is canonical for each pair and bond of the full problem.
  bool canonical(std::uint32_t a, std::uint32_t b) const { return (*owned)[a < b ? a : b] != 0; }
};

class ContactModel {
 public:
  virtual ~ContactModel() = default;
  virtual std::string_view name() const = 0;
  /// The pair list was rebuilt (and elements possibly reordered): carry history over by id pair.
  virtual void on_rebuild(const ElementStore& elements, const PairList& pairs) = 0;
  /// Add contact forces and torques of every touching pair to fx, fy, torque.
  /// dt is the sub-step (the tangential spring integrates the slip velocity over it).
  virtual void add_forces(ElementStore& elements, const PairList& pairs, const Domain& domain,
                          double dt) = 0;
  /// The largest pair stiffness k (N/m) and the smallest reduced mass (kg) that bound the
  /// stable sub-step dt_stable = C_dt * sqrt(m_red / k) (PHYSICS §2).
  virtual double max_stiffness(const ElementStore& elements) const = 0;
  /// After the position update of a sub-step: plastic processes (ridging) that change state.
  /// Called after this sub-step's add_forces with the same positions and footprints (the
  /// half kick in between changes velocities only): a model may reuse what its contact pass
  /// found.
  virtual void after_substep(ElementStore& elements, const PairList& pairs, const Domain& domain,
                             double dt) {}
  /// Whether after_substep does anything. false: the Model may run the second half kick of a
  /// sub-step together with the first half kick of the next (integrator.hpp kick_kick_drift).
  virtual bool acts_after_substep() const { return true; }

  // ---- parallel dynamics windows (model.cpp). Between two synchronisations each rank runs
  // the sub-steps of its owned elements on a local copy of this model; at the end of the
  // window the per-pair and per-bond state each rank is canonical for is gathered back.

  /// A copy of this (full) model restricted to a rank's local elements and pairs, with exactly
  /// the per-pair and per-bond state and derived constants this model holds (nothing
  /// recomputed, so the window gives the serial bits). nullptr: the model has no windowed form
  /// (the Model then keeps every rank on the whole problem). spare: the last window's local
  /// copy, or null; its arrays' storage may be taken over (window_pack::recycle), its state is
  /// not used.
  virtual std::unique_ptr<ContactModel> localize(const ElementStore& full_elements,
                                                 const PairList& full_pairs,
                                                 const ElementStore& local_elements,
                                                 const PairList& local_pairs, const LocalView& view,
                                                 ContactModel* spare) const {
    return nullptr;
  }
  /// At most how many bytes per pair of the window pack_window writes for the pairs (its
  /// other entries are small): the Model sizes the close's buffers by it once, in the set-up,
  /// so that no close faults in fresh pages. 0: no estimate (e.g. when few pairs carry state
  /// and the buffers would mostly go unused).
  virtual std::size_t pack_bytes_per_pair() const { return 0; }
  /// On the local copy: append the state this rank is canonical for (view.canonical) to out.
  virtual void pack_window(const ElementStore& local_elements, const PairList& local_pairs,
                           const LocalView& view, std::vector<char>& out) const {}
  /// On the full model: apply what every rank packed (one buffer per rank, rank order), so
  /// that this model holds what the serial run would.
  virtual void unpack_window(const ElementStore& full_elements, const PairList& full_pairs,
                             const std::vector<std::span<const char>>& packed) {}
  /// On a local copy: per-element arrays of the local store that after_substep changed for
  /// owned elements and that the ghosts need before the next forces (ridged footprints). The
  /// Model sends them with the next sub-step's position halo (one message per neighbouring
  /// rank and sub-step) and at the close of the window, then calls after_halo(). Empty: none.
  virtual std::vector<AlignedVector<double>*> deferred_halo_fields(ElementStore& local_elements) {
    return {};
  }
  /// Whether after_substep may change footprints (radius, ice area) and so masses and
  /// inertias (ridging). false: the close of a window gathers positions, velocities and forces
  /// only, the footprints being those the window opened with.
  virtual bool changes_footprints() const { return true; }
  /// On a local copy, after the halo that carried deferred_halo_fields(): finish what depends
  /// on the ghosts' new values (every rank calls it at the same point).
  virtual void after_halo(ElementStore& local_elements, const PairList& local_pairs) {}
  /// On a local copy: whether the window may run the forces in two passes around the
  /// sub-step's halo message (force_split.hpp). The window then calls add_forces_owned (the
  /// work that needs no ghost; the ghosts' new values may not have arrived) before it waits for
  /// the halo, and add_forces_ghost (the rest) after after_halo(), instead of add_forces:
  /// together the same bits as add_forces. A model with deferred_halo_fields() must not read
  /// them for ghosts in the owned pass, and after_halo() must leave the state that pass read
  /// alone.
  virtual bool splits_forces() const { return false; }
  /// Whether the two passes read the ForceSplit of split_pairs: the window then reorders its
  /// pairs with split_pairs before localize(). false: the model splits its work itself in
  /// localize() and gets an empty ForceSplit.
  virtual bool needs_force_split() const { return true; }
  virtual void add_forces_owned(ElementStore& local_elements, const PairList& local_pairs,
                                const ForceSplit& split, const Domain& domain, double dt) {}
  virtual void add_forces_ghost(ElementStore& local_elements, const PairList& local_pairs,
                                const ForceSplit& split, const Domain& domain, double dt) {}
};

}  // namespace floes
