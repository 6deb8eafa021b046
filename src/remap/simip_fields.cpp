#include "remap/simip_fields.hpp"

#include <cmath>
#include <limits>
#include <span>

#include "core/error.hpp"

namespace floes {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A_e q_e for an ice-weighted mean sum_e w_ec A_e q_e / a_c (NaN where a_c = 0).
std::vector<double> area_times(const ElementStore& st, std::span<const double> q,
                               const char* name) {
  if (q.size() != st.size())
    throw Error(std::string("simip fields: element input '") + name + "' has " +
                std::to_string(q.size()) + " values for " + std::to_string(st.size()) +
                " elements");
  std::vector<double> aq(q.size());
  for (std::size_t e = 0; e < q.size(); ++e) aq[e] = st.ice_area[e] * q[e];
  return aq;
}

// Value of a neighbour for the divergence stencil: finite velocity, 0 on land, or "none".
inline bool neighbour_value(const Grid& g, const std::vector<double>& f, int i, int j, double& v) {
  if (i < 0 || j < 0 || i >= g.nx() || j >= g.ny()) return false;
  if (!g.is_ocean(i, j)) {
    v = 0.0;
    return true;
  }
  v = f[g.index(i, j)];
  return std::isfinite(v);
}
}  // namespace

std::vector<double> velocity_divergence(const Grid& g, const std::vector<double>& u,
                                        const std::vector<double>& v) {
  std::vector<double> div(g.size(), kNaN);
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      const std::size_t c = g.index(i, j);
      if (!g.is_ocean(c) || !std::isfinite(u[c]) || !std::isfinite(v[c])) continue;
      double d = 0.0;
      {  // du/dx
        double fl, fr, xl, xr;
        const bool l = neighbour_value(g, u, i - 1, j, fl), r = neighbour_value(g, u, i + 1, j, fr);
        xl = l ? g.xc(i - 1) : g.xc(i);
        xr = r ? g.xc(i + 1) : g.xc(i);
        if (!l) fl = u[c];
        if (!r) fr = u[c];
        if (l || r) d += (fr - fl) / (xr - xl);
      }
      {  // dv/dy
        double fb, ft, yb, yt;
        const bool b = neighbour_value(g, v, i, j - 1, fb), t = neighbour_value(g, v, i, j + 1, ft);
        yb = b ? g.yc(j - 1) : g.yc(j);
        yt = t ? g.yc(j + 1) : g.yc(j);
        if (!b) fb = v[c];
        if (!t) ft = v[c];
        if (b || t) d += (ft - fb) / (yt - yb);
      }
      div[c] = d;
    }
  return div;
}

GriddedFields compute_simip_fields(const Grid& grid, const ElementStore& st, const RemapWeights& w,
                                   double time, double dt, const SimipElementInputs* inputs,
                                   const GridIceState* ice) {
  GridIceState own;
  if (!ice) own = remap_ice_state(grid, st, w);
  const GridIceState& s = ice ? *ice : own;
  const std::size_t nc = grid.size();
  GriddedFields out;
  out.time = time;
  out.dt = dt;
  const double rho_ice = st.mass_params().rho_ice;
  std::vector<double> siconc(nc, kNaN), sivol(nc, kNaN), simass(nc, kNaN), sithick(nc, kNaN),
      sisnthick(nc, kNaN), siu(nc, kNaN), siv(nc, kNaN), sispeed(nc, kNaN);
  for (std::size_t c = 0; c < nc; ++c) {
    if (!grid.is_ocean(c)) continue;
    const double area = grid.cell_area(c);
    siconc[c] = 100.0 * s.concentration[c];
    sivol[c] = s.ice_volume[c] / area;
    simass[c] = rho_ice * s.ice_volume[c] / area;
    if (s.ice_area[c] > 0.0) {
      sithick[c] = s.thickness[c];
      sisnthick[c] = s.snow_volume[c] / s.ice_area[c];
      siu[c] = s.u[c];
      siv[c] = s.v[c];
      if (std::isfinite(siu[c])) sispeed[c] = std::hypot(siu[c], siv[c]);
    }
  }
  out.fields["sidivvel"] = velocity_divergence(grid, siu, siv);
  out.fields["siconc"] = std::move(siconc);
  out.fields["sivol"] = std::move(sivol);
  out.fields["simass"] = std::move(simass);
  out.fields["sithick"] = std::move(sithick);
  out.fields["sisnthick"] = std::move(sisnthick);
  out.fields["siu"] = std::move(siu);
  out.fields["siv"] = std::move(siv);
  out.fields["sispeed"] = std::move(sispeed);
  // The ice-weighted means and the mass rates per cell area, remapped in one reduction.
  std::vector<std::string> names;
  std::vector<std::vector<double>> element_values;
  std::vector<char> per_area;  // 1: divided by the cell area, 0: by the ice area
  const auto mean = [&](const char* name, std::span<const double> q) {
    names.push_back(name);
    element_values.push_back(area_times(st, q, name));
    per_area.push_back(0);
  };
  mean("sitemptop", st.surface_temperature);
  if (inputs) {
    const auto add = [&](const char* name, std::span<const double> q) {
      if (!q.empty()) mean(name, q);
    };
    add("sistrxdtop", inputs->tau_air_x);
    add("sistrydtop", inputs->tau_air_y);
    add("sistrxubot", inputs->tau_ocean_x);
    add("sistryubot", inputs->tau_ocean_y);
    add("sicompstren", inputs->compressive_strength);
    for (const auto& [name, q] : inputs->mass_rates) {
      if (q.size() != st.size())
        throw Error("simip fields: mass rate '" + name + "' has " + std::to_string(q.size()) +
                    " values for " + std::to_string(st.size()) + " elements");
      names.push_back(name);
      element_values.push_back(q);
      per_area.push_back(1);
    }
  }
  std::vector<std::span<const double>> fields;
  for (const auto& v : element_values) fields.push_back(v);
  std::vector<std::vector<double>> g = w.to_grid(fields);
  for (std::size_t k = 0; k < names.size(); ++k) {
    for (std::size_t c = 0; c < nc; ++c) {
      if (per_area[k])
        g[k][c] = grid.is_ocean(c) ? g[k][c] / grid.cell_area(c) : kNaN;
      else
        g[k][c] = s.ice_area[c] > 0.0 ? g[k][c] / s.ice_area[c] : kNaN;
    }
    out.fields[names[k]] = std::move(g[k]);
  }
  out.scalars["floes_element_area"] = s.element_ice_area;
  out.scalars["floes_clipped_area"] = s.clipped_area;
  return out;
}

}  // namespace floes
