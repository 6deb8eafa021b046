#pragma once
// The two solvers of the implicit ocean-drag half kick (PHYSICS §2; docs/science-dynamics.md
// "Solving the half kick"). `half_kick` (external_forces.hpp) calls the quartic solver for the
// drag kicks; both are declared here for the tests and the benchmark that compare them.
#include <cstddef>

#include "forcing/external_forces.hpp"
#include "neighbors/isa.hpp"

namespace floes {

/// The per-element 2-D Newton iteration on the 2×2 system (Jacobian of the quadratic drag),
/// from v_old until a step changes v by < 1e-10 of itself (at most 30 steps). The solver of
/// every kick before the quartic one, and its fallback. Any KickKind.
void half_kick_newton(KickKind kind, const OceanDragParams& ocean, const KickArrays& a, double tau);

/// The drag kicks (KickKind::Drag, DragCoriolis) as one scalar quartic per element for the
/// relative speed s = |u_w − v|, solved by three Halley steps from a closed-form lower bound,
/// vectorised over elements at instruction-set level `isa` (neighbors/isa.hpp; every level gives
/// the same bits). Elements whose last Halley step is not below 1e-6 of s, or with
/// p = α cos θ_w + β sin θ_w < 0 (outside the range where the quartic is monotone), are solved
/// again by half_kick_newton. Explicit and Coriolis kicks go to half_kick_newton (one linear
/// solve). `fallbacks`, when given, receives the number of elements solved by the fallback.
void half_kick_quartic(KickKind kind, const OceanDragParams& ocean, const KickArrays& a, double tau,
                       Isa isa, std::size_t* fallbacks = nullptr);

/// The level half_kick uses: the best this CPU supports (chosen once).
Isa kick_isa();

}  // namespace floes
