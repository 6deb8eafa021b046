#pragma once
// Unbonded Hopkins contact with ridging and Coulomb friction (PHYSICS §5; Hopkins 1996,
// JGR 101 C8; Hopkins, Frankenstein & Thorndike 2004, JGR 109 C01032). Stateless kernels.
//
// Two discs i, j at distance d overlap by delta = r_i + r_j - d > 0. Along the contact
// length L_c = 4 r_i r_j / (r_i + r_j) the ice is elastic with stiffness per unit length
// k_e = E min(h_i, h_j) / (r_i + r_j) (N m-2) up to the ridging strength P_r = c_r h_r
// (N m-1, h_r the thinner thickness). The part of the overlap beyond the yield overlap is
// plastic: delta_p (history) grows so that the elastic force per length never exceeds P_r,
// and every increment of delta_p turns ice area Delta A = L_c Delta delta_p into thickness.
#include <algorithm>
#include <cmath>

namespace floes {

/// Material and process parameters of the unbonded contact.
struct HopkinsContactParams {
  double E = 1.0e9;    // Young's modulus of the ice, Pa
  double G = 3.85e8;   // shear modulus of the ice (tangential spring), Pa
  double c_r = 2.6e4;  // ridging strength per unit thickness, N m-2 (P_r = c_r h_r)
  double mu = 0.5;     // Coulomb friction coefficient, 1
  double zeta = 0.2;   // normal damping ratio of the pair's critical damping, 1
};

/// Geometry of a contact: L_c (m), k_e (N m-2), k_t (N m-2), P_r (N m-1).
struct HopkinsContactGeometry {
  double L_c, k_e, k_t, P_r;
};

/// h_i, h_j: thicknesses (m); for a coast (fixed) element pass the ice element's thickness.
inline HopkinsContactGeometry hopkins_contact_geometry(const HopkinsContactParams& p, double r_i,
                                                       double r_j, double h_i, double h_j) {
  const double rs = r_i + r_j;
  const double h = std::min(h_i, h_j);
  return {4.0 * r_i * r_j / rs, p.E * h / rs, p.G * h / rs, p.c_r * h};
}

/// Per-pair history of the unbonded contact.
struct HopkinsContactHistory {
  double xi_x = 0, xi_y = 0;  // tangential spring (displacement of j relative to i), m
  double delta_p = 0;         // plastic overlap not yet taken up by the footprint radii, m
};

/// Relative kinematics of the pair. n = (x_j - x_i)/d.
struct ContactKinematics {
  double nx, ny;  // unit normal from i to j
  double delta;   // overlap, m
  double vn;      // (v_j - v_i).n, m s-1 (negative when approaching)
  double vt;      // tangential slip rate of j's contact point relative to i's, m s-1 (along k x n)
};

struct ContactForce {
  double fx = 0, fy = 0;  // force on i, N (on j: the opposite)
  double ti = 0, tj = 0;  // torques on i and j, N m
  double fn = 0;          // normal force magnitude, N (compression positive)
};

/// Normal force (elastic-perfectly plastic in the overlap, viscous damping of critical ratio
/// zeta), Coulomb-capped tangential spring. Updates the tangential spring in `h`.
///   F_n = L_c min(k_e (delta - delta_p), P_r) - c_n vn,  c_n = 2 zeta sqrt(m_red L_c k_e)
///   xi <- xi projected on t + vt dt,  F_t = L_c k_t xi,  |F_t| <= mu F_n
/// Force on i: -F_n n + F_t; torques r_i (n x F_t) on i and r_j (n x F_t) on j.
inline ContactForce hopkins_contact_force(const HopkinsContactParams& p,
                                          const HopkinsContactGeometry& g,
                                          const ContactKinematics& k, double r_i, double r_j,
                                          double m_red, double dt, HopkinsContactHistory& h) {
  ContactForce out;
  const double de = std::max(0.0, k.delta - h.delta_p);
  const double kn = g.L_c * g.k_e;
  double fn = std::min(kn * de, g.L_c * g.P_r);
  fn -= 2.0 * p.zeta * std::sqrt(m_red * kn) * k.vn;
  fn = std::max(fn, 0.0);
  out.fn = fn;
  const double tx = -k.ny, ty = k.nx;
  // tangential spring: keep its tangential part, add this step's slip
  double xs = h.xi_x * tx + h.xi_y * ty + k.vt * dt;
  const double kt = g.L_c * g.k_t;
  double ft = kt * xs;
  const double cap = p.mu * fn;
  if (std::abs(ft) > cap) {
    ft = std::copysign(cap, ft);
    xs = kt > 0 ? ft / kt : 0.0;
  }
  h.xi_x = xs * tx;
  h.xi_y = xs * ty;
  out.fx = -fn * k.nx + ft * tx;
  out.fy = -fn * k.ny + ft * ty;
  out.ti = r_i * ft;  // n x (ft t) = ft
  out.tj = r_j * ft;
  return out;
}

/// Ridging of one pair after the position update: the elastic overlap beyond the yield
/// overlap delta_y = P_r / k_e becomes plastic. Returns the ice area lost by the pair,
/// Delta A = L_c Delta delta_p (m2), and grows h.delta_p by Delta delta_p.
/// The growth Delta delta_p = (delta - delta_p) - delta_y of the plastic overlap, 0 when the
/// elastic overlap is within the yield overlap (m).
inline double hopkins_ridge_increment(const HopkinsContactGeometry& g, double delta,
                                      double delta_p) {
  if (g.k_e <= 0) return 0.0;
  const double de = delta - delta_p;
  const double dy = g.P_r / g.k_e;
  if (de <= dy) return 0.0;
  return de - dy;
}

inline double hopkins_ridge_area_loss(const HopkinsContactGeometry& g, double delta,
                                      HopkinsContactHistory& h) {
  const double inc = hopkins_ridge_increment(g, delta, h.delta_p);
  if (inc == 0.0) return 0.0;
  h.delta_p += inc;
  return g.L_c * inc;
}

/// Share of the pair's area loss taken by element i: h_j / (h_i + h_j) (the thinner loses more).
inline double ridge_share_i(double h_i, double h_j) {
  return h_j / (h_i + h_j);
}

}  // namespace floes
