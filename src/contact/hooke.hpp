#pragma once
// `hooke`: linear spring-dashpot contact with a tangential spring (history) and Coulomb
// friction, a lab contact model for verification scenes (PHYSICS §5, "Lab contact models").
// Parameter meanings equal those of LAMMPS pair gran/hooke/history (Kn, Kt, gamma_n,
// gamma_t, xmu, dampflag), so the same scene runs in both codes.
//
// For elements i, j with separation d = x_i - (x_j + shift), r = |d|, unit normal
// n = d / r (from j to i) and overlap delta = r_i + r_j - r > 0:
//   v_rel = v_i - v_j,   v_n = v_rel . n          (v_n < 0: approaching)
//   normal force on i      F_n = (kn delta - m_eff gamma_n v_n) n          (N)
//   contact-point velocity  v_c = v_rel + (r_i omega_i + r_j omega_j) (n_y, -n_x)
//   tangential velocity     v_t = v_c - (v_c . n) n
//   spring                  xi <- xi + v_t dt, then projected onto the tangent plane
//                           xi <- xi - (xi . n) n                           (m)
//   trial tangential force  F_t = -(kt xi + m_eff gamma_t v_t)              (N)
//   Coulomb cap: if |F_t| > mu |F_n|, F_t is scaled to mu |F_n| and the spring is rescaled to
//   match it: xi <- s (xi + m_eff gamma_t v_t / kt) - m_eff gamma_t v_t / kt, s = mu|F_n|/|F_t|
//   force on i F_n + F_t, on j the opposite; torque on each element from F_t acting at its
//   contact point: tau_i = -r_i (n x F_t), tau_j = -r_j (n x F_t)  (anticlockwise positive).
// m_eff = m_i m_j / (m_i + m_j), or the mobile element's mass when the other is fixed.
// Out of contact the force is zero and the spring is reset to zero.
// For a binary collision the normal motion is a damped oscillator with natural frequency
// w0 = sqrt(kn / m_eff) and damping ratio zeta = gamma_n / (2 w0): restitution
// e = exp(-zeta pi / sqrt(1 - zeta^2)), contact time pi / (w0 sqrt(1 - zeta^2)).
#include <cmath>
#include <string_view>
#include <utility>
#include <vector>

#include "contact/contact_model.hpp"
#include "neighbors/isa.hpp"
#include "neighbors/pair_history.hpp"

namespace floes {

struct HookeParams {
  double kn = 0.0;       // normal stiffness, N m-1
  double kt = 0.0;       // tangential stiffness, N m-1 (LAMMPS default 2/7 kn)
  double gamma_n = 0.0;  // normal damping rate, s-1 (damping force m_eff gamma_n v_n)
  double gamma_t = 0.0;  // tangential damping rate, s-1 (LAMMPS default gamma_n / 2)
  double mu = 0.0;       // Coulomb friction coefficient, 1
  bool tangential_damping = true;  // LAMMPS dampflag: false sets gamma_t to zero

  /// LAMMPS defaults for NULL kt, gamma_t: kt = 2/7 kn, gamma_t = gamma_n / 2.
  static HookeParams lammps(double kn, double gamma_n, double mu, bool tangential_damping = true);
  /// gamma_n from the normal damping ratio zeta of a pair of reduced mass m_eff (kg):
  /// gamma_n = 2 zeta sqrt(kn / m_eff); kt = 2/7 kn and gamma_t = gamma_n / 2 as in LAMMPS.
  static HookeParams from_damping_ratio(double kn, double zeta, double m_eff, double mu);
  /// Throws ConfigError naming the parameter when a value is negative or not finite.
  void validate() const;
};

/// Values of one pair for the kernel. d = x_i - (x_j + shift).
struct HookePairState {
  double dx, dy;          // separation, m
  double dvx, dvy;        // v_i - v_j, m s-1
  double r_i, r_j;        // radii, m
  double omega_i, omega_j;  // angular velocities, rad s-1
  double m_eff;           // reduced mass, kg
  double xi_x, xi_y;      // tangential spring before the step, m
};

struct HookePairResult {
  double fx, fy;              // force on i (on j: the opposite), N
  double torque_i, torque_j;  // N m
  double xi_x, xi_y;          // tangential spring after the step, m
};

/// The hooke kernel for one pair over a sub-step dt (s). Branch-free: a pair out of contact
/// returns zero force and a zero spring.
inline HookePairResult hooke_pair(const HookeParams& p, const HookePairState& s, double dt) {
  const double rsq = s.dx * s.dx + s.dy * s.dy;
  const double radsum = s.r_i + s.r_j;
  const bool touching = rsq < radsum * radsum;
  const double rinv = 1.0 / std::sqrt(rsq);
  const double r = rsq * rinv;
  const double nx = s.dx * rinv, ny = s.dy * rinv;
  const double vn = s.dvx * nx + s.dvy * ny;
  const double fn = p.kn * (radsum - r) - s.m_eff * p.gamma_n * vn;  // along n, N
  // Contact-point relative velocity, tangential part.
  const double wr = s.r_i * s.omega_i + s.r_j * s.omega_j;
  const double vtx = s.dvx - vn * nx + wr * ny;
  const double vty = s.dvy - vn * ny - wr * nx;
  // Spring: integrate, then project onto the tangent plane.
  double xix = s.xi_x + vtx * dt, xiy = s.xi_y + vty * dt;
  const double xin = xix * nx + xiy * ny;
  xix -= xin * nx;
  xiy -= xin * ny;
  const double gt = s.m_eff * p.gamma_t;
  double ftx = -(p.kt * xix + gt * vtx);
  double fty = -(p.kt * xiy + gt * vty);
  const double ft2 = ftx * ftx + fty * fty;
  const double cap = p.mu * std::fabs(fn);
  const bool slip = ft2 > cap * cap;
  // Slip: scale the force to the cap and the spring to match (see the header comment).
  const double scale = slip ? cap / std::sqrt(ft2) : 1.0;
  const double c = p.kt > 0 ? s.m_eff * (p.gamma_t / p.kt) : 0.0;  // m_eff gamma_t / kt, s
  const double sxix = scale * (xix + c * vtx) - c * vtx;
  const double sxiy = scale * (xiy + c * vty) - c * vty;
  xix = slip ? sxix : xix;
  xiy = slip ? sxiy : xiy;
  ftx *= scale;
  fty *= scale;
  const double nxft = nx * fty - ny * ftx;  // (n x F_t)_z
  HookePairResult out;
  out.fx = touching ? fn * nx + ftx : 0.0;
  out.fy = touching ? fn * ny + fty : 0.0;
  out.torque_i = touching ? -s.r_i * nxft : 0.0;
  out.torque_j = touching ? -s.r_j * nxft : 0.0;
  out.xi_x = touching ? xix : 0.0;
  out.xi_y = touching ? xiy : 0.0;
  return out;
}

/// The `hooke` ContactModel over a NeighborList's PairList. Keeps the tangential spring per
/// pair (xi_x, xi_y, aligned with the pair list) and the pair's reduced mass.
class HookeContact : public ContactModel {
 public:
  explicit HookeContact(const HookeParams& params);

  std::string_view name() const override { return "hooke"; }
  void on_rebuild(const ElementStore& elements, const PairList& pairs) override;
  void add_forces(ElementStore& elements, const PairList& pairs, const Domain& domain,
                  double dt) override;
  /// max(kn, kt), N m-1.
  double max_stiffness(const ElementStore& elements) const override;
  /// Parallel windows: the springs and reduced masses of the local pairs (copied, not
  /// recomputed); pack/unpack the non-zero springs of the canonical pairs.
  std::unique_ptr<ContactModel> localize(const ElementStore& full_elements,
                                         const PairList& full_pairs,
                                         const ElementStore& local_elements,
                                         const PairList& local_pairs, const LocalView& view,
                                         ContactModel* spare) const override;
  void pack_window(const ElementStore& local_elements, const PairList& local_pairs,
                   const LocalView& view, std::vector<char>& out) const override;
  /// A full pair index and two springs.
  std::size_t pack_bytes_per_pair() const override {
    return sizeof(std::uint32_t) + 2 * sizeof(double);
  }
  void unpack_window(const ElementStore& full_elements, const PairList& full_pairs,
                     const std::vector<std::span<const char>>& packed) override;
  /// The two-pass forces of a window (force_split.hpp).
  bool splits_forces() const override { return true; }
  bool changes_footprints() const override { return false; }
  bool acts_after_substep() const override { return false; }
  void add_forces_owned(ElementStore& elements, const PairList& pairs, const ForceSplit& split,
                        const Domain& domain, double dt) override;
  void add_forces_ghost(ElementStore& elements, const PairList& pairs, const ForceSplit& split,
                        const Domain& domain, double dt) override;
  /// One pair's force on i (on j: minus it) and torques, kept between the two passes.
  struct PairForce {
    double fx, fy, ti, tj;
  };

  /// Recompute the reduced mass of every listed pair from the store (call after masses or
  /// kinds change between rebuilds; on_rebuild does it).
  void update_masses(const ElementStore& elements, const PairList& pairs);
  /// Throws std::logic_error when on_rebuild was not called for this list.
  void check_aligned(const PairList& pairs) const;
  void check_aligned_size(std::size_t n) const;

  const HookeParams& params() const { return params_; }
  /// Instruction-set level of the pair loop: the best the CPU supports unless set. Every
  /// level gives bit-for-bit the same forces and springs. Throws ConfigError for a level
  /// the CPU lacks.
  void set_isa(Isa isa);
  Isa isa() const { return isa_; }
  const AlignedVector<double>& spring_x() const { return xi_x_; }
  const AlignedVector<double>& spring_y() const { return xi_y_; }
  const PairHistory& history() const { return history_; }

  /// Springs, reduced masses and pair matching, for an exact restart.
  struct State {
    bool tracking = false;
    std::vector<double> xi_x, xi_y, m_eff;
    PairHistory::State history;
  };
  State state() const {
    return {tracking_, to_std_vector(xi_x_), to_std_vector(xi_y_), to_std_vector(m_eff_),
            history_.state()};
  }
  void restore(State s) {
    tracking_ = s.tracking;
    xi_x_.assign(s.xi_x.begin(), s.xi_x.end());
    xi_y_.assign(s.xi_y.begin(), s.xi_y.end());
    m_eff_.assign(s.m_eff.begin(), s.m_eff.end());
    history_.restore(std::move(s.history));
  }
  /// Number of listed pairs that overlap (r < r_i + r_j) in the store's current state.
  static std::size_t count_contacts(const ElementStore& elements, const PairList& pairs);

 private:
  HookeParams params_;
  Isa isa_ = Isa::Baseline;
  PairHistory history_;
  bool tracking_ = false;
  AlignedVector<double> xi_x_, xi_y_, m_eff_;  // per pair, in list order
  std::vector<PairForce> kept_, ghost_;  // two-pass forces: results between the passes
};

}  // namespace floes
