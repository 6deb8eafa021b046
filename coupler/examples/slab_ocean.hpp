#pragma once
// The host side of the coupling examples: a slab mixed-layer ocean and data winds on floes'
// grid. slab_ocean.f90 is the same ocean written in Fortran; both evaluate every formula in
// the same order (parentheses spelled out), so a C++ host and a Fortran host give
// bit-identical answers.
//
// Per ocean cell c with ice fraction a (Si_ifrac), over one coupling interval dt:
//   heat      q_c   = a (F_melth + F_swpen) + (1 - a) Q_ow                    W m-2
//             T    += dt q_c / (rho_w c_w H)                                  K
//   fresh     S    -= dt a F_meltw S / (rho_w H)                              psu (dilution)
//   momentum  u    += dt (a tau_x / (rho_w H) - (u - u_bg) / t_damp)          m s-1
//             v    += dt (a tau_y / (rho_w H) - (v - v_bg) / t_damp)
// with F_melth, F_swpen, F_meltw, tau = Fioi_taux/Fioi_tauy per unit ice area from floes
// (positive into the ocean), a prescribed open-water heat flux Q_ow, and a background
// shear current u_bg = U_bg (y - y_mid) / (L_y / 2), v_bg = 0.
// Data winds at time t (s): Sa_u = W_u min(1, t / t_ramp), Sa_v = W_v (x - x_mid) / (L_x / 2).
// The heat and freshwater the ocean receives from the ice, sum_c a F A_c dt, are booked.
#include <algorithm>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace floes::examples {

struct SlabOceanParams {
  double depth = 30.0;             // m, mixed-layer depth H
  double rho_water = 1026.0;       // kg m-3
  double cp_water = 4218.0;        // J kg-1 K-1
  double open_water_flux = -20.0;  // W m-2, Q_ow, net heat into the ocean over open water
  double damping_time = 172800.0;  // s, t_damp of the currents towards the background
  double background_speed = 0.1;   // m s-1, U_bg
  double initial_sst = 271.45;     // K
  double initial_sss = 34.0;       // psu
  double wind_u = 10.0;            // m s-1, W_u
  double wind_v = 4.0;             // m s-1, W_v
  double wind_ramp = 43200.0;      // s, t_ramp
};

struct SlabOcean {
  int nx = 0, ny = 0;
  std::vector<int> mask;       // 1 ocean, 0 land
  std::vector<double> area;    // m2
  std::vector<double> xc, yc;  // m, cell centres (nx, ny)
  std::vector<double> sst, sss, u, v, u_bg, v_bg;
  std::vector<double> sa_u, sa_v;  // data winds, m s-1
  double heat_from_ice = 0;        // J, sum over steps and cells of a (F_melth + F_swpen) A dt
  double water_from_ice = 0;       // kg, sum of a F_meltw A dt
};

inline SlabOcean make_slab_ocean(const SlabOceanParams& p, int nx, int ny,
                                 const std::vector<double>& xc, const std::vector<double>& yc,
                                 const std::vector<int>& mask, const std::vector<double>& area) {
  SlabOcean o;
  o.nx = nx;
  o.ny = ny;
  o.xc = xc;
  o.yc = yc;
  o.mask = mask;
  o.area = area;
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  o.sst.assign(n, p.initial_sst);
  o.sss.assign(n, p.initial_sss);
  o.u_bg.assign(n, 0.0);
  o.v_bg.assign(n, 0.0);
  o.sa_u.assign(n, 0.0);
  o.sa_v.assign(n, 0.0);
  const double y_mid = 0.5 * (yc[0] + yc[ny - 1]);
  const double y_half = 0.5 * (yc[ny - 1] - yc[0]);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * nx + i;
      if (mask[c] == 1) o.u_bg[c] = p.background_speed * ((yc[j] - y_mid) / y_half);
    }
  }
  o.u = o.u_bg;
  o.v = o.v_bg;
  return o;
}

/// Data winds at time t (s).
inline void set_winds(const SlabOceanParams& p, SlabOcean& o, double t) {
  const double ramp = std::min(1.0, t / p.wind_ramp);
  const double x_mid = 0.5 * (o.xc[0] + o.xc[o.nx - 1]);
  const double x_half = 0.5 * (o.xc[o.nx - 1] - o.xc[0]);
  for (int j = 0; j < o.ny; ++j) {
    for (int i = 0; i < o.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * o.nx + i;
      o.sa_u[c] = p.wind_u * ramp;
      o.sa_v[c] = p.wind_v * ((o.xc[i] - x_mid) / x_half);
    }
  }
}

/// Fluxes from floes over one coupling interval (per unit ice area, into the ocean).
struct IceToOcean {
  const double* ifrac;  // 1
  const double* melth;  // W m-2
  const double* swpen;  // W m-2
  const double* meltw;  // kg m-2 s-1
  const double* taux;   // N m-2
  const double* tauy;   // N m-2
};

/// Step the slab over dt (s) with the fluxes of the interval just done.
inline void step_slab_ocean(const SlabOceanParams& p, SlabOcean& o, const IceToOcean& f,
                            double dt) {
  const double heat_capacity = (p.rho_water * p.cp_water) * p.depth;  // J m-2 K-1
  const double mass = p.rho_water * p.depth;                          // kg m-2
  const std::size_t n = o.sst.size();
  for (std::size_t c = 0; c < n; ++c) {
    if (o.mask[c] != 1) continue;
    const double a = f.ifrac[c];
    const double q_ice = a * (f.melth[c] + f.swpen[c]);
    const double q = q_ice + (1.0 - a) * p.open_water_flux;
    const double fw = a * f.meltw[c];
    o.sst[c] = o.sst[c] + (dt * q) / heat_capacity;
    o.sss[c] = o.sss[c] - ((dt * fw) * o.sss[c]) / mass;
    o.u[c] = o.u[c] + dt * ((a * f.taux[c]) / mass - (o.u[c] - o.u_bg[c]) / p.damping_time);
    o.v[c] = o.v[c] + dt * ((a * f.tauy[c]) / mass - (o.v[c] - o.v_bg[c]) / p.damping_time);
    o.heat_from_ice = o.heat_from_ice + (q_ice * o.area[c]) * dt;
    o.water_from_ice = o.water_from_ice + (fw * o.area[c]) * dt;
  }
}

/// Write n values as exact bit patterns, one line per value: "name index sign hex", with
/// the sign bit apart and the other 63 bits as 16 upper-case hex digits (the Fortran host
/// writes the same lines with the Z16.16 edit descriptor).
inline void write_bits(std::FILE* out, const char* name, const double* v, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    std::uint64_t bits;
    std::memcpy(&bits, &v[k], sizeof bits);
    std::fprintf(out, "%s %zu %d %016" PRIX64 "\n", name, k + 1, static_cast<int>(bits >> 63),
                 static_cast<std::uint64_t>(bits & 0x7fffffffffffffffULL));
  }
}

/// The exports every host writes at the end, in this order, then the ocean state.
inline const std::vector<std::string>& compared_exports() {
  static const std::vector<std::string> names = {
      "Si_ifrac",  "Si_vice",   "Si_vsno",    "Si_t",       "Faii_taux",  "Faii_tauy",
      "Fioi_taux", "Fioi_tauy", "Fioi_melth", "Fioi_swpen", "Fioi_meltw", "Fioi_salt"};
  return names;
}

inline void write_ocean(std::FILE* out, const SlabOcean& o) {
  write_bits(out, "sst", o.sst.data(), o.sst.size());
  write_bits(out, "sss", o.sss.data(), o.sss.size());
  write_bits(out, "u", o.u.data(), o.u.size());
  write_bits(out, "v", o.v.data(), o.v.size());
  write_bits(out, "heat_from_ice", &o.heat_from_ice, 1);
  write_bits(out, "water_from_ice", &o.water_from_ice, 1);
}

}  // namespace floes::examples
