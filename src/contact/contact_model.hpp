#pragma once
// The contact-model slot (STYLE rule 2): one model chosen by name at initialization.
// Kernels are stateless functions of named parameters; a ContactModel applies its kernel over
// the pair list and keeps the per-pair history (tangential spring, ...), keyed by the
// global-id pair so it survives neighbor rebuilds, reordering and migration.
#include <string_view>

#include "core/domain.hpp"
#include "elements/element_store.hpp"
#include "neighbors/pair_list.hpp"

namespace floes {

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
  virtual void after_substep(ElementStore& elements, const PairList& pairs, const Domain& domain,
                             double dt) {}
};

}  // namespace floes
