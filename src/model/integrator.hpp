#pragma once
// Explicit velocity-Verlet pieces for lab scenes (PHYSICS §2 without drag and Coriolis):
//   half kick  v += (dt/2) F / m,  omega += (dt/2) torque / I
//   drift      x += dt v,          theta += dt omega
// Periodic positions are NOT wrapped here: NeighborList::build wraps them, because the image
// shifts of its pair list are valid only while no position jumps by a period. Between builds
// an element is at most skin / 2 outside the domain; wrap_positions() wraps explicitly (for
// output), after which the pair list must be rebuilt.
// Fixed elements never move: their inverse mass and inertia are 0 and a mobility mask of 0
// multiplies their velocity, so the loops carry no per-element branch.
// One sub-step is  half_kick, drift, (forces), half_kick.  kick_drift fuses the second half
// kick of one sub-step with the first half kick and the drift of the next (leapfrog form of
// the same scheme: identical positions and mid-step velocities).
#include <vector>

#include "core/domain.hpp"
#include "elements/element_store.hpp"
#include "forcing/external_forces.hpp"

namespace floes {

/// Per-element 1/m, 1/I and mobility (1 mobile, 0 fixed), refreshed after any change of
/// mass, inertia, kind or element order (reorder, add, remove).
struct InverseMass {
  std::vector<double> inv_mass;     // kg-1, 0 for fixed
  std::vector<double> inv_inertia;  // kg-1 m-2, 0 for fixed
  std::vector<double> mobile;       // 1 or 0
  bool all_mobile = true;           // no fixed element: the kernels skip the mask (same bits)
  void update(const ElementStore& elements);
  std::size_t size() const { return mobile.size(); }
};

/// v += dt_half F / m, omega += dt_half torque / I (fixed: velocities set to 0).
void half_kick_explicit(ElementStore& elements, const InverseMass& inv, double dt_half);
/// Same, deriving the inverse masses on the fly (convenient, slower).
void half_kick_explicit(ElementStore& elements, double dt_half);

/// x += dt v, theta += dt omega for mobile elements (no wrapping, see above). Returns
/// dt * max |v| (m), a bound on any element's displacement, for NeighborList::needs_rebuild.
double drift(ElementStore& elements, const Domain& domain, double dt);
/// The same for elements [begin, end) only (a rank's owned elements in a parallel window).
double drift_range(ElementStore& elements, std::size_t begin, std::size_t end, double dt);
double drift(ElementStore& elements, const InverseMass& inv, const Domain& domain, double dt);

/// The half kick's arrays (forcing/external_forces.hpp) over all of store e and the
/// per-element forcing arrays of the same length (external force, ocean current, Coriolis
/// parameter, mobility); without the optional sub-step ocean stress.
KickArrays kick_arrays_of(ElementStore& e, std::vector<double>& fext_x, std::vector<double>& fext_y,
                          std::vector<double>& uw, std::vector<double>& vw,
                          std::vector<double>& coriolis, std::vector<std::uint8_t>& mobile);

/// The second half kick of one sub-step, the first half kick of the next (the same forces)
/// and the next drift, of elements [begin, begin + k.n) of e, whose kick arrays k are: bit for
/// bit half_kick twice, then drift_range (each element sees the same operations in the same
/// order), then the forces and torques of those elements set to zero for the next force
/// pass. The sweep runs in blocks of a few hundred elements, so that the second kick, the
/// drift and the clearing find the arrays in L1 cache: one pass over memory instead of four.
/// Only for the kicks with nothing between the two: no drag (k.stress_x unset) and no plastic
/// pass.
double kick_kick_drift(KickKind kind, const OceanDragParams& ocean, const KickArrays& k,
                       ElementStore& e, std::size_t begin, double tau, double dt);

/// Map every position into the domain along its periodic directions (invalidates the image
/// shifts of a pair list built before: rebuild after calling this).
void wrap_positions(ElementStore& elements, const Domain& domain);

/// Fused: v += dt_kick F / m, omega += dt_kick torque / I, then x += dt_drift v,
/// theta += dt_drift omega (no wrapping); F, torque are then cleared for the next force pass.
/// Returns dt_drift * max |v| (m).
double kick_drift(ElementStore& elements, const InverseMass& inv, const Domain& domain,
                  double dt_kick, double dt_drift);

/// Translational plus rotational kinetic energy of the mobile elements, J.
double kinetic_energy(const ElementStore& elements);

}  // namespace floes
