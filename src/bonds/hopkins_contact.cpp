#include "bonds/hopkins_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>

#include "bonds/sincos_block.hpp"
#include "contact/calibration.hpp"
#include "contact/window_pack.hpp"
#include "core/config.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"

namespace floes {

namespace {
// Instruction-set levels (neighbors/isa.hpp): the bond mechanics and the element sincos are
// compiled for the x86-64 baseline, AVX2 and AVX-512, and each HopkinsContact picks the best
// level its CPU supports (set_isa overrides). floes_bonds is compiled without FMA contraction
// (-ffp-contract=off, CMake option FLOES_BOND_FP_CONTRACT), so every level performs the same
// IEEE operations in the same order and the results are the same bits on every x86-64 CPU
// (test_bond_repro). FLOES_NO_DISPATCH (CMake -DFLOES_BOND_DISPATCH=OFF): the baseline only.
#if defined(FLOES_NO_DISPATCH)
#define FLOES_BOND_AVX2
#define FLOES_BOND_AVX512
#else
#define FLOES_BOND_AVX2 FLOES_TARGET_AVX2
#define FLOES_BOND_AVX512 FLOES_TARGET_AVX512
#endif

// tan of the friction angle from sincos_block (the C library's tan may round differently on
// CPUs where it picks an FMA variant)
double portable_tan(double a) {
  double s = 0, c = 0;
  sincos_block_at(Isa::Baseline, 1, &a, &s, &c);
  return s / c;
}
}  // namespace

HopkinsContact::HopkinsContact(const HopkinsParams& p)
    : p_(p), cp_(p.contact_params()), tan_phi_(portable_tan(p.friction_angle)), isa_(cpu_isa()) {
#if defined(FLOES_NO_DISPATCH)
  isa_ = Isa::Baseline;
#endif
  if (p_.calibration == BondCalibration::Hexagonal && (p_.nu > 1.0 / 3.0 + 1e-12 || p_.nu <= -1.0))
    throw ConfigError("contact.hopkins.nu = " + std::to_string(p_.nu) +
                      ": the hexagonal bond calibration can only represent -1 < nu <= 1/3; choose "
                      "nu in that range or set contact.hopkins.calibration: direct");
}

void HopkinsContact::declare_config(Schema& s) {
  const std::string k = "contact.hopkins.";
  s.add_double(k + "E", 1.0e9, "Pa", 0.0, std::nullopt,
               "Young's modulus of the ice (continuum value; see calibration)");
  s.add_double(k + "nu", 0.3, "1", -0.99, 0.5,
               "Poisson ratio of the ice; the hexagonal calibration needs nu <= 1/3");
  s.add_choice(k + "calibration", "hexagonal", {"hexagonal", "direct"},
               "hexagonal: bond stiffnesses chosen so that a hexagonal lattice has modulus E and "
               "Poisson ratio nu (docs/science-bonds.md); direct: k_n = E h_b / l0, "
               "k_s = G h_b / l0 as written in PHYSICS §4");
  s.add_double(k + "sigma_t0", 5.0e5, "Pa", 0.0, std::nullopt,
               "bond tensile strength; sigma_t = sigma_t0 h_b (N m-1)");
  s.add_double(k + "sigma_c0", 2.5e6, "Pa", 0.0, std::nullopt,
               "bond compressive strength; sigma_c = sigma_c0 h_b (N m-1)");
  s.add_double(k + "friction_angle", 30.0, "degree", 0.0, 89.0,
               "Mohr-Coulomb friction angle phi of the bond shear criterion");
  s.add_choice(k + "strength", "constant", {"constant", "power_law"},
               "constant: sigma = sigma_0 h_b; power_law: sigma = sigma_0 h_b (h_b / h_ref)^n "
               "(thickness effect of the ISO 19906 ice pressure law)");
  s.add_double(k + "strength_h_ref", 1.0, "m", 1e-6, std::nullopt,
               "reference thickness h_ref of the power-law strength");
  s.add_double(k + "strength_exponent", -0.5, "1", -2.0, 2.0,
               "exponent n of the power-law strength");
  s.add_double(k + "zeta_b", 0.2, "1", 0.0, 1.0,
               "bond damping ratio of the pair's critical damping");
  s.add_double(k + "chi_eps", 1e-3, "1", 0.0, 0.5,
               "a bond breaks when its intact span chi2 - chi1 is shorter than this");
  s.add_bool(k + "failure", true, "bonds fail in tension, compression and shear");
  s.add_double(k + "mu", 0.5, "1", 0.0, std::nullopt,
               "Coulomb friction coefficient of unbonded contacts");
  s.add_double(k + "c_r", 2.6e4, "N m-2", 0.0, std::nullopt,
               "ridging strength per unit thickness: P_r = c_r h_r (N m-1)");
  s.add_double(k + "zeta_c", 0.2, "1", 0.0, 1.0, "normal damping ratio of unbonded contacts");
  s.add_bool(k + "ridging", true, "plastic overlap of unbonded contacts is turned into thickness");
  s.add_double(k + "bond_gap", 0.01, "1", 0.0, std::nullopt,
               "random packings: discs closer than bond_gap * min(r_i, r_j) are bonded at start");
  s.add_double(k + "tessellation_gap", 0.1, "1", 0.0, std::nullopt,
               "initial_bonds = tessellation: power-diagram neighbours farther apart than "
               "tessellation_gap * min(r_i, r_j) (gap between the discs) are not bonded: an edge "
               "shared across a void or land is not ice");
}

HopkinsParams HopkinsContact::params_from_config(const Config& c) {
  const std::string k = "contact.hopkins.";
  HopkinsParams p;
  p.E = c.get_double(k + "E");
  p.nu = c.get_double(k + "nu");
  p.calibration = c.get_string(k + "calibration") == "direct" ? BondCalibration::Direct
                                                              : BondCalibration::Hexagonal;
  p.sigma_t0 = c.get_double(k + "sigma_t0");
  p.sigma_c0 = c.get_double(k + "sigma_c0");
  p.friction_angle = c.get_double(k + "friction_angle") * constants::kPi / 180.0;
  p.strength =
      c.get_string(k + "strength") == "power_law" ? StrengthLaw::PowerLaw : StrengthLaw::Constant;
  p.strength_h_ref = c.get_double(k + "strength_h_ref");
  p.strength_exponent = c.get_double(k + "strength_exponent");
  p.zeta_b = c.get_double(k + "zeta_b");
  p.chi_eps = c.get_double(k + "chi_eps");
  p.failure = c.get_bool(k + "failure");
  p.mu = c.get_double(k + "mu");
  p.c_r = c.get_double(k + "c_r");
  p.zeta_c = c.get_double(k + "zeta_c");
  p.ridging = c.get_bool(k + "ridging");
  p.bond_gap = c.get_double(k + "bond_gap");
  p.tessellation_gap = c.get_double(k + "tessellation_gap");
  if (!(p.E > 0)) c.fail(k + "E", "must be > 0 Pa");
  if (p.calibration == BondCalibration::Hexagonal && p.nu > 1.0 / 3.0)
    c.fail(k + "nu",
           "the hexagonal calibration (central + shear springs) can only represent nu <= 1/3; "
           "choose nu <= 0.3333 or set contact.hopkins.calibration: direct");
  return p;
}

BondStiffness HopkinsContact::stiffness(std::size_t b) const {
  const double h = bonds_.thickness[b];
  const HexCalibrated k = p_.calibration == BondCalibration::Hexagonal
                              ? hexagonal_bond_stiffness(p_.E, p_.nu, h, bonds_.width[b])
                              : direct_bond_stiffness(p_.E, p_.nu, h, bonds_.rest_length[b]);
  return {k.k_n, k.k_s};
}

BondStrength HopkinsContact::strength(std::size_t b) const {
  const double h = bonds_.thickness[b];
  double f = h;  // sigma = sigma_0 h_b
  if (p_.strength == StrengthLaw::PowerLaw)
    f *= std::pow(h / p_.strength_h_ref, p_.strength_exponent);
  return {p_.sigma_t0 * f, p_.sigma_c0 * f, tan_phi_};
}

void HopkinsContact::refresh_bond_constants(const ElementStore& e) {
  const std::size_t nb = bonds_.size();
  kn_.resize(nb);
  ks_.resize(nb);
  sig_t_.resize(nb);
  sig_c_.resize(nb);
  cn_.resize(nb);
  cs_.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const BondStiffness k = stiffness(b);
    const BondStrength s = strength(b);
    kn_[b] = k.k_n;
    ks_[b] = k.k_s;
    sig_t_[b] = s.sigma_t;
    sig_c_[b] = s.sigma_c;
    const std::uint32_t i = bonds_.i[b], j = bonds_.j[b];
    const bool fi = e.is_fixed(i), fj = e.is_fixed(j);
    const double m_red = fi   ? e.mass[j]
                         : fj ? e.mass[i]
                              : e.mass[i] * e.mass[j] / (e.mass[i] + e.mass[j]);
    cn_[b] = 2.0 * p_.zeta_b * std::sqrt(m_red * k.k_n * bonds_.width[b]);
    cs_[b] = 2.0 * p_.zeta_b * std::sqrt(m_red * k.k_s * bonds_.width[b]);
  }
  bond_version_ = bonds_.version();
  flags_valid_ = false;  // the ratios of the pass follow the constants
}

void HopkinsContact::on_rebuild(const ElementStore& e, const PairList& pairs) {
  bonds_.refresh_indices(e);
  bonds_.compact();
  refresh_bond_constants(e);
  std::unordered_map<IdPair, HopkinsContactHistory, IdPairHash> old;
  old.reserve(keys_.size());
  for (std::size_t k = 0; k < keys_.size(); ++k) {
    const auto& h = hist_[k];
    if (h.xi_x != 0 || h.xi_y != 0 || h.delta_p != 0) old.emplace(keys_[k], h);
  }
  const std::size_t np = pairs.size();
  keys_.resize(np);
  hist_.assign(np, HopkinsContactHistory{});
  pair_bond_.assign(np, -1);
  bond_pair_.assign(bonds_.size(), -1);
  free_pairs_.clear();
  ridge_inc_.assign(np, 0.0);
  ridge_valid_ = false;
  // The bonds are in element order (by the lower, then the higher element index): the bonds
  // whose lower element is a are [first[a], first[a + 1]), a few per element.
  const std::size_t nb = bonds_.size();
  std::vector<std::uint32_t> first(e.size() + 1, 0);
  for (std::size_t b = 0; b < nb; ++b) ++first[std::min(bonds_.i[b], bonds_.j[b]) + 1];
  for (std::size_t a = 0; a < e.size(); ++a) first[a + 1] += first[a];
  auto bond_of = [&](std::uint32_t p, std::uint32_t q) -> std::int32_t {
    const std::uint32_t lo = std::min(p, q), hi = std::max(p, q);
    for (std::uint32_t b = first[lo]; b < first[lo + 1]; ++b)
      if (std::max(bonds_.i[b], bonds_.j[b]) == hi) return static_cast<std::int32_t>(b);
    return -1;
  };
  for (std::size_t k = 0; k < np; ++k) {
    keys_[k] = IdPair(e.id[pairs.i[k]], e.id[pairs.j[k]]);
    if (!old.empty()) {
      auto it = old.find(keys_[k]);
      if (it != old.end()) hist_[k] = it->second;
    }
    if (nb) pair_bond_[k] = bond_of(pairs.i[k], pairs.j[k]);
    if (pair_bond_[k] >= 0 && bonds_.intact[pair_bond_[k]])
      bond_pair_[pair_bond_[k]] = static_cast<std::int32_t>(k);
    else
      free_pairs_.push_back(static_cast<std::uint32_t>(k));
  }
}

void HopkinsContact::update_trig(const ElementStore& e) const {
  update_trig_range(e, 0, e.size());
}

void HopkinsContact::set_isa(Isa isa) {
  if (!isa_supported(isa))
    throw ConfigError("hopkins: instruction set '" + std::string(isa_name(isa)) +
                      "' is not supported by this CPU (best: '" + std::string(isa_name(cpu_isa())) +
                      "'); choose a lower level or 'auto'");
  isa_ = isa;
}

BondWorld HopkinsContact::bond_world(const BondTable& t, std::size_t b, const ElementStore& e,
                                     const Domain& domain, double ci, double si, double cj,
                                     double sj) {
  const std::uint32_t i = t.i[b], j = t.j[b];
  BondWorld w;
  w.a1x = ci * t.p1ix[b] - si * t.p1iy[b];
  w.a1y = si * t.p1ix[b] + ci * t.p1iy[b];
  w.a2x = ci * t.p2ix[b] - si * t.p2iy[b];
  w.a2y = si * t.p2ix[b] + ci * t.p2iy[b];
  w.c1x = cj * t.p1jx[b] - sj * t.p1jy[b];
  w.c1y = sj * t.p1jx[b] + cj * t.p1jy[b];
  w.c2x = cj * t.p2jx[b] - sj * t.p2jy[b];
  w.c2y = sj * t.p2jx[b] + cj * t.p2jy[b];
  w.dx = domain.wrap_dx(e.x[j] - e.x[i]);
  w.dy = domain.wrap_dy(e.y[j] - e.y[i]);
  return w;
}

namespace {
// Bonds are processed in blocks of kBondBlock: the element values each bond needs are
// gathered into small arrays (L1-resident), the mechanics run branch-free over the block (the
// compiler vectorises them; compiled for the baseline, AVX2 and AVX-512, the level chosen per
// HopkinsContact), and the block is scattered in bond order. Nothing per bond is kept
// between sub-steps except the bond table and its constants.
constexpr std::size_t kBondBlock = 128;

// Element values gathered for one block of bonds (i, j the bond's two elements).
struct BondGather {
  double ci[kBondBlock], si[kBondBlock], cj[kBondBlock], sj[kBondBlock];  // cos, sin of theta
  double dx[kBondBlock], dy[kBondBlock];    // x_j - x_i (nearest image), m
  double dvx[kBondBlock], dvy[kBondBlock];  // v_j - v_i, m s-1
  double wi[kBondBlock], wj[kBondBlock];    // omega_i, omega_j, rad s-1
};
// Per-bond result of the mechanics: force on i (on j: minus), torques, and 1 when the span
// ends satisfy every failure criterion (0: the scalar path redoes the bond).
struct BondBlockOut {
  double fx[kBondBlock], fy[kBondBlock], ti[kBondBlock], tj[kBondBlock], ok[kBondBlock];
};
// The per-bond inputs of the mechanics, offset to the first bond of a block.
struct BondInputs {
  const double *p1ix, *p1iy, *p2ix, *p2iy, *p1jx, *p1jy, *p2jx, *p2jy;  // body-frame ends, m
  const double *chi1, *chi2;                                            // intact span, 1
  const double *L, *kn, *ks, *st, *sc, *cn, *cs;  // m, N m-2, N m-2, N m-1, N m-1, N s m-1
};

// The bond mechanics of one block (PHYSICS §4; the same equations as bond_frame, bond_force
// and the damping of HopkinsContact::bond_scalar, written branch-free). kFullSpan: every bond
// of the block is intact over its whole width (chi1 = 0, chi2 = 1), so the span integrals are
// the constants D1 = 1, D2 = 1/2, D3 = 1/3 and the chi arrays are not read.
// kRatios: k_s = r_k k_n, sigma_c = r_c sigma_t and c_s = r_d c_n for every bond (the ratios are
// global constants of the calibration and strength law, checked at refresh to 8 ulp), so the
// k_s, sigma_c and c_s arrays are not read (a fifth fewer bytes per bond).
struct BondRatios {
  double rk = 0, rc = 0, rd = 0;  // k_s / k_n, sigma_c / sigma_t, c_s / c_n
};
template <bool kFullSpan, bool kRatios>
[[gnu::always_inline]] inline void bond_mechanics(std::size_t nb, const BondInputs& in,
                                                  const BondGather& g, double tphi,
                                                  const BondRatios& rt, BondBlockOut& o) {
  const double* __restrict p1ix = in.p1ix;
  const double* __restrict p1iy = in.p1iy;
  const double* __restrict p2ix = in.p2ix;
  const double* __restrict p2iy = in.p2iy;
  const double* __restrict p1jx = in.p1jx;
  const double* __restrict p1jy = in.p1jy;
  const double* __restrict p2jx = in.p2jx;
  const double* __restrict p2jy = in.p2jy;
  const double* __restrict c1v = in.chi1;
  const double* __restrict c2v = in.chi2;
  const double* __restrict Lv = in.L;
  const double* __restrict knv = in.kn;
  const double* __restrict ksv = in.ks;
  const double* __restrict stv = in.st;
  const double* __restrict scv = in.sc;
  const double* __restrict cnv = in.cn;
  const double* __restrict csv = in.cs;
#pragma GCC ivdep
  for (std::size_t b = 0; b < nb; ++b) {
    const double ci = g.ci[b], si = g.si[b], cj = g.cj[b], sj = g.sj[b];
    const double a1x = ci * p1ix[b] - si * p1iy[b], a1y = si * p1ix[b] + ci * p1iy[b];
    const double a2x = ci * p2ix[b] - si * p2iy[b], a2y = si * p2ix[b] + ci * p2iy[b];
    const double c1x = cj * p1jx[b] - sj * p1jy[b], c1y = sj * p1jx[b] + cj * p1jy[b];
    const double c2x = cj * p2jx[b] - sj * p2jy[b], c2y = sj * p2jx[b] + cj * p2jy[b];
    const double dx = g.dx[b], dy = g.dy[b];
    const double s1x = dx + c1x - a1x, s1y = dy + c1y - a1y;
    const double s2x = dx + c2x - a2x, s2y = dy + c2y - a2y;
    double mx = a2x + c2x - a1x - c1x, my = a2y + c2y - a1y - c1y;
    const double inv = 1.0 / std::sqrt(mx * mx + my * my);
    mx *= inv;
    my *= inv;
    const double sg = (mx * dy - my * dx) > 0 ? -1.0 : 1.0;  // b_e from j towards i
    const double bx = -my * sg, by = mx * sg;
    const double kn = knv[b], ks = kRatios ? kn * rt.rk : ksv[b];
    const double sn1 = kn * (s1x * bx + s1y * by), sn2 = kn * (s2x * bx + s2y * by);
    const double ss1 = ks * (s1x * mx + s1y * my), ss2 = ks * (s2x * mx + s2y * my);
    const double dn = sn2 - sn1, ds = ss2 - ss1;
    // tractions at the span ends and the span integrals D1, D2, D3
    double n1, n2, t1, t2, d1, d2, d3, root;
    if constexpr (kFullSpan) {
      n1 = sn1;
      n2 = sn1 + dn;
      t1 = ss1;
      t2 = ss1 + ds;
      d1 = 1.0;
      d2 = 0.5;
      d3 = 1.0 / 3.0;
      root = 1.0;
    } else {
      const double x1 = c1v[b], x2 = c2v[b];
      n1 = sn1 + dn * x1;
      n2 = sn1 + dn * x2;
      t1 = ss1 + ds * x1;
      t2 = ss1 + ds * x2;
      d1 = x2 - x1;
      d2 = 0.5 * (x2 * x2 - x1 * x1);
      d3 = (x2 * x2 * x2 - x1 * x1 * x1) * (1.0 / 3.0);
      root = std::sqrt(d1);
    }
    // failure flags at the span ends (the scalar path handles flagged bonds)
    const double st = stv[b], sc = kRatios ? st * rt.rc : scv[b];
    const double m1 = std::min(n1, n2), m2 = std::max(n1, n2);
    const double e1 = tphi * (n1 + st) - std::abs(t1), e2 = tphi * (n2 + st) - std::abs(t2);
    o.ok[b] = (m1 >= -st ? 1.0 : 0.0) * (m2 <= sc ? 1.0 : 0.0) * (e1 >= 0 ? 1.0 : 0.0) *
              (e2 >= 0 ? 1.0 : 0.0);
    // closed-form force and torques over [chi1, chi2]
    const double g1x = sn1 * bx + ss1 * mx, g1y = sn1 * by + ss1 * my;
    const double dgx = dn * bx + ds * mx, dgy = dn * by + ds * my;
    const double L = Lv[b];
    double Fx = L * (g1x * d1 + dgx * d2), Fy = L * (g1y * d1 + dgy * d2);
    const double dax = a2x - a1x, day = a2y - a1y, dcx = c2x - c1x, dcy = c2y - c1y;
    double Ti = L * ((a1x * g1y - a1y * g1x) * d1 +
                     ((a1x * dgy - a1y * dgx) + (dax * g1y - day * g1x)) * d2 +
                     (dax * dgy - day * dgx) * d3);
    double Tj = -L * ((c1x * g1y - c1y * g1x) * d1 +
                      ((c1x * dgy - c1y * dgx) + (dcx * g1y - dcy * g1x)) * d2 +
                      (dcx * dgy - dcy * dgx) * d3);
    // damping on the relative velocity at the bond centre (c relative to x_i)
    const double cx = 0.25 * (a1x + a2x + c1x + c2x) + 0.5 * dx;
    const double cy = 0.25 * (a1y + a2y + c1y + c2y) + 0.5 * dy;
    const double rjx = cx - dx, rjy = cy - dy;
    const double wi = g.wi[b], wj = g.wj[b];
    const double vrx = g.dvx[b] - wj * rjy + wi * cy;
    const double vry = g.dvy[b] + wj * rjx - wi * cx;
    const double cn = cnv[b] * root, cs = (kRatios ? cnv[b] * rt.rd : csv[b]) * root;
    const double vb = vrx * bx + vry * by, vm = vrx * mx + vry * my;
    const double dfx = cn * vb * bx + cs * vm * mx, dfy = cn * vb * by + cs * vm * my;
    Fx += dfx;
    Fy += dfy;
    Ti += cx * dfy - cy * dfx;
    Tj -= rjx * dfy - rjy * dfx;
    o.fx[b] = Fx;
    o.fy[b] = Fy;
    o.ti[b] = Ti;
    o.tj[b] = Tj;
  }
}

// The mechanics instantiated at each instruction-set level (see the top of this file).
using BondBlockFn = void (*)(std::size_t, const BondInputs&, const BondGather&, double,
                             const BondRatios&, BondBlockOut&);
template <bool kFullSpan, bool kRatios>
void block_baseline(std::size_t nb, const BondInputs& in, const BondGather& g, double tphi,
                    const BondRatios& rt, BondBlockOut& o) {
  bond_mechanics<kFullSpan, kRatios>(nb, in, g, tphi, rt, o);
}
template <bool kFullSpan, bool kRatios>
FLOES_BOND_AVX2 void block_avx2(std::size_t nb, const BondInputs& in, const BondGather& g,
                                double tphi, const BondRatios& rt, BondBlockOut& o) {
  bond_mechanics<kFullSpan, kRatios>(nb, in, g, tphi, rt, o);
}
template <bool kFullSpan, bool kRatios>
FLOES_BOND_AVX512 void block_avx512(std::size_t nb, const BondInputs& in, const BondGather& g,
                                    double tphi, const BondRatios& rt, BondBlockOut& o) {
  bond_mechanics<kFullSpan, kRatios>(nb, in, g, tphi, rt, o);
}
template <bool kFullSpan, bool kRatios>
BondBlockFn block_at(Isa isa) {
  switch (isa) {
    case Isa::Avx512:
      return &block_avx512<kFullSpan, kRatios>;
    case Isa::Avx2:
      return &block_avx2<kFullSpan, kRatios>;
    default:
      return &block_baseline<kFullSpan, kRatios>;
  }
}

constexpr std::size_t kContactBlock = 128;
// The unbonded contacts of one block: the touching pairs that contact_pass gathered, in list
// order (i, j the pair's two elements; for a coast element the other one's thickness).
struct ContactGather {
  double dx[kContactBlock], dy[kContactBlock];    // x_j - x_i (with the pair's shift), m
  double d2[kContactBlock];                       // |x_j - x_i|^2, m2
  double ri[kContactBlock], rj[kContactBlock];    // radii, m
  double dvx[kContactBlock], dvy[kContactBlock];  // v_j - v_i, m s-1
  double w[kContactBlock];                        // omega_i r_i + omega_j r_j, m s-1
  double vi[kContactBlock], ai[kContactBlock];    // ice volume and area of i's side, m3, m2
  double vj[kContactBlock], aj[kContactBlock];    // and of j's side
  double mi[kContactBlock], mj[kContactBlock];    // masses, kg
  double m1[kContactBlock];   // the reduced mass when one element is fixed (the other's mass)
  double one[kContactBlock];  // 1: one element fixed (m1 is the reduced mass), else 0
  double xi_x[kContactBlock], xi_y[kContactBlock], dp[kContactBlock];  // history
};
struct ContactBlockOut {
  double fx[kContactBlock], fy[kContactBlock], ti[kContactBlock], tj[kContactBlock];
  double xi_x[kContactBlock], xi_y[kContactBlock], ridge[kContactBlock];
};
// The contact mechanics of one block: the kinematics of contact_pass's scalar form, then
// hopkins_contact_geometry, hopkins_contact_force and hopkins_ridge_increment per pair (the
// same functions, inlined and vectorised: the same IEEE operations as one pair at a time).
[[gnu::always_inline]] inline void contact_mechanics(std::size_t n, const HopkinsContactParams& cp,
                                                     double dt, bool ridging,
                                                     const ContactGather& g, ContactBlockOut& o) {
#pragma GCC ivdep
  for (std::size_t q = 0; q < n; ++q) {
    const double d = std::sqrt(g.d2[q]);
    ContactKinematics kin;
    kin.nx = g.dx[q] / d;
    kin.ny = g.dy[q] / d;
    kin.delta = (g.ri[q] + g.rj[q]) - d;
    kin.vn = g.dvx[q] * kin.nx + g.dvy[q] * kin.ny;
    kin.vt = -g.dvx[q] * kin.ny + g.dvy[q] * kin.nx - g.w[q];
    const double hi = g.vi[q] / g.ai[q], hj = g.vj[q] / g.aj[q];
    const double ri = g.ri[q], rj = g.rj[q];
    const HopkinsContactGeometry geo = hopkins_contact_geometry(cp, ri, rj, hi, hj);
    const double mi = g.mi[q], mj = g.mj[q];
    const double m_red = g.one[q] != 0.0 ? g.m1[q] : mi * mj / (mi + mj);
    HopkinsContactHistory h{g.xi_x[q], g.xi_y[q], g.dp[q]};
    const ContactForce F = hopkins_contact_force(cp, geo, kin, ri, rj, m_red, dt, h);
    o.fx[q] = F.fx;
    o.fy[q] = F.fy;
    o.ti[q] = F.ti;
    o.tj[q] = F.tj;
    o.xi_x[q] = h.xi_x;
    o.xi_y[q] = h.xi_y;
    o.ridge[q] = ridging ? hopkins_ridge_increment(geo, kin.delta, h.delta_p) : 0.0;
  }
}
using ContactBlockFn = void (*)(std::size_t, const HopkinsContactParams&, double, bool,
                                const ContactGather&, ContactBlockOut&);
void contact_baseline(std::size_t n, const HopkinsContactParams& cp, double dt, bool ridging,
                      const ContactGather& g, ContactBlockOut& o) {
  contact_mechanics(n, cp, dt, ridging, g, o);
}
FLOES_BOND_AVX2 void contact_avx2(std::size_t n, const HopkinsContactParams& cp, double dt,
                                  bool ridging, const ContactGather& g, ContactBlockOut& o) {
  contact_mechanics(n, cp, dt, ridging, g, o);
}
FLOES_BOND_AVX512 void contact_avx512(std::size_t n, const HopkinsContactParams& cp, double dt,
                                      bool ridging, const ContactGather& g, ContactBlockOut& o) {
  contact_mechanics(n, cp, dt, ridging, g, o);
}
// contact_pass's block (per thread: kept between calls, ~30 KB)
struct ContactScratch {
  ContactGather in;
  ContactBlockOut out;
  std::uint32_t k[kContactBlock];      // the touching pairs of the block
  std::uint32_t apart[kContactBlock];  // the others
};
thread_local ContactScratch contact_scratch;

ContactBlockFn contact_at(Isa isa) {
  switch (isa) {
    case Isa::Avx512:
      return &contact_avx512;
    case Isa::Avx2:
      return &contact_avx2;
    default:
      return &contact_baseline;
  }
}
}  // namespace

std::size_t HopkinsContact::block_of(std::size_t b) const {
  if (b < split_at_) return b / kBondBlock;
  return (split_at_ + kBondBlock - 1) / kBondBlock + (b - split_at_) / kBondBlock;
}

void HopkinsContact::refresh_block_flags() {
  const std::size_t nb = bonds_.size(), nblk = nb ? block_of(nb - 1) + 1 : 0;
  block_full_.assign(nblk, 1);
  for (std::size_t b = 0; b < nb; ++b)
    if (!bonds_.intact[b] || bonds_.chi1[b] != 0.0 || bonds_.chi2[b] != 1.0)
      block_full_[block_of(b)] = 0;
  if (inherit_ratios_) {  // a window's subset runs the kernel the full table chose
    ratios_ok_ = inherited_ok_;
    for (int q = 0; q < 3; ++q) ratios_[q] = inherited_[q];
  } else {
    ratios_ok_ = check_ratios(ratios_);
  }
  flags_version_ = bonds_.version();
  flags_valid_ = true;
}

bool HopkinsContact::check_ratios(double r[3]) const {
  // global ratios k_s / k_n, sigma_c / sigma_t, c_s / c_n (to 8 ulp), else per-bond arrays
  const std::size_t nb = bonds_.size();
  bool ok = nb > 0 && kn_.size() == nb && kn_[0] > 0 && sig_t_[0] > 0 && cn_[0] > 0;
  if (!ok) return false;
  r[0] = ks_[0] / kn_[0];
  r[1] = sig_c_[0] / sig_t_[0];
  r[2] = cs_[0] / cn_[0];
  const double tol = 8 * std::numeric_limits<double>::epsilon();
  auto same = [&](double v, double w) { return std::abs(v - w) <= tol * std::abs(v); };
  for (std::size_t b = 0; b < nb && ok; ++b)
    ok = same(ks_[b], kn_[b] * r[0]) && same(sig_c_[b], sig_t_[b] * r[1]) &&
         same(cs_[b], cn_[b] * r[2]);
  return ok;
}

template <HopkinsContact::Pass P>
void HopkinsContact::bond_pass(ElementStore& e, const Domain& domain, std::size_t begin,
                               std::size_t end) {
  if (!flags_valid_ || flags_version_ != bonds_.version()) refresh_block_flags();
  const std::uint32_t* __restrict bi = bonds_.i.data();
  const std::uint32_t* __restrict bj = bonds_.j.data();
  const double* __restrict X = e.x.data();
  const double* __restrict Y = e.y.data();
  const double* __restrict VX = e.vx.data();
  const double* __restrict VY = e.vy.data();
  const double* __restrict W = e.omega.data();
  const double* __restrict C = cos_.data();
  const double* __restrict S = sin_.data();
  double* __restrict fx = e.fx.data();
  double* __restrict fy = e.fy.data();
  double* __restrict tq = e.torque.data();
  const bool periodic = domain.periodic_x || domain.periodic_y;
  BondGather g;
  BondBlockOut o;
  const BondBlockFn block_full = block_at<true, false>(isa_),
                    block_span = block_at<false, false>(isa_),
                    block_full_r = block_at<true, true>(isa_),
                    block_span_r = block_at<false, true>(isa_);
  const std::uint8_t* brk = run_break_.empty() ? nullptr : run_break_.data();
  std::uint32_t run_i = begin < end ? bi[begin] : 0;  // element i of the current run of bonds
  double run_fx = 0, run_fy = 0, run_t = 0;
  // kept results: kOwned the bonds of border_bonds_ (in order), kStore every bond of the range
  BondForce* kept = P == Pass::kStore ? bond_res_.data() + border_bonds_.size() : bond_res_.data();
  std::size_t next_kept = 0;
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::size_t next_border = P == Pass::kOwned && !border_bonds_.empty() ? border_bonds_[0] : kNone;
  for (std::size_t b0 = begin; b0 < end; b0 += kBondBlock) {
    const std::size_t n = std::min(kBondBlock, end - b0);
    // 1. gather the element values of the block's bonds (indexed loads only here)
    auto gather = [&](auto wrap) {
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t i = bi[b0 + k], j = bj[b0 + k];
        double dx = X[j] - X[i], dy = Y[j] - Y[i];
        if constexpr (decltype(wrap)::value) {
          dx = domain.wrap_dx(dx);
          dy = domain.wrap_dy(dy);
        }
        g.ci[k] = C[i];
        g.si[k] = S[i];
        g.cj[k] = C[j];
        g.sj[k] = S[j];
        g.dx[k] = dx;
        g.dy[k] = dy;
        g.dvx[k] = VX[j] - VX[i];
        g.dvy[k] = VY[j] - VY[i];
        g.wi[k] = W[i];
        g.wj[k] = W[j];
      }
    };
    if (periodic)
      gather(std::true_type{});
    else
      gather(std::false_type{});
    // 2. the mechanics on contiguous arrays
    const BondInputs in{bonds_.p1ix.data() + b0, bonds_.p1iy.data() + b0,  bonds_.p2ix.data() + b0,
                        bonds_.p2iy.data() + b0, bonds_.p1jx.data() + b0,  bonds_.p1jy.data() + b0,
                        bonds_.p2jx.data() + b0, bonds_.p2jy.data() + b0,  bonds_.chi1.data() + b0,
                        bonds_.chi2.data() + b0, bonds_.width.data() + b0, kn_.data() + b0,
                        ks_.data() + b0,         sig_t_.data() + b0,       sig_c_.data() + b0,
                        cn_.data() + b0,         cs_.data() + b0};
    const bool full = block_full_[block_of(b0)] != 0;
    const BondRatios rt{ratios_[0], ratios_[1], ratios_[2]};
    (ratios_ok_ ? (full ? block_full_r : block_span_r) : (full ? block_full : block_span))(
        n, in, g, tan_phi_, rt, o);
    // 3. flagged bonds by the scalar path (failure, then force); scatter in bond order. The
    // sums on element i of a run of bonds with the same i are kept in registers and added
    // once when i changes (the order of every sum depends on the bond order alone).
    // A run ends where the table's next bond has another element i, whether or not that bond
    // still holds, so the runs depend on the table alone; a window's subset of the table also
    // ends a run where the full table has bonds in between (run_break_), and so adds to
    // every owned element in the serial order.
    // A kept result of a bond that holds no force (broken) is zero: the border sums then add
    // +0.0, which leaves them unchanged (they start at +0.0 and so are never -0.0).
    // kKeep: the block has bonds whose results are kept (every block of kStore; of kOwned,
    // those with a bond of border_bonds_); the others run the plain scatter.
    auto scatter = [&](auto keep_tag) __attribute__((always_inline)) {
      constexpr bool kKeep = decltype(keep_tag)::value;
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t b = b0 + k;
        const std::uint32_t i = bi[b], j = bj[b];
        BondForce* out = nullptr;
        if constexpr (kKeep && P == Pass::kStore) {
          out = kept + (b - begin);
        } else if constexpr (kKeep) {
          if (b == next_border) {
            out = kept + next_kept++;
            next_border = next_kept < border_bonds_.size() ? border_bonds_[next_kept] : kNone;
          }
        }
        if constexpr (P != Pass::kStore) {
          if (i != run_i || (brk && brk[b])) {
            fx[run_i] += run_fx;
            fy[run_i] += run_fy;
            tq[run_i] += run_t;
            run_i = i;
            run_fx = run_fy = run_t = 0.0;
          }
        }
        if (!full && !bonds_.intact[b]) {
          if (kKeep && out) *out = BondForce{};
          continue;
        }
        double Fx = o.fx[k], Fy = o.fy[k], Ti = o.ti[k], Tj = o.tj[k];
        if (p_.failure && o.ok[k] == 0.0) {
          BondForce F;
          if (!bond_scalar(e, domain, b, F)) {
            if (kKeep && out) *out = BondForce{};
            continue;
          }
          Fx = F.fx;
          Fy = F.fy;
          Ti = F.ti;
          Tj = F.tj;
        }
        if (kKeep && out) *out = BondForce{Fx, Fy, Ti, Tj};
        if constexpr (P == Pass::kStore) continue;
        run_fx += Fx;
        run_fy += Fy;
        run_t += Ti;
        fx[j] -= Fx;
        fy[j] -= Fy;
        tq[j] += Tj;
      }
    };
    if (P == Pass::kStore || (P == Pass::kOwned && next_border < b0 + n))
      scatter(std::true_type{});
    else
      scatter(std::false_type{});
  }
  if (P != Pass::kStore && begin < end) {
    fx[run_i] += run_fx;
    fy[run_i] += run_fy;
    tq[run_i] += run_t;
  }
}
bool HopkinsContact::bond_scalar(const ElementStore& e, const Domain& domain, std::size_t b,
                                 BondForce& out) {
  const std::uint32_t i = bonds_.i[b], j = bonds_.j[b];
  const BondWorld w = world(e, domain, b);
  const BondStiffness k{kn_[b], ks_[b]};
  const BondFrame f = bond_frame(w, k);
  double chi1 = bonds_.chi1[b], chi2 = bonds_.chi2[b];
  if (p_.failure) {
    // cheap pre-check: the tractions are linear, extremes at the span ends
    const double dn = f.sn2 - f.sn1, ds = f.ss2 - f.ss1;
    const double n1 = f.sn1 + dn * chi1, n2 = f.sn1 + dn * chi2;
    const double s1 = f.ss1 + ds * chi1, s2 = f.ss1 + ds * chi2;
    const double st = sig_t_[b], sc = sig_c_[b];
    const bool ok = n1 >= -st && n2 >= -st && n1 <= sc && n2 <= sc &&
                    std::abs(s1) <= tan_phi_ * (n1 + st) && std::abs(s2) <= tan_phi_ * (n2 + st);
    if (!ok) {
      const BondFailure r = bond_failure(f, BondStrength{st, sc, tan_phi_}, chi1, chi2, p_.chi_eps);
      const double c = r.chi_at;
      if (r.broken) {  // logged: where (the bond point at chi_at, midway between the faces)
        BondBreakEvent ev;
        ev.time = time_;
        ev.x =
            e.x[i] + 0.5 * ((w.a1x + c * (w.a2x - w.a1x)) + (w.dx + w.c1x + c * (w.c2x - w.c1x)));
        ev.y =
            e.y[i] + 0.5 * ((w.a1y + c * (w.a2y - w.a1y)) + (w.dy + w.c1y + c * (w.c2y - w.c1y)));
        ev.mode = r.mode;
        ev.id_i = bonds_.id_i[b];
        ev.id_j = bonds_.id_j[b];
        ev.full = true;
        bonds_.record(ev);
        if (window_) event_bond_.push_back(static_cast<std::uint32_t>(b));
      } else {
        bonds_.count_partial();  // counted, not logged (one on every sub-step an end moves)
      }
      if (window_) {  // the span goes back to the full model at the close
        if (!span_moved_[b])
          span_moved_[b] = 1, moved_bonds_.push_back(static_cast<std::uint32_t>(b));
        span_partial_[b] += !r.broken;
      }
      block_full_[block_of(b)] = 0;  // the span moved: the block leaves the fast path
      if (r.broken) {
        bonds_.intact[b] = 0;
        bonds_.chi1[b] = bonds_.chi2[b] = c;
        // the pair is an unbonded contact from now on
        if (b < bond_pair_.size() && bond_pair_[b] >= 0) {
          const auto pk = static_cast<std::uint32_t>(bond_pair_[b]);
          free_pairs_.push_back(pk);
          if (window_ && pair_ghost_[pk]) free_ghost_.push_back(pk);
          if (window_ && pair_slot_[pk] >= 0) free_border_.push_back(pk);
        }
        return false;
      }
      chi1 = bonds_.chi1[b] = r.chi1;
      chi2 = bonds_.chi2[b] = r.chi2;
    }
  }
  const double L = bonds_.width[b];
  BondForce F = bond_force(w, f, L, chi1, chi2);
  if (p_.zeta_b > 0) {
    // viscous damping on the relative velocity at the bond centre c (relative to x_i)
    const double cx = 0.25 * (w.a1x + w.a2x + w.dx + w.c1x + w.dx + w.c2x);
    const double cy = 0.25 * (w.a1y + w.a2y + w.dy + w.c1y + w.dy + w.c2y);
    const double rjx = cx - w.dx, rjy = cy - w.dy;  // c - x_j
    const double vrx = (e.vx[j] - e.omega[j] * rjy) - (e.vx[i] - e.omega[i] * cy);
    const double vry = (e.vy[j] + e.omega[j] * rjx) - (e.vy[i] + e.omega[i] * cx);
    // c = 2 zeta_b sqrt(m_red k L (chi2 - chi1)); the intact fraction enters as its root
    const double frac = chi2 - chi1;
    const double root = frac == 1.0 ? 1.0 : std::sqrt(frac);
    const double cn = cn_[b] * root, cs = cs_[b] * root;
    const double vb = vrx * f.bx + vry * f.by, vm = vrx * f.mx + vry * f.my;
    const double dfx = cn * vb * f.bx + cs * vm * f.mx, dfy = cn * vb * f.by + cs * vm * f.my;
    F.fx += dfx;
    F.fy += dfy;
    F.ti += cx * dfy - cy * dfx;
    F.tj -= rjx * dfy - rjy * dfx;
  }
  out = F;
  return true;
}

void HopkinsContact::add_forces(ElementStore& e, const PairList& pairs, const Domain& domain,
                                double dt) {
  if (window_) {  // a window's copy keeps its bonds in the two passes' order
    add_forces_owned(e, pairs, ForceSplit{}, domain, dt);
    add_forces_ghost(e, pairs, ForceSplit{}, domain, dt);
    return;
  }
  if (bond_version_ != bonds_.version() || hist_.size() != pairs.size()) on_rebuild(e, pairs);
  update_trig(e);
  // ---- bonds: blocks of the bond table (bond order = element order, see bond_table.hpp). A
  // branch-free pass computes every bond's elastic and damping force from its current span and
  // flags the bonds whose span ends break a criterion; those are redone by the scalar path
  // (failure, then force); each block is scattered in bond order.
  bond_pass<Pass::kAll>(e, domain, 0, bonds_.size());
  // ---- unbonded contacts over the pair list; bonded pairs are skipped
  contact_pass<Pass::kAll>(e, pairs, free_pairs_, dt);
  ridge_valid_ = true;
}

template <HopkinsContact::Pass P>
void HopkinsContact::contact_pass(ElementStore& e, const PairList& pairs,
                                  const std::vector<std::uint32_t>& list, double dt) {
  double* fx = e.fx.data();
  double* fy = e.fy.data();
  double* tq = e.torque.data();
  const bool shifts = pairs.has_shifts();
  if (ridge_inc_.size() != pairs.size()) ridge_inc_.assign(pairs.size(), 0.0);
  double* ridge = ridge_inc_.data();
  ContactGather& g = contact_scratch.in;
  ContactBlockOut& o = contact_scratch.out;
  std::uint32_t* touching = contact_scratch.k;
  const ContactBlockFn mechanics = contact_at(isa_);
  std::uint32_t* apart = contact_scratch.apart;
  auto kept = [&](std::uint32_t k) -> BondForce* {  // the kept result of pair k, or null
    if constexpr (P == Pass::kAll) return nullptr;
    const std::int32_t slot = pair_slot_[k];
    return slot >= 0 ? &pair_res_[static_cast<std::size_t>(slot)] : nullptr;
  };
  // The list in blocks of kContactBlock pairs: the distance test (no branch on its outcome:
  // the touching pairs go to the block, the others to `apart`), the other inputs of the
  // touching ones, the mechanics over the block (vectorised), then each touching pair's
  // history, ridging growth, kept result and forces in list order (the serial sums).
  std::size_t at = 0;
  while (at < list.size()) {
    const std::size_t end = std::min(list.size(), at + kContactBlock);
    std::size_t nt = 0, na = 0;
    for (; at < end; ++at) {
      const std::uint32_t k = list[at];
      if constexpr (P == Pass::kOwned) {
        if (pair_ghost_[k]) continue;
      }
      const std::uint32_t i = pairs.i[k], j = pairs.j[k];
      double dx = e.x[j] - e.x[i], dy = e.y[j] - e.y[i];
      if (shifts) {
        dx += pairs.shift_x[k];
        dy += pairs.shift_y[k];
      }
      const double ri = e.radius[i], rj = e.radius[j], rs = ri + rj;
      const double d2 = dx * dx + dy * dy;
      const bool touch = !(d2 >= rs * rs);
      touching[nt] = k;
      g.dx[nt] = dx;
      g.dy[nt] = dy;
      g.d2[nt] = d2;
      g.ri[nt] = ri;
      g.rj[nt] = rj;
      apart[na] = k;
      nt += touch;
      na += !touch;
    }
    for (std::size_t q = 0; q < na; ++q) {  // apart: no spring, no force
      const std::uint32_t k = apart[q];
      hist_[k] = HopkinsContactHistory{};
      ridge[k] = 0.0;
      if (BondForce* out = kept(k)) *out = BondForce{};
    }
    std::size_t n = 0;
    for (std::size_t q = 0; q < nt; ++q) {
      const std::uint32_t k = touching[q], i = pairs.i[k], j = pairs.j[k];
      const bool fi = e.is_fixed(i), fj = e.is_fixed(j);
      if (fi && fj) {  // two coast elements (not listed by the neighbor search)
        ridge[k] = 0.0;
        if (BondForce* out = kept(k)) *out = BondForce{};
        continue;
      }
      if (n != q) {  // closes the gap a pair of coast elements left
        touching[n] = k;
        for (double* a : {g.dx, g.dy, g.d2, g.ri, g.rj}) a[n] = a[q];
      }
      const double ri = g.ri[n], rj = g.rj[n];
      g.dvx[n] = e.vx[j] - e.vx[i];
      g.dvy[n] = e.vy[j] - e.vy[i];
      g.w[n] = e.omega[i] * ri + e.omega[j] * rj;
      const std::uint32_t si = fi ? j : i, sj = fj ? i : j;  // whose thickness each side takes
      g.vi[n] = e.ice_volume[si];
      g.ai[n] = e.ice_area[si];
      g.vj[n] = e.ice_volume[sj];
      g.aj[n] = e.ice_area[sj];
      g.mi[n] = e.mass[i];
      g.mj[n] = e.mass[j];
      g.one[n] = fi || fj ? 1.0 : 0.0;
      g.m1[n] = fi ? e.mass[j] : e.mass[i];
      const HopkinsContactHistory& h = hist_[k];
      g.xi_x[n] = h.xi_x;
      g.xi_y[n] = h.xi_y;
      g.dp[n] = h.delta_p;
      ++n;
    }
    if (n == 0) continue;
    mechanics(n, cp_, dt, p_.ridging, g, o);
    for (std::size_t q = 0; q < n; ++q) {
      const std::uint32_t k = touching[q];
      hist_[k].xi_x = o.xi_x[q];
      hist_[k].xi_y = o.xi_y[q];
      // the ridging of after_substep: the same overlap and footprints (the half kick between
      // changes velocities only), delta_p as the force left it (unchanged)
      ridge[k] = o.ridge[q];
      if (BondForce* out = kept(k)) *out = {o.fx[q], o.fy[q], o.ti[q], o.tj[q]};
      if constexpr (P == Pass::kStore) continue;
      const std::uint32_t i = pairs.i[k], j = pairs.j[k];
      fx[i] += o.fx[q];
      fy[i] += o.fy[q];
      fx[j] -= o.fx[q];
      fy[j] -= o.fy[q];
      tq[i] += o.ti[q];
      tq[j] += o.tj[q];
    }
  }
}

void HopkinsContact::update_trig_range(const ElementStore& e, std::size_t lo,
                                       std::size_t hi) const {
  // The angles are rotated into the body frames of every bond end each sub-step: one
  // vectorised sincos per element (about 14 % of the bonded step with the library's scalar one).
  cos_.resize(e.size());
  sin_.resize(e.size());
  if (hi > lo)
    sincos_block_at(isa_, hi - lo, e.theta.data() + lo, sin_.data() + lo, cos_.data() + lo);
}

void HopkinsContact::add_forces_owned(ElementStore& e, const PairList& pairs, const ForceSplit&,
                                      const Domain& domain, double dt) {
  if (!window_ || hist_.size() != pairs.size() || bond_version_ != bonds_.version() ||
      pair_ghost_.size() != pairs.size() || border_.size() != e.size())
    throw std::logic_error("HopkinsContact::add_forces_owned: not the window copy of this list");
  update_trig_range(e, own_lo_, own_hi_);
  free_mark_ = free_pairs_.size();
  border_mark_ = free_border_.size();
  bond_pass<Pass::kOwned>(e, domain, 0, split_at_);
  contact_pass<Pass::kOwned>(e, pairs, free_pairs_, dt);
}

void HopkinsContact::add_forces_ghost(ElementStore& e, const PairList& pairs, const ForceSplit&,
                                      const Domain& domain, double dt) {
  if (!window_ || hist_.size() != pairs.size() || border_.size() != e.size())
    throw std::logic_error("HopkinsContact::add_forces_ghost: not the window copy of this list");
  update_trig_range(e, 0, own_lo_);
  update_trig_range(e, own_hi_, e.size());
  bond_pass<Pass::kStore>(e, domain, split_at_, bonds_.size());
  // The serial run appends the pairs of the bonds that break in a sub-step in bond order; the
  // owned pass's came first here.
  auto bond_order = [&](std::vector<std::uint32_t>& v, std::size_t from) {
    if (v.size() < from + 2) return;
    std::sort(v.begin() + static_cast<std::ptrdiff_t>(from), v.end(),
              [&](std::uint32_t a, std::uint32_t b) {
                return bond_full_[static_cast<std::size_t>(pair_bond_[a])] <
                       bond_full_[static_cast<std::size_t>(pair_bond_[b])];
              });
  };
  bond_order(free_pairs_, free_mark_);
  bond_order(free_border_, border_mark_);
  contact_pass<Pass::kStore>(e, pairs, free_ghost_, dt);
  ridge_valid_ = true;  // every unbonded contact was visited by one of the two passes
  // The border elements' sums, from +0.0, in the serial order: bonds, then contacts.
  double* __restrict fx = e.fx.data();
  double* __restrict fy = e.fy.data();
  double* __restrict tq = e.torque.data();
  for (const std::uint32_t n : border_list_) fx[n] = fy[n] = tq[n] = 0.0;
  double rx = 0, ry = 0, rt = 0;
  for (const BondTerm& t : bond_terms_) {
    const BondForce& F = bond_res_[t.slot];
    if (t.kind & kTermJ) {
      fx[t.n] -= F.fx;
      fy[t.n] -= F.fy;
      tq[t.n] += F.tj;
      continue;
    }
    if (t.kind & kTermFirst) rx = ry = rt = 0.0;
    rx += F.fx;
    ry += F.fy;
    rt += F.ti;
    if (t.kind & kTermLast) {
      fx[t.n] += rx;
      fy[t.n] += ry;
      tq[t.n] += rt;
    }
  }
  for (const std::uint32_t k : free_border_) {
    const BondForce& F = pair_res_[static_cast<std::size_t>(pair_slot_[k])];
    const std::uint32_t i = pairs.i[k], j = pairs.j[k];
    if (border_[i]) {
      fx[i] += F.fx;
      fy[i] += F.fy;
      tq[i] += F.ti;
    }
    if (border_[j]) {
      fx[j] -= F.fx;
      fy[j] -= F.fy;
      tq[j] += F.tj;
    }
  }
}

void HopkinsContact::after_substep(ElementStore& e, const PairList& pairs, const Domain& domain,
                                   double dt) {
  time_ += dt;
  // After this sub-step's contact pass on this model, its increments stand for the pairs
  // (the same positions, footprints and plastic overlaps: the half kick in between changes
  // velocities only); else every pair is computed here.
  const bool known = ridge_valid_ && ridge_inc_.size() == pairs.size();
  ridge_valid_ = false;
  if (!p_.ridging || hist_.size() != pairs.size()) return;
  const bool shifts = pairs.has_shifts();
  bool any = false;
  for (const std::uint32_t k : free_pairs_) {
    if (known && ridge_inc_[k] == 0.0) continue;  // (a NaN goes on: the footprint check sees it)
    const std::uint32_t i = pairs.i[k], j = pairs.j[k];
    double dx = e.x[j] - e.x[i], dy = e.y[j] - e.y[i];
    if (shifts) {
      dx += pairs.shift_x[k];
      dy += pairs.shift_y[k];
    }
    const double rs = e.radius[i] + e.radius[j];
    const double d2 = dx * dx + dy * dy;
    if (d2 >= rs * rs) continue;
    const bool fi = e.is_fixed(i), fj = e.is_fixed(j);
    if (fi && fj) continue;
    const double hi = fi ? e.thickness(j) : e.thickness(i);
    const double hj = fj ? e.thickness(i) : e.thickness(j);
    const HopkinsContactGeometry g =
        hopkins_contact_geometry(cp_, e.radius[i], e.radius[j], hi, hj);
    const double dA = hopkins_ridge_area_loss(g, rs - std::sqrt(d2), hist_[k]);
    if (dA <= 0) continue;
    if (!any) {
      dA_.assign(e.size(), 0.0);
      any = true;
    }
    // share: the thinner element loses more; a coast element loses nothing
    const double wi = fi ? 0.0 : fj ? 1.0 : ridge_share_i(hi, hj);
    dA_[i] += wi * dA;
    dA_[j] += (1.0 - wi) * dA;
    if (!window_ || owned_[std::min(i, j)])  // in a window: the canonical pair's rank
      ridged_.add(dA);
  }
  if (!any) return;
  if (window_) {
    // Owned footprints now (the next half kick reads the owned masses). The ghosts' come with
    // the next sub-step's position halo (deferred_halo_fields); the pairs' plastic overlaps
    // wait for them (after_halo). No message of its own: one halo per sub-step.
    if (dr_.size() != e.size()) dr_.assign(e.size(), 0.0);
    for (std::size_t n = 0; n < e.size(); ++n) {
      if (dA_[n] == 0 || !owned_[n]) continue;  // a ghost's loss is its owner's to compute
      dr_[n] = shrink_footprint(e, n, dA_[n]);
      e.derive_mass(n);
    }
    // The pairs between owned elements now: the next owned pass reads them before the halo.
    for (std::size_t k = 0; k < pairs.size(); ++k)
      if (!pair_ghost_[k]) adjust_plastic_overlap(pairs, k);
    ridged_here_ = true;
    return;
  }
  dr_.assign(e.size(), 0.0);
  for (std::size_t n = 0; n < e.size(); ++n)
    if (dA_[n] != 0) dr_[n] = shrink_footprint(e, n, dA_[n]);
  adjust_plastic_overlaps(pairs);
  e.update_mass();
}

double HopkinsContact::shrink_footprint(ElementStore& e, std::size_t n, double dA) {
  const double a = e.ice_area[n] - dA;
  if (!(a > 0))
    throw InstabilityError("ridging removed all ice area of element id " + std::to_string(e.id[n]) +
                           " (area " + std::to_string(e.ice_area[n]) + " m2, loss " +
                           std::to_string(dA) +
                           " m2 in one sub-step): reduce the sub-step (dynamics.cfl) or raise "
                           "contact.hopkins.c_r");
  e.ice_area[n] = a;  // ice and snow volume unchanged: thickness grows
  const double r = std::sqrt(e.eta[n] * a / constants::kPi);
  const double dr = e.radius[n] - r;
  e.radius[n] = r;
  return dr;
}

void HopkinsContact::adjust_plastic_overlap(const PairList& pairs, std::size_t k) {
  // the radii took up part of the plastic overlap: keep the pair's elastic overlap unchanged
  HopkinsContactHistory& h = hist_[k];
  if (h.delta_p <= 0) return;
  h.delta_p = std::max(0.0, h.delta_p - dr_[pairs.i[k]] - dr_[pairs.j[k]]);
}

void HopkinsContact::adjust_plastic_overlaps(const PairList& pairs) {
  for (std::size_t k = 0; k < pairs.size(); ++k) adjust_plastic_overlap(pairs, k);
}

std::vector<AlignedVector<double>*> HopkinsContact::deferred_halo_fields(ElementStore& e) {
  if (!window_ || !p_.ridging) return {};
  if (dr_.size() != e.size()) dr_.assign(e.size(), 0.0);
  return {&e.ice_area, &e.radius, &dr_};
}

void HopkinsContact::after_halo(ElementStore& e, const PairList& pairs) {
  if (!window_ || !p_.ridging || hist_.size() != pairs.size()) return;
  // Ghosts: footprints and masses as their owners left them (the same function of the same
  // values, so recomputing an unchanged ghost's mass gives its bits again).
  bool ghost_ridged = false;
  for (const std::uint32_t n : ghosts_) {
    e.derive_mass(n);
    ghost_ridged = ghost_ridged || dr_[n] != 0;
  }
  if (!ridged_here_ && !ghost_ridged) return;
  // the pairs with a ghost (after_substep adjusted those between owned elements)
  for (const std::uint32_t k : ghost_pairs_) adjust_plastic_overlap(pairs, k);
  std::fill(dr_.begin(), dr_.end(), 0.0);  // sent as zero until the next ridging
  ridged_here_ = false;
}

namespace {
// +0.0 exactly (a -0.0 history value is packed: the full model must get the same bits).
bool is_plus_zero(double v) {
  return v == 0.0 && !std::signbit(v);
}
// The span of a bond at the end of a parallel window (pack_window / unpack_window).
struct WindowSpan {
  std::int64_t id_i, id_j;
  double chi1, chi2;
  std::uint32_t full_bond;  // the bond's index in the full table
  std::uint32_t partial;    // its partial failures in the window
  std::uint8_t intact;
};
}  // namespace

std::unique_ptr<ContactModel> HopkinsContact::localize(
    const ElementStore& full_e, const PairList& full_pairs, const ElementStore& local_e,
    const PairList& local_pairs, const LocalView& view, ContactModel* spare) const {
  if (hist_.size() != full_pairs.size() || bond_version_ != bonds_.version())
    throw std::logic_error("HopkinsContact::localize: on_rebuild was not called for this list");
  auto c = std::make_unique<HopkinsContact>(p_);
  c->isa_ = isa_;
  auto* s = dynamic_cast<HopkinsContact*>(spare);
  if (s) {  // the last window's arrays, refilled below
    namespace wp = window_pack;
    for (auto [d, o] : {std::pair{&c->kn_, &s->kn_},
                        {&c->ks_, &s->ks_},
                        {&c->sig_t_, &s->sig_t_},
                        {&c->sig_c_, &s->sig_c_},
                        {&c->cn_, &s->cn_},
                        {&c->cs_, &s->cs_}})
      wp::recycle(*d, *o);
    wp::recycle(c->keys_, s->keys_);
    wp::recycle(c->hist_, s->hist_);
    wp::recycle(c->pair_bond_, s->pair_bond_);
    wp::recycle(c->bond_pair_, s->bond_pair_);
    wp::recycle(c->free_pairs_, s->free_pairs_);
    wp::recycle(c->run_break_, s->run_break_);
    wp::recycle(c->owned_, s->owned_);
    wp::recycle(c->ghosts_, s->ghosts_);
    wp::recycle(c->bond_full_, s->bond_full_);
    wp::recycle(c->border_, s->border_);
    wp::recycle(c->pair_slot_, s->pair_slot_);
    wp::recycle(c->pair_ghost_, s->pair_ghost_);
    wp::recycle(c->ghost_pairs_, s->ghost_pairs_);
    wp::recycle(c->free_ghost_, s->free_ghost_);
    wp::recycle(c->free_border_, s->free_border_);
    wp::recycle(c->border_list_, s->border_list_);
    wp::recycle(c->border_bonds_, s->border_bonds_);
    wp::recycle(c->bond_terms_, s->bond_terms_);
    wp::recycle(c->bond_res_, s->bond_res_);
    wp::recycle(c->pair_res_, s->pair_res_);
    wp::recycle(c->ridge_inc_, s->ridge_inc_);
    wp::recycle(c->span_moved_, s->span_moved_);
    wp::recycle(c->span_partial_, s->span_partial_);
    wp::recycle(c->moved_bonds_, s->moved_bonds_);
  }
  const std::vector<std::uint32_t>& pf = *view.pair_full;
  const std::vector<std::uint8_t>& owned = *view.owned;
  const std::vector<std::int64_t>& local_of = *view.local_of;
  // bonds with both elements local and at least one owned: those with both owned, then those
  // with a ghost (the two passes), each in the full table's order
  std::vector<std::uint32_t>& keep = c->bond_full_;
  std::vector<std::uint32_t> ghost_bonds;
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    const std::int64_t li = local_of[bonds_.i[b]], lj = local_of[bonds_.j[b]];
    if (li < 0 || lj < 0 || !(owned[li] || owned[lj])) continue;
    (owned[li] && owned[lj] ? keep : ghost_bonds).push_back(static_cast<std::uint32_t>(b));
  }
  c->split_at_ = keep.size();
  keep.insert(keep.end(), ghost_bonds.begin(), ghost_bonds.end());
  std::vector<std::int32_t>& bond_local = bond_local_scratch_;
  bond_local.assign(bonds_.size(), -1);
  for (std::size_t b = 0; b < keep.size(); ++b) bond_local[keep[b]] = static_cast<std::int32_t>(b);
  c->bonds_ = bonds_.subset(keep, local_of, s ? &s->bonds_ : nullptr);
  const std::size_t nb = keep.size();
  for (auto [dst, src] :
       {std::pair{&c->kn_, &kn_}, std::pair{&c->ks_, &ks_}, std::pair{&c->sig_t_, &sig_t_},
        std::pair{&c->sig_c_, &sig_c_}, std::pair{&c->cn_, &cn_}, std::pair{&c->cs_, &cs_}}) {
    window_pack::gather(*src, keep, *dst);
  }
  c->bond_version_ = c->bonds_.version();
  c->run_break_.assign(nb, 0);
  c->span_moved_.assign(nb, 0);
  c->span_partial_.assign(nb, 0);
  c->moved_bonds_.clear();
  for (std::size_t b = 1; b < nb; ++b) c->run_break_[b] = keep[b] != keep[b - 1] + 1;
  c->inherit_ratios_ = true;
  c->inherited_ok_ = check_ratios(c->inherited_);
  // pair state of the local pairs, and the unbonded contacts in the full model's order
  const std::size_t np = pf.size();
  c->pair_bond_.assign(np, -1);
  c->bond_pair_.assign(nb, -1);
  std::vector<std::int64_t>& pair_local = pair_local_scratch_;
  pair_local.assign(full_pairs.size(), -1);
  window_pack::gather(keys_, pf, c->keys_);
  window_pack::gather(hist_, pf, c->hist_);
  for (std::size_t k = 0; k < np; ++k) {
    const std::uint32_t f = pf[k];
    pair_local[f] = static_cast<std::int64_t>(k);
    const std::int32_t fb = pair_bond_[f];
    if (fb >= 0) {
      c->pair_bond_[k] = bond_local[fb];
      if (bond_pair_[fb] == static_cast<std::int32_t>(f) && bond_local[fb] >= 0)
        c->bond_pair_[bond_local[fb]] = static_cast<std::int32_t>(k);
    }
  }
  for (const std::uint32_t f : free_pairs_)
    if (pair_local[f] >= 0) c->free_pairs_.push_back(static_cast<std::uint32_t>(pair_local[f]));
  c->time_ = time_;
  c->window_ = true;
  c->owned_ = owned;
  for (std::size_t n = 0; n < owned.size(); ++n)
    if (!owned[n]) c->ghosts_.push_back(static_cast<std::uint32_t>(n));
  if (local_e.size() != owned.size() || local_pairs.size() != np)
    throw std::logic_error("HopkinsContact::localize: the local view does not match");
  c->build_split(local_pairs);
  return c;
}

void HopkinsContact::build_split(const PairList& lp) {
  const std::size_t nl = owned_.size(), np = lp.size(), nb = bonds_.size();
  own_lo_ = nl;
  own_hi_ = 0;
  for (std::size_t n = 0; n < nl; ++n)
    if (owned_[n]) own_lo_ = std::min(own_lo_, n), own_hi_ = n + 1;
  if (own_hi_ < own_lo_) own_lo_ = own_hi_ = 0;
  for (std::size_t n = own_lo_; n < own_hi_; ++n)
    if (!owned_[n]) throw std::logic_error("HopkinsContact: the owned elements are not contiguous");
  // border elements: owned, with a pair or a bond to a ghost
  border_.assign(nl, 0);
  pair_ghost_.resize(np);
  ghost_pairs_.clear();
  for (std::size_t k = 0; k < np; ++k) {
    const std::uint32_t i = lp.i[k], j = lp.j[k];
    pair_ghost_[k] = !owned_[i] || !owned_[j];
    if (!pair_ghost_[k]) continue;
    ghost_pairs_.push_back(static_cast<std::uint32_t>(k));
    border_[owned_[i] ? i : j] = 1;
  }
  for (std::size_t b = split_at_; b < nb; ++b)
    border_[owned_[bonds_.i[b]] ? bonds_.i[b] : bonds_.j[b]] = 1;
  border_list_.clear();
  for (std::size_t n = 0; n < nl; ++n)
    if (border_[n]) border_list_.push_back(static_cast<std::uint32_t>(n));
  // kept contact results: the pairs with a border end (every pair with a ghost has one)
  ridge_inc_.assign(np, 0.0);
  pair_slot_.resize(np);
  std::int32_t slots = 0;
  for (std::size_t k = 0; k < np; ++k)
    pair_slot_[k] = border_[lp.i[k]] || border_[lp.j[k]] ? slots++ : -1;
  pair_res_.resize(static_cast<std::size_t>(slots));
  free_ghost_.clear();
  free_border_.clear();
  for (const std::uint32_t k : free_pairs_) {
    if (pair_ghost_[k]) free_ghost_.push_back(k);
    if (pair_slot_[k] >= 0) free_border_.push_back(k);
  }
  // kept bond results: the owned pass's bonds with a border end, then every ghost bond
  border_bonds_.clear();
  for (std::size_t b = 0; b < split_at_; ++b)
    if (border_[bonds_.i[b]] || border_[bonds_.j[b]])
      border_bonds_.push_back(static_cast<std::uint32_t>(b));
  const std::size_t nbb = border_bonds_.size();
  bond_res_.resize(nbb + (nb - split_at_));
  // The border elements' bond terms in the full table's order (merging the two ranges). In
  // the serial pass a run of bonds of one element i (consecutive in the full table) is summed
  // from +0.0 and added at its end; every bond of a border element is one of these.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> seq;  // (local bond, slot)
  seq.reserve(nbb + (nb - split_at_));
  std::size_t p = 0, g = split_at_;
  while (p < nbb || g < nb) {
    const bool take_p = g >= nb || (p < nbb && bond_full_[border_bonds_[p]] < bond_full_[g]);
    if (take_p) {
      seq.emplace_back(border_bonds_[p], static_cast<std::uint32_t>(p));
      ++p;
    } else {
      seq.emplace_back(static_cast<std::uint32_t>(g),
                       static_cast<std::uint32_t>(nbb + g - split_at_));
      ++g;
    }
  }
  auto same_run = [&](std::size_t q, std::size_t r) {  // seq[r] follows seq[q] in one run
    const std::uint32_t a = seq[q].first, b = seq[r].first;
    return bond_full_[b] == bond_full_[a] + 1 && bonds_.i[a] == bonds_.i[b];
  };
  bond_terms_.clear();
  for (std::size_t q = 0; q < seq.size(); ++q) {
    const auto [b, slot] = seq[q];
    const std::uint32_t i = bonds_.i[b], j = bonds_.j[b];
    if (border_[i]) {
      std::uint32_t kind = 0;
      if (q == 0 || !same_run(q - 1, q)) kind |= kTermFirst;
      if (q + 1 == seq.size() || !same_run(q, q + 1)) kind |= kTermLast;
      bond_terms_.push_back({i, slot, kind});
    }
    if (border_[j]) bond_terms_.push_back({j, slot, kTermJ});
  }
}

void HopkinsContact::pack_window(const ElementStore&, const PairList& local_pairs,
                                 const LocalView& view, std::vector<char>& out) const {
  namespace wp = window_pack;
  wp::put(out, time_);
  // history of the canonical pairs that have one
  wp::put_selected(
      out, local_pairs.size(),
      [&](std::size_t k) {
        const HopkinsContactHistory& v = hist_[k];
        if (is_plus_zero(v.xi_x) && is_plus_zero(v.xi_y) && is_plus_zero(v.delta_p)) return false;
        return view.canonical(local_pairs.i[k], local_pairs.j[k]);
      },
      [&](std::size_t k) { return (*view.pair_full)[k]; }, [&](std::size_t k) { return hist_[k]; });
  // the full failures of the canonical bonds in the order recorded, with their bonds' indices
  // in the full table
  std::vector<BondBreakEvent> ev;
  std::vector<std::uint32_t> ev_bond;
  const std::vector<BondBreakEvent>& all = bonds_.events();
  if (event_bond_.size() != all.size())
    throw std::logic_error("HopkinsContact::pack_window: events recorded outside the window");
  for (std::size_t q = 0; q < all.size(); ++q) {
    const std::uint32_t b = event_bond_[q];
    if (!view.canonical(bonds_.i[b], bonds_.j[b])) continue;
    ev.push_back(all[q]);
    ev_bond.push_back(bond_full_[b]);
  }
  // the spans of the canonical bonds that failed (partly or fully) in the window
  std::vector<WindowSpan> spans;
  for (const std::uint32_t b : moved_bonds_) {
    if (!view.canonical(bonds_.i[b], bonds_.j[b])) continue;
    spans.push_back({bonds_.id_i[b], bonds_.id_j[b], bonds_.chi1[b], bonds_.chi2[b], bond_full_[b],
                     span_partial_[b], bonds_.intact[b]});
  }
  wp::put_vector(out, ev);
  wp::put_vector(out, ev_bond);
  wp::put_vector(out, spans);
  wp::put(out, ridged_);
}

void HopkinsContact::unpack_window(const ElementStore&, const PairList& full_pairs,
                                   const std::vector<std::span<const char>>& packed) {
  namespace wp = window_pack;
  if (hist_.size() != full_pairs.size())
    throw std::logic_error("HopkinsContact::unpack_window: not the model of this pair list");
  std::fill(hist_.begin(), hist_.end(), HopkinsContactHistory{});
  struct Ev {
    BondBreakEvent ev;
    std::int64_t bond;
    std::size_t rank, seq;
  };
  std::vector<Ev> events;
  std::uint64_t partial = 0;
  for (std::size_t r = 0; r < packed.size(); ++r) {
    wp::Reader in(packed[r]);
    const double t = in.get<double>();
    if (r == 0) time_ = t;
    const auto idx = in.get_array<std::uint32_t>();
    const auto h = in.get_array<HopkinsContactHistory>();
    for (std::size_t n = 0; n < idx.size(); ++n) hist_[idx[n]] = h[n];
    const auto ev = in.get_vector<BondBreakEvent>();
    const auto ev_bond = in.get_vector<std::uint32_t>();
    const auto spans = in.get_vector<WindowSpan>();
    auto check = [&](std::uint32_t b, std::int64_t id_i, std::int64_t id_j) {
      if (b >= bonds_.size() || bonds_.id_i[b] != id_i || bonds_.id_j[b] != id_j)
        throw std::logic_error("HopkinsContact::unpack_window: not the bond of the event");
    };
    for (const WindowSpan& sp : spans) {
      check(sp.full_bond, sp.id_i, sp.id_j);
      bonds_.chi1[sp.full_bond] = sp.chi1;
      bonds_.chi2[sp.full_bond] = sp.chi2;
      bonds_.intact[sp.full_bond] = sp.intact;
      partial += sp.partial;
    }
    if (ev_bond.size() != ev.size())
      throw std::logic_error("HopkinsContact::unpack_window: events without their bonds");
    for (std::size_t n = 0; n < ev.size(); ++n) {
      check(ev_bond[n], ev[n].id_i, ev[n].id_j);
      events.push_back({ev[n], ev_bond[n], r, n});
    }
    ridged_.merge(in.get<ExactSum>());  // exact: any order, any split
  }
  bonds_.count_partial(partial);
  // The serial run records the failures sub-step by sub-step in bond order, and a bond that
  // breaks joins the unbonded contacts at the end of the list.
  std::stable_sort(events.begin(), events.end(), [](const Ev& a, const Ev& b) {
    if (a.ev.time != b.ev.time) return a.ev.time < b.ev.time;
    if (a.bond != b.bond) return a.bond < b.bond;
    return a.seq < b.seq;
  });
  for (const Ev& x : events) {
    bonds_.record(x.ev);
    if (x.bond < static_cast<std::int64_t>(bond_pair_.size()) && bond_pair_[x.bond] >= 0)
      free_pairs_.push_back(static_cast<std::uint32_t>(bond_pair_[x.bond]));
  }
  flags_valid_ = false;  // spans moved
  ridge_valid_ = false;  // the windows' contact passes ran on their copies
}

double HopkinsContact::max_stiffness(const ElementStore& e) const {
  // Bonds: the equivalent pair stiffness k = m_red omega_b^2 with omega_b^2 the bound of
  // bond_max_omega_sq (translation and rotation of both elements), so that the Model's
  // C_dt sqrt(m_red / k) is C_dt / omega_b; never below the spring stiffness max(k_n, k_s) L
  // of the intact span.
  double k = 0;
  const bool cached = bond_version_ == bonds_.version();
  if (bonds_.size()) update_trig(e);
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    if (!bonds_.intact[b]) continue;
    const BondStiffness s = cached ? BondStiffness{kn_[b], ks_[b]} : stiffness(b);
    const double chi1 = bonds_.chi1[b], chi2 = bonds_.chi2[b], L = bonds_.width[b];
    k = std::max(k, std::max(s.k_n, s.k_s) * L * (chi2 - chi1));
    const std::uint32_t i = bonds_.i[b], j = bonds_.j[b];
    const bool fi = e.is_fixed(i), fj = e.is_fixed(j);
    if (fi && fj) continue;
    BondWorld w = bond_world(bonds_, b, e, Domain{}, cos_[i], sin_[i], cos_[j], sin_[j]);
    w.dx = w.dy = 0;  // the frame and lever arms only
    const BondFrame f = bond_frame(w, s);
    const BondMasses ms{fi ? 0.0 : 1.0 / e.mass[i], fi ? 0.0 : 1.0 / e.inertia[i],
                        fj ? 0.0 : 1.0 / e.mass[j], fj ? 0.0 : 1.0 / e.inertia[j]};
    const double m_red = fi   ? e.mass[j]
                         : fj ? e.mass[i]
                              : e.mass[i] * e.mass[j] / (e.mass[i] + e.mass[j]);
    k = std::max(k, m_red * bond_max_omega_sq(w, f, s, L, chi1, chi2, ms));
  }
  // unbonded: L_c k_e = 4 r_i r_j / (r_i + r_j)^2 E min(h) <= E h_max
  double hmax = 0;
  for (std::size_t n = 0; n < e.size(); ++n)
    if (!e.is_fixed(n)) hmax = std::max(hmax, e.thickness(n));
  return std::max(k, p_.E * hmax);
}

double HopkinsContact::elastic_energy(const ElementStore& e, const Domain& domain) const {
  double u = 0;
  update_trig(e);
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    if (!bonds_.intact[b]) continue;
    const BondStiffness k = stiffness(b);
    const BondFrame f = bond_frame(world(e, domain, b), k);
    u += bond_energy(f, k, bonds_.width[b], bonds_.chi1[b], bonds_.chi2[b]);
  }
  return u;
}

}  // namespace floes
