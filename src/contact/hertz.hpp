#pragma once
// `hertz` lab contact (PHYSICS §5, lab models): Hertz normal force with Mindlin tangential
// stiffness and Coulomb friction, for verification scenes (VERIFICATION D3).
//   F_n = (4/3) E* sqrt(R*) delta^(3/2),   1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j,
//   R* = r_i r_j / (r_i + r_j),
//   k_t = 8 G* sqrt(R* delta) (Mindlin 1949), 1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j,
//   |F_t| <= mu F_n.
// Both elements are treated as spheres of radius r (the classic 3D law used by 2D DEM tests);
// Johnson (1985), Contact Mechanics, §4.2 and §7.
#include <cmath>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "bonds/pair_key.hpp"
#include "contact/contact_model.hpp"

namespace floes {

class Schema;
class Config;

struct HertzParams {
  double E = 1.0e9;   // Young's modulus of both bodies, Pa
  double nu = 0.3;    // Poisson ratio, 1
  double mu = 0.5;    // Coulomb friction coefficient, 1
  double zeta = 0.0;  // normal damping ratio of the tangent stiffness' critical damping, 1
  double e_star() const { return E / (2.0 * (1.0 - nu * nu)); }  // Pa
  double g_star() const {
    const double G = E / (2 * (1 + nu));
    return G / (2.0 * (2.0 - nu));
  }  // Pa
};

/// Hertz normal force (N) at overlap delta (m) for reduced radius R* (m).
inline double hertz_normal_force(const HertzParams& p, double r_star, double delta) {
  if (delta <= 0) return 0.0;
  return (4.0 / 3.0) * p.e_star() * std::sqrt(r_star * delta) * delta;
}

/// The `hertz` ContactModel: spheres of radius r_e, tangential history keyed by id pair.
class HertzContact final : public ContactModel {
 public:
  explicit HertzContact(const HertzParams& p) : p_(p) {}
  /// contact.hertz.{E, nu, mu, zeta}
  static void declare_config(Schema& schema);
  static HertzParams params_from_config(const Config& config);

  std::string_view name() const override { return "hertz"; }
  void on_rebuild(const ElementStore& elements, const PairList& pairs) override;
  void add_forces(ElementStore& elements, const PairList& pairs, const Domain& domain,
                  double dt) override;
  double max_stiffness(const ElementStore& elements) const override;
  bool acts_after_substep() const override { return false; }

  /// Per-pair springs (aligned with the pair list) and the stiffness bound, for an exact restart.
  struct State {
    std::vector<IdPair> keys;
    std::vector<double> xi;
    double max_k = 0;
  };
  State state() const {
    State s{keys_, {}, max_k_};
    for (const History& h : hist_) s.xi.push_back(h.xi);
    return s;
  }
  void restore(State s) {
    keys_ = std::move(s.keys);
    hist_.resize(s.xi.size());
    for (std::size_t k = 0; k < s.xi.size(); ++k) hist_[k].xi = s.xi[k];
    max_k_ = s.max_k;
  }

 private:
  struct History {
    double xi = 0;  // tangential spring along k x n, m
  };
  HertzParams p_;
  std::vector<IdPair> keys_;
  std::vector<History> hist_;
  double max_k_ = 0;  // largest tangent stiffness of the last add_forces, N m-1 (max_stiffness
                      // also covers a 1 % overlap of the smallest disc)
};

}  // namespace floes
