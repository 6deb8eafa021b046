// T3 (VERIFICATION.md) as far as the thermodynamics module reaches: a scene of elements in
// four cells of a slab mixed-layer ocean under the Semtner/Fletcher seasonal forcing for two
// years in 6-hour coupling steps, with column growth and melt, lateral melt, removal of
// elements below a_min, frazil in open water and creation of new elements from it.
// Every coupling step:
//   d(ice + snow mass in elements + frazil not yet in elements) = named sources - sinks
//   d(ice latent energy + mixed-layer heat) = atmosphere + deep heat flux
// close to 1e-12 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "thermo/budget.hpp"
#include "thermo/semtner_fletcher.hpp"
#include "thermo/thermodynamics.hpp"

using namespace floes::thermo;

namespace {

struct Scene {
  std::vector<double> a, v, vs, ts;
  std::vector<std::uint8_t> kind;
  std::vector<std::size_t> cell;  // owning cell of each element (the remap's job in the model)
  void add(std::size_t c, double area, double h, double hs) {
    a.push_back(area);
    v.push_back(area * h);
    vs.push_back(area * hs);
    ts.push_back(260.0);
    kind.push_back(0);
    cell.push_back(c);
  }
  void compact(const std::vector<char>& remove) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (remove[i]) continue;
      a[k] = a[i], v[k] = v[i], vs[k] = vs[i], ts[k] = ts[i], kind[k] = kind[i], cell[k] = cell[i];
      ++k;
    }
    for (auto* f : {&a, &v, &vs, &ts}) f->resize(k);
    kind.resize(k);
    cell.resize(k);
  }
};

}  // namespace

TEST(ThermoBudgetScene, MassAndEnergyCloseEveryStepWithCreationAndRemoval) {
  ZeroLayerParams p;  // bulk ocean heat flux from the slab SST
  ThermoOptions opt;
  opt.a_min = 2.0e6;
  opt.h_min_new = 0.1;
  auto thermo = make_thermodynamics("zero_layer", p, opt);
  SlabOceanParams slab;
  slab.mixed_layer_depth = 10.0;
  slab.deep_heat_flux = 2.0;
  LateralMeltParams lat;
  OpenWaterParams ow;
  SemtnerFletcherParams sf;

  const std::size_t nc = 4;
  const std::vector<double> cell_area(nc, 1.0e8), salinity(nc, 32.0);
  const double t_f = freezing_temperature(32.0);
  std::vector<double> sst(nc, t_f + 0.2), frazil(nc, 0.0);
  Scene e;
  e.add(0, 3e7, 1.5, 0.1);
  e.add(0, 2e7, 0.4, 0.05);
  e.add(1, 4e7, 1.0, 0.1);
  e.add(2, 1e7, 0.15, 0.0);
  e.add(2, 3e7, 2.0, 0.2);
  e.add(3, 5e7, 0.8, 0.1);
  e.add(3, 1e6, 0.5, 0.05);  // below a_min: removed at the first step with its ice and snow
  const double a_new = 5.0e6, v_new = a_new * opt.h_min_new;
  const double lf = p.latent_fusion, ls = p.latent_sublimation;
  const double cap = slab.rho_water * slab.cp_water * slab.mixed_layer_depth * 1.0e8;  // J K-1

  auto ice_mass = [&]() {
    double m = 0;
    for (std::size_t i = 0; i < e.a.size(); ++i) m += p.rho_ice * e.v[i] + p.rho_snow * e.vs[i];
    for (double fv : frazil) m += p.rho_ice * fv;
    return m;
  };
  auto energy = [&]() {
    double h = 0;
    for (double s : sst) h += cap * (s - t_f);
    return -lf * ice_mass() + h;
  };

  const double dt = 6 * 3600.0;
  const int steps = 2 * 365 * 4;
  double worst_mass = 0, worst_energy = 0;
  double frazil_total = 0, lateral_total = 0, removed_total = 0;
  int created = 0, removed = 0;
  double t = 0;
  for (int k = 0; k < steps; ++k, t += dt) {
    const double m0 = ice_mass(), e0 = energy();
    const SemtnerFletcherForcing q = semtner_fletcher_forcing(sf, t + 0.5 * dt);
    const std::size_t n = e.a.size();
    // Per-element forcing (sampled from the element's cell).
    std::vector<double> tw(n), sw(n), tau(n, 0.05);
    for (std::size_t i = 0; i < n; ++i) tw[i] = sst[e.cell[i]], sw[i] = salinity[e.cell[i]];
    const std::vector<double> swd{q.sw_down}, lwd{q.lw_down}, ta{250}, qa{0}, u{5}, rho{1.3},
        snow{q.snowfall}, rain{0}, sens{q.sensible}, latf{q.latent};
    ElementForcing f{swd, lwd, ta, qa, u, rho, snow, rain, tw, sw, tau, {}, sens, latf};
    ElementColumns cols{e.a, e.v, e.vs, e.ts, e.kind};
    std::vector<ColumnBudget> per;
    std::vector<char> remove;
    const ThermoTotals tot = thermo->step_columns(dt, cols, f, &per, remove);
    std::vector<double> ice_heat(nc, 0.0), ice_mass_cell(nc, 0.0);
    for (std::size_t i = 0; i < n; ++i) ice_heat[e.cell[i]] += per[i].heat_to_ocean;
    // Lateral melt, one fraction per cell, limited by the heat above freezing.
    for (std::size_t i = 0; i < n; ++i)
      ice_mass_cell[e.cell[i]] += p.rho_ice * e.v[i] + p.rho_snow * e.vs[i];
    std::vector<double> cell_frac(nc), frac(n);
    lateral_melt_fractions(lat, slab, sst, salinity, cell_area, ice_mass_cell, dt, cell_frac);
    for (std::size_t i = 0; i < n; ++i) frac[i] = cell_frac[e.cell[i]];
    std::vector<LateralMeltBooking> lper;
    std::vector<char> remove2;
    const LateralMeltBooking lm = thermo->apply_lateral_melt(cols, frac, &lper, remove2);
    for (std::size_t i = 0; i < n; ++i) ice_heat[e.cell[i]] += lper[i].heat_to_ocean;
    // Removal of flagged elements: their ice and snow go to the ocean.
    MassBudget mb;
    mb.add_columns(tot.sum);
    mb.add_lateral(lm);
    double removed_mass = 0;
    for (std::size_t i = 0; i < n; ++i) {
      remove[i] = remove[i] || remove2[i];
      if (!remove[i]) continue;
      const RemovalBooking r = book_removal(p, e.v[i], e.vs[i]);
      ice_heat[e.cell[i]] += r.heat_to_ocean;
      mb.add_removal(r);
      removed_mass += r.ice_mass + r.snow_mass;
      ++removed;
    }
    e.compact(remove);
    // Open water and the slab mixed layer (frazil when at freezing).
    std::vector<double> open(nc), q_open(nc);
    for (std::size_t c = 0; c < nc; ++c) open[c] = cell_area[c];
    for (std::size_t i = 0; i < e.a.size(); ++i) open[e.cell[i]] -= e.a[i];
    double heat_open_atm = 0;
    for (std::size_t c = 0; c < nc; ++c) {
      open[c] = std::max(open[c], 0.0);
      const double s4 = sst[c] * sst[c] * sst[c] * sst[c];
      q_open[c] = (1 - ow.albedo) * q.sw_down + ow.emissivity * (q.lw_down - ow.sigma * s4) +
                  q.sensible + q.latent;
    }
    SlabOceanCells cells{sst, frazil, cell_area, open, salinity, q_open, ice_heat, {}};
    const SlabOceanTotals st = slab_ocean_step(slab, cells, dt);
    heat_open_atm = st.heat_open_water;
    // New elements from frazil where one element's worth has accumulated and there is room.
    for (std::size_t c : cells_ready_for_new_element(frazil, v_new)) {
      if (open[c] < a_new) continue;
      take_frazil(slab, frazil[c], v_new);
      e.add(c, a_new, opt.h_min_new, 0.0);
      ++created;
    }
    // Budgets of this coupling step.
    const ColumnBudget& b = tot.sum;
    // (snow-ice moves mass from the snow to the ice: no net term)
    const double col = b.basal_growth + b.snowfall + b.condensation_snow - b.top_melt_ice -
                       b.top_melt_snow - b.basal_melt_ice - b.basal_melt_snow - b.sublimation_ice -
                       b.sublimation_snow;
    const double dm_terms = col - (lm.ice_mass + lm.snow_mass) - removed_mass + st.frazil_mass;
    const double m1 = ice_mass();
    worst_mass = std::max(worst_mass, std::abs((m1 - m0) - dm_terms) / m0);
    // The same closure through the SIMIP-named budget and its loud check.
    mb.add_frazil(st);
    ASSERT_NEAR(mb.net_ice() + mb.net_snow(), dm_terms, 1e-12 * (m0 + mb.magnitude()));
    check_mass_closure(mb, m0, m1, 1e-12, "T3 scene");
    const double de_terms =
        b.heat_atm + b.sw_penetrating - lf * (b.snowfall + b.condensation_snow) +
        lf * (b.sublimation_ice + b.sublimation_snow) - (ls - lf) * b.vapour_from_ocean +
        heat_open_atm + st.heat_deep + st.heat_relaxation;
    const double e1 = energy();
    // scale: the magnitudes of the two stores (E itself can nearly cancel in summer)
    double escale = lf * m0;
    for (double x : sst) escale += std::abs(cap * (x - t_f));
    worst_energy = std::max(worst_energy, std::abs((e1 - e0) - de_terms) / escale);
    frazil_total += st.frazil_mass;
    lateral_total += lm.ice_mass;
    removed_total += removed_mass;
    ASSERT_LE(worst_mass, 1e-12) << "step " << k << " dm " << (m1 - m0) << " col " << col << " lat "
                                 << lm.ice_mass + lm.snow_mass << " removed " << removed_mass
                                 << " frazil " << st.frazil_mass << " n " << n << " now "
                                 << e.a.size() << " vapour " << b.vapour_from_ocean;
    ASSERT_LE(worst_energy, 1e-12) << "step " << k;
  }
  RecordProperty("worst_mass_rel", std::to_string(worst_mass));
  RecordProperty("worst_energy_rel", std::to_string(worst_energy));
  std::printf(
      "T3 scene: worst mass %.3g, worst energy %.3g, created %d, removed %d, frazil %.3g kg,"
      " lateral %.3g kg, removed %.3g kg, elements at end %zu\n",
      worst_mass, worst_energy, created, removed, frazil_total, lateral_total, removed_total,
      e.a.size());
  EXPECT_GT(created, 0);
  EXPECT_GT(removed, 0);
  EXPECT_GT(lateral_total, 0.0);
  EXPECT_GT(removed_total, 0.0);  // some removed elements still held ice
  EXPECT_GT(frazil_total, 0.0);
}
