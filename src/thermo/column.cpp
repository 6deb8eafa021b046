#include "thermo/column.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace floes::thermo {
namespace {

constexpr double kQsat1 = 11637800.0;  // kg m-3, CICE qqqice
constexpr double kQsat2 = 5897.8;      // K, CICE TTTice

[[noreturn]] void fail_state(const char* what, const ColumnState& s, const ColumnForcing& f) {
  std::ostringstream m;
  m.precision(10);
  m << "thermodynamics (zero_layer): " << what << " (A = " << s.ice_area
    << " m2, V = " << s.ice_volume << " m3, V_s = " << s.snow_volume << " m3, T_s = " << s.t_surface
    << " K; forcing SW = " << f.sw_down << ", LW = " << f.lw_down << " W m-2, T_air = " << f.t_air
    << " K, wind = " << f.wind_speed
    << " m s-1). Check the forcing fields for NaN or unphysical values.";
  throw InstabilityError(m.str());
}

bool finite_forcing(const ColumnForcing& f) {
  return std::isfinite(f.sw_down) && std::isfinite(f.lw_down) && std::isfinite(f.t_air) &&
         std::isfinite(f.q_air) && std::isfinite(f.wind_speed) && std::isfinite(f.rho_air) &&
         std::isfinite(f.snowfall) && std::isfinite(f.rain) && std::isfinite(f.t_water) &&
         std::isfinite(f.s_water) && std::isfinite(f.ocean_stress) &&
         std::isfinite(f.ocean_heat_flux) && std::isfinite(f.sensible) && std::isfinite(f.latent) &&
         std::isfinite(f.t_surface) && std::isfinite(f.albedo);
}

/// Fraction of the surface covered by snow, f_s = h_s / (h_s + h_patch).
double snow_fraction(const AlbedoParams& a, double h_snow) {
  return h_snow > 0 ? h_snow / (h_snow + a.h_snow_patch) : 0.0;
}

/// Melt ramp in [0, 1]: 0 below T_melt - dT_melt, 1 at T_melt.
double melt_factor(const AlbedoParams& a, double t_surface, double t_melt) {
  if (a.melt_range <= 0) return t_surface >= t_melt ? 1.0 : 0.0;
  return std::clamp((t_surface - (t_melt - a.melt_range)) / a.melt_range, 0.0, 1.0);
}

/// Bare-ice albedo: dry value lowered toward melting, thin ice tending to the ocean albedo
/// with the CICE arctangent ramp f_h = min(atan(4 h / 1 m) / atan(4 h_ref / 1 m), 1).
double ice_albedo(const AlbedoParams& a, double h_ice, double t_surface, double t_melt) {
  const double alpha_thick = a.ice_dry - a.ice_melt_drop * melt_factor(a, t_surface, t_melt);
  const double fh =
      a.h_ref > 0 ? std::min(std::atan(4.0 * h_ice) / std::atan(4.0 * a.h_ref), 1.0) : 1.0;
  return a.ocean + (alpha_thick - a.ocean) * fh;
}

double snow_albedo(const AlbedoParams& a, double t_surface, double t_melt) {
  return a.snow_dry - a.snow_melt_drop * melt_factor(a, t_surface, t_melt);
}

}  // namespace

Qsat qsat_ice(double t, double rho_air) {
  const double q = kQsat1 / rho_air * std::exp(-kQsat2 / t);
  return {q, q * kQsat2 / (t * t)};
}

double surface_albedo(const AlbedoParams& p, double h_ice, double h_snow, double t_surface,
                      double t_melt) {
  const double fs = snow_fraction(p, h_snow);
  return fs * snow_albedo(p, t_surface, t_melt) +
         (1.0 - fs) * ice_albedo(p, h_ice, t_surface, t_melt);
}

SurfaceSolve solve_surface_temperature(const ZeroLayerParams& p, const ColumnForcing& f,
                                       double sw_absorbed, double conductance, double t_base) {
  // Temperature-independent part of the surface balance.
  const double f_rad_in = sw_absorbed + p.emissivity * f.lw_down;
  const double c_sens = f.rho_air * p.cp_air * p.bulk_ch * f.wind_speed;             // W m-2 K-1
  const double c_lat = f.rho_air * p.latent_sublimation * p.bulk_ce * f.wind_speed;  // W m-2
  auto eval = [&](double t, double& g, double& dg, double& sens, double& lat) {
    double dsens = 0, dlat = 0;
    if (f.prescribed_turbulent) {
      sens = f.sensible;
      lat = f.latent;
    } else {
      const Qsat qs = qsat_ice(t, f.rho_air);
      sens = c_sens * (f.t_air - t);
      lat = c_lat * (f.q_air - qs.q);
      dsens = -c_sens;
      dlat = -c_lat * qs.dqdt;
    }
    const double t3 = t * t * t;
    const double f_sfc = f_rad_in - p.emissivity * p.sigma * t3 * t + sens + lat;
    g = f_sfc + conductance * (t_base - t);
    dg = -4.0 * p.emissivity * p.sigma * t3 + dsens + dlat - conductance;
    return f_sfc;
  };

  SurfaceSolve r;
  double g = 0, dg = 0, sens = 0, lat = 0;
  double t = p.t_melt;
  double f_sfc = eval(t, g, dg, sens, lat);
  r.g_melt = g;
  if (g >= 0) {
    // Melting: the surface is held at T_melt and the surplus melts snow, then ice.
    r.t_surface = p.t_melt;
    r.f_melt = g;
    r.f_atm = f_sfc;
    r.f_conductive = conductance * (t_base - p.t_melt);
    r.sensible = sens;
    r.latent = lat;
    r.converged = true;
    return r;
  }
  // g(T_melt) < 0: the root lies below T_melt; g is decreasing and concave so Newton from
  // the right converges monotonically (each iterate stays right of the root).
  for (int it = 1; it <= p.newton_max_iter; ++it) {
    const double dt = -g / dg;
    t += dt;
    f_sfc = eval(t, g, dg, sens, lat);
    r.iterations = it;
    if (std::abs(dt) < p.newton_tol || g == 0.0) {
      r.converged = std::isfinite(t);
      break;
    }
  }
  r.t_surface = t;
  r.f_conductive = conductance * (t_base - t);
  // Frozen surface: the atmosphere receives exactly what is conducted, F_atm = -F_c, so the
  // column energy budget closes to round-off; F_sfc(T_s) differs from it by the Newton
  // residual (below newton_tol times |dG/dT|).
  r.f_atm = -r.f_conductive;
  r.residual = f_sfc + r.f_conductive;
  r.sensible = sens;
  r.latent = lat;
  return r;
}

ColumnBudget zero_layer_step(const ZeroLayerParams& p, const ColumnForcing& f, double dt,
                             ColumnState& s) {
  if (!(s.ice_area > 0) || !std::isfinite(s.ice_area) || !(s.ice_volume >= 0) ||
      !std::isfinite(s.ice_volume) || !(s.snow_volume >= 0) || !std::isfinite(s.snow_volume) ||
      !std::isfinite(s.t_surface)) {
    fail_state("element state is not physical", s, f);
  }
  if (!finite_forcing(f)) fail_state("forcing is not finite", s, f);
  if (p.brine_reservoir && !(p.reservoir_max_fraction >= 0.0 && p.reservoir_max_fraction < 1.0)) {
    throw ConfigError(
        "thermodynamics (zero_layer): reservoir_max_fraction must lie in [0, 1); "
        "set thermo.reservoir_max_fraction to a value such as 0.5");
  }

  ColumnBudget b;
  const double a = s.ice_area;
  const double ad = a * dt;  // m2 s
  const double lf = p.latent_fusion;
  double m_ice = p.rho_ice * s.ice_volume;     // kg
  double m_snow = p.rho_snow * s.snow_volume;  // kg

  // 1. Snowfall and rain (rain passes through to the ocean).
  b.snowfall = f.snowfall * ad;
  m_snow += b.snowfall;
  b.rain = f.rain * ad;

  const double h = m_ice / (p.rho_ice * a);
  const double hs = m_snow / (p.rho_snow * a);
  const double t_f = freezing_temperature(f.s_water);

  // 2. Shortwave: snow-covered fraction f_s absorbs all its net SW at the surface; the
  //    bare-ice fraction passes i0 of its net SW through to the ocean (CICE convention).
  const AlbedoParams& al = p.albedo;
  const double fs = snow_fraction(al, hs);
  if (f.prescribed_albedo && !(f.albedo >= 0.0 && f.albedo <= 1.0)) {
    fail_state("prescribed albedo is outside [0, 1]", s, f);
  }
  const double a_snow = f.prescribed_albedo ? f.albedo : snow_albedo(al, s.t_surface, p.t_melt);
  const double a_ice = f.prescribed_albedo ? f.albedo : ice_albedo(al, h, s.t_surface, p.t_melt);
  b.albedo = fs * a_snow + (1.0 - fs) * a_ice;
  const double sw_net_snow = fs * (1.0 - a_snow) * f.sw_down;
  const double sw_net_ice = (1.0 - fs) * (1.0 - a_ice) * f.sw_down;
  double sw_pen = p.i0 * sw_net_ice;                  // W m-2
  double sw_abs = sw_net_snow + sw_net_ice - sw_pen;  // W m-2
  // Brine-pocket reservoir: the penetrating shortwave is stored up to Q_max; what does not
  // fit is absorbed at the surface.
  const bool reservoir = p.brine_reservoir;
  double r_heat = reservoir ? std::max(s.brine_heat, 0.0) : 0.0;  // J
  if (reservoir) {
    const double q_max = p.reservoir_max_fraction * lf * m_ice;  // J (m_ice before this step)
    const double stored = std::min(sw_pen * ad, std::max(q_max - r_heat, 0.0));
    const double overflow = sw_pen - stored / ad;  // W m-2
    sw_abs += overflow;
    sw_pen -= overflow;
    b.sw_to_reservoir = stored;
    r_heat += stored;
  }

  // 3. Surface temperature and conduction.
  const double resistance = std::max(h + (p.k_ice / p.k_snow) * hs, p.h_cond_min);  // m
  const double conductance = p.k_ice / resistance;                                  // W m-2 K-1
  SurfaceSolve sol;
  if (f.prescribed_t_surface) {
    sol.t_surface = f.t_surface;
    sol.f_conductive = conductance * (t_f - f.t_surface);
    sol.f_atm = -sol.f_conductive;  // the atmosphere takes what is conducted
    sol.converged = true;
  } else {
    sol = solve_surface_temperature(p, f, sw_abs, conductance, t_f);
    if (!sol.converged) fail_state("surface temperature solve did not converge", s, f);
  }
  // Reservoir release: a surface that would freeze receives q_r = min(R / (A dt), -G(T_melt))
  // from the reservoir, enough at most to hold it at T_melt. The solve is repeated with q_r
  // as an extra surface source; the atmosphere then takes F_sfc = f_atm - q_r.
  double q_r = 0;  // W m-2
  if (reservoir && p.reservoir_release == ReservoirRelease::Surface && r_heat > 0 &&
      !f.prescribed_t_surface && sol.f_melt <= 0) {
    q_r = std::min(r_heat / ad, std::max(-sol.g_melt, 0.0));
    if (q_r > 0) {
      sol = solve_surface_temperature(p, f, sw_abs + q_r, conductance, t_f);
      if (!sol.converged) fail_state("surface temperature solve did not converge", s, f);
      b.heat_from_reservoir = q_r * ad;
      r_heat = std::max(r_heat - b.heat_from_reservoir, 0.0);
    }
  }
  b.newton_iterations = sol.iterations;
  b.heat_atm = (sol.f_atm - q_r) * ad;
  b.heat_conductive = sol.f_conductive * ad;
  b.sw_absorbed = sw_abs * ad;
  b.heat_sensible = sol.sensible * ad;
  b.heat_latent = sol.latent * ad;
  {
    const double ts2 = sol.t_surface * sol.t_surface;
    b.lw_up = p.emissivity * p.sigma * ts2 * ts2 * ad;
  }
  b.sw_penetrating = reservoir ? b.sw_to_reservoir : sw_pen * ad;
  b.heat_to_ocean = b.sw_penetrating - b.sw_to_reservoir;
  b.freshwater_to_ocean = b.rain;

  // 4. Sublimation (latent < 0) or deposition (latent > 0): mass flux -F_lat / L_sub.
  const double sub = -sol.latent * ad / p.latent_sublimation;  // kg, > 0 = sublimation
  if (sub > 0) {
    b.sublimation_snow = std::min(sub, m_snow);
    m_snow -= b.sublimation_snow;
    b.sublimation_ice = std::min(sub - b.sublimation_snow, m_ice);
    m_ice -= b.sublimation_ice;
    // Vapour the vanished column could not supply comes from the ocean under it.
    const double short_mass = sub - b.sublimation_snow - b.sublimation_ice;
    if (short_mass > 0) {
      b.vapour_from_ocean = short_mass;
      b.freshwater_to_ocean -= short_mass;
      b.heat_to_ocean -= short_mass * (p.latent_sublimation - lf);
    }
  } else if (sub < 0) {
    b.condensation_snow = -sub;
    m_snow += b.condensation_snow;
  }

  // 5. Surface melt: snow first, then ice; energy left once both are gone goes to the ocean.
  double e_top = sol.f_melt * ad;  // J
  if (e_top > 0) {
    b.top_melt_snow = std::min(m_snow, e_top / lf);
    m_snow -= b.top_melt_snow;
    e_top -= b.top_melt_snow * lf;
    b.top_melt_ice = std::min(m_ice, std::max(e_top, 0.0) / lf);
    m_ice -= b.top_melt_ice;
    e_top -= b.top_melt_ice * lf;
    b.heat_top_melt = (b.top_melt_snow + b.top_melt_ice) * lf;
    if (e_top > 0) b.heat_to_ocean += e_top;
  }

  // 6. Base: rho_i L_f dh/dt = F_c - F_ocn (growth > 0).
  double f_ocn = f.ocean_heat_flux;
  if (p.ocean_mode == OceanHeatFluxMode::Bulk) {
    const double u_star = std::max(std::sqrt(std::abs(f.ocean_stress) / p.rho_water), p.u_star_min);
    f_ocn = p.rho_water * p.cp_water * p.ocean_ch * u_star * (f.t_water - t_f);
    if (f_ocn > 0) f_ocn = std::min(f_ocn, std::max(f.ocean_heat_flux_max, 0.0));
  }
  b.heat_ocean_used = f_ocn * ad;
  b.heat_to_ocean -= b.heat_ocean_used;
  // Reservoir release by conduction: the frozen column's upward conductive flux first carries
  // the reservoir heat away, q_c = min(R / (A dt), F_c); the base sees F_c - q_c.
  double q_c = 0;  // W m-2
  if (reservoir && p.reservoir_release == ReservoirRelease::Conduction && r_heat > 0 &&
      sol.f_melt <= 0 && sol.f_conductive > 0) {
    q_c = std::min(r_heat / ad, sol.f_conductive);
    b.heat_from_reservoir = q_c * ad;
    r_heat = std::max(r_heat - b.heat_from_reservoir, 0.0);
  }
  const double e_base = (sol.f_conductive - q_c - f_ocn) * ad;  // J, > 0 freezes
  if (e_base >= 0) {
    b.basal_growth = e_base / lf;
    m_ice += b.basal_growth;
    b.heat_basal = -e_base;
  } else {
    double e = -e_base;
    b.basal_melt_ice = std::min(m_ice, e / lf);
    m_ice -= b.basal_melt_ice;
    e -= b.basal_melt_ice * lf;
    if (e > 0 && m_ice <= 0) {
      b.basal_melt_snow = std::min(m_snow, e / lf);
      m_snow -= b.basal_melt_snow;
      e -= b.basal_melt_snow * lf;
    }
    b.heat_basal = (b.basal_melt_ice + b.basal_melt_snow) * lf;
    if (e > 0) b.heat_to_ocean += e;  // ocean heat that found no ice to melt stays in the ocean
  }

  // 6b. Reservoir above its cap (the ice thinned) melts ice at the top until
  //     R' = f L_f m' with R' = R - L_f (m - m'): m' = (L_f m - R) / ((1 - f) L_f). With the
  //     ice gone, the heat left passes to the ocean.
  if (reservoir) {
    const double fmax = p.reservoir_max_fraction;
    if (m_ice > 0 && r_heat > fmax * lf * m_ice) {
      const double m_new = std::max((lf * m_ice - r_heat) / ((1.0 - fmax) * lf), 0.0);
      const double melted = m_ice - m_new;
      b.reservoir_melt = melted * lf;
      b.top_melt_ice += melted;
      b.heat_top_melt += melted * lf;
      m_ice = m_new;
      r_heat = std::max(r_heat - b.reservoir_melt, 0.0);
    }
    if (m_ice <= 0 && r_heat > 0) {
      b.reservoir_to_ocean = r_heat;
      b.heat_to_ocean += r_heat;
      r_heat = 0;
    }
    s.brine_heat = r_heat;
  }

  // 7. Snow with no ice under it falls into the ocean, melted by ocean heat.
  if (m_ice <= 0 && m_snow > 0) {
    b.basal_melt_snow += m_snow;
    b.heat_basal += m_snow * lf;
    b.heat_ocean_used += m_snow * lf;
    b.heat_to_ocean -= m_snow * lf;
    m_snow = 0;
  }

  // 8. Snow-ice at negative freeboard (Lepparanta 1983 flood-freeze, mass conserving): the
  //    draft d = (m_i + m_s) / (rho_w A) is unchanged; snow of mass dm becomes ice until the
  //    ice thickness equals the draft: dm = rho_i (d - h) A <= rho_i rho_s h_s A / rho_w.
  if (p.snow_ice && m_ice > 0 && m_snow > 0) {
    const double draft = (m_ice + m_snow) / (p.rho_water * a);
    const double h_now = m_ice / (p.rho_ice * a);
    if (draft > h_now) {
      b.snow_to_ice = std::min(p.rho_ice * (draft - h_now) * a, m_snow);
      m_snow -= b.snow_to_ice;
      m_ice += b.snow_to_ice;
    }
  }

  b.freshwater_to_ocean +=
      b.top_melt_snow + b.top_melt_ice + b.basal_melt_ice + b.basal_melt_snow - b.basal_growth;
  b.salt_to_ocean =
      1e-3 * p.ice_salinity *
      (b.top_melt_ice + b.basal_melt_ice + b.sublimation_ice - b.basal_growth - b.snow_to_ice);

  s.ice_volume = std::max(m_ice, 0.0) / p.rho_ice;
  s.snow_volume = std::max(m_snow, 0.0) / p.rho_snow;
  s.t_surface = sol.t_surface;
  if (!std::isfinite(s.ice_volume) || !std::isfinite(s.snow_volume)) {
    fail_state("state became non-finite", s, f);
  }
  return b;
}

CouplingFluxes coupling_fluxes(const ColumnBudget& b, double ice_area, double dt) {
  CouplingFluxes c;
  const double inv = 1.0 / (ice_area * dt);
  c.faii_lat = b.heat_latent * inv;
  c.faii_sen = b.heat_sensible * inv;
  c.faii_lwup = -b.lw_up * inv;
  c.faii_evap = -(b.sublimation_ice + b.sublimation_snow + b.vapour_from_ocean -
                  b.condensation_snow - b.condensation_ice) *
                inv;
  c.faii_swnet = (b.sw_absorbed + b.sw_penetrating) * inv;
  const double sw_to_ocean = b.sw_penetrating - b.sw_to_reservoir;
  c.fioi_melth = (b.heat_to_ocean - sw_to_ocean) * inv;
  c.fioi_swpen = sw_to_ocean * inv;
  c.fioi_meltw = b.freshwater_to_ocean * inv;
  c.fioi_salt = b.salt_to_ocean * inv;
  return c;
}

RemovalBooking book_removal(const ZeroLayerParams& p, double ice_volume, double snow_volume) {
  RemovalBooking r;
  r.ice_mass = p.rho_ice * ice_volume;
  r.snow_mass = p.rho_snow * snow_volume;
  r.freshwater_to_ocean = r.ice_mass + r.snow_mass;
  r.salt_to_ocean = 1e-3 * p.ice_salinity * r.ice_mass;
  r.heat_to_ocean = -p.latent_fusion * (r.ice_mass + r.snow_mass);
  return r;
}

}  // namespace floes::thermo
