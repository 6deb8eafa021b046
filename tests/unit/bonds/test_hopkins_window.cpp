// The two-pass forces of a hopkins window (HopkinsContact::add_forces_owned / add_forces_ghost,
// the protocol of model.cpp's decomposed sub-step) against the serial add_forces, bit for bit.
// A bonded plate pushed by wind against its fixed row cracks (partial and full breaks, broken
// bonds turning into unbonded contacts that ridge), or is crushed; a doubly periodic sheet
// cracks under a shearing wind, with bonds and contacts across the periodic edges. Four "ranks" own
// contiguous blocks of the elements; each has a local copy (localize) of every element, the owned
// pass runs before the ghosts' new values arrive, the halo copies the ghosts' fields (positions,
// velocities and the deferred ridged footprints) from their owners, then after_halo and the ghost
// pass. After every sub-step each rank's owned elements equal the serial run's (forces, torques,
// positions, velocities, footprints); at the end the packed windows give the serial contact model
// back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "bonds/hopkins_contact.hpp"
#include "bonds/lattice.hpp"
#include "neighbors/neighbor_list.hpp"
#include "wind_plate.hpp"

using namespace floes;

namespace {

template <class T, class A, class B>
bool same_bits(const std::vector<T, A>& a, const std::vector<T, B>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

struct Rank {
  ElementStore e;
  PairList pairs;
  std::vector<std::uint32_t> element_full, pair_full;
  std::vector<std::uint8_t> owned;
  std::vector<std::int64_t> local_of;
  std::unique_ptr<ContactModel> c;
  std::vector<AlignedVector<double>*> halo;
  LocalView view() const { return {&element_full, &pair_full, &owned, &local_of}; }
};

struct Scene {
  ElementStore e;
  Domain domain;
  PairList pairs;
  std::vector<double> fwx, fwy;
};

// DEMSI's hexagonal plate (wind_plate.hpp) with its bonds and the bonded pairs as the list
Scene plate_scene(HopkinsContact& c, double tau) {
  test::Plate plate = test::make_plate(12, tau);
  Scene s{std::move(plate.e), plate.domain, bonded_pairs(plate.edges), std::move(plate.fwx),
          std::move(plate.fwy)};
  c.bonds().create_from_edges(s.e, s.domain, plate.edges);
  c.on_rebuild(s.e, s.pairs);
  return s;
}

// A doubly periodic hexagonal sheet (16 x 16 discs, spacing 500 m) sheared and squeezed by a
// wind that varies across the period; the pair list has image shifts across both edges.
Scene periodic_scene(HopkinsContact& c, double tau) {
  Scene s;
  HexLatticeSpec spec;
  spec.nx = 16;
  spec.ny = 16;
  spec.spacing = 500.0;
  spec.periodic_x = spec.periodic_y = true;
  s.e.set_mass_params(MassParams{900.0, 330.0, 0.05});
  HexLattice lat = make_hex_lattice(s.e, spec);
  s.domain = lat.domain;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& v : s.e.ice_volume) v *= 0.8 + 0.4 * u(rng);
  s.e.update_mass();
  const double lx = s.domain.length_x(), ly = s.domain.length_y();
  for (std::size_t k = 0; k < s.e.size(); ++k) {
    const double a = s.e.ice_area[k];
    s.fwx.push_back(tau * a * std::sin(2 * M_PI * s.e.y[k] / ly));
    s.fwy.push_back(tau * a * std::sin(2 * M_PI * s.e.y[k] / ly + 0.5) *
                    (1.0 + 0.3 * std::cos(2 * M_PI * s.e.x[k] / lx)));
  }
  NeighborList nl({0.1 * spec.spacing, false});  // no reorder: the edges' indices stay
  nl.build(s.e, s.domain);
  s.pairs = nl.pairs();
  EXPECT_TRUE(s.pairs.has_shifts());
  EXPECT_LT(s.pairs.shifted_begin, s.pairs.size());
  c.bonds().create_from_edges(s.e, s.domain, lat.edges);
  c.on_rebuild(s.e, s.pairs);
  return s;
}

void kick(ElementStore& e, const Scene& s, std::size_t lo, std::size_t hi, double h) {
  for (std::size_t k = lo; k < hi; ++k) {
    if (e.is_fixed(k)) continue;
    e.vx[k] += h * (e.fx[k] + s.fwx[k]) / e.mass[k];
    e.vy[k] += h * (e.fy[k] + s.fwy[k]) / e.mass[k];
    e.omega[k] += h * e.torque[k] / e.inertia[k];
  }
}

void drift(ElementStore& e, std::size_t lo, std::size_t hi, double dt) {
  for (std::size_t k = lo; k < hi; ++k) {
    e.x[k] += dt * e.vx[k];
    e.y[k] += dt * e.vy[k];
    e.theta[k] += dt * e.omega[k];
  }
}

void check(double sigma_t0, double sigma_c0, double tau, bool periodic) {
  HopkinsParams p;
  p.sigma_t0 = sigma_t0;
  p.sigma_c0 = sigma_c0;
  HopkinsContact full(p);
  Scene s = periodic ? periodic_scene(full, tau) : plate_scene(full, tau);
  const double dt = 0.2;
  const std::size_t ne = s.e.size();
  ElementStore& e = s.e;
  e.clear_forces();
  full.add_forces(e, s.pairs, s.domain, dt);
  HopkinsContact at_open(p);  // the full model as the window opens
  at_open.restore(full.state());

  const int nr = 4;
  std::vector<std::size_t> off(nr + 1);
  for (int r = 0; r <= nr; ++r) off[r] = ne * r / nr;
  std::vector<Rank> ranks(nr);
  for (int r = 0; r < nr; ++r) {
    Rank& w = ranks[r];
    w.e = e;  // every element local; those of other blocks are ghosts
    w.owned.assign(ne, 0);
    for (std::size_t k = off[r]; k < off[r + 1]; ++k) w.owned[k] = 1;
    for (std::size_t k = 0; k < ne; ++k) {
      w.element_full.push_back(static_cast<std::uint32_t>(k));
      w.local_of.push_back(static_cast<std::int64_t>(k));
    }
    const PairList& fp = s.pairs;
    for (std::size_t k = 0; k < fp.size(); ++k) {
      if (k == fp.shifted_begin) w.pairs.shifted_begin = w.pairs.size();
      if (!w.owned[fp.i[k]] && !w.owned[fp.j[k]]) continue;
      w.pairs.i.push_back(fp.i[k]);
      w.pairs.j.push_back(fp.j[k]);
      if (fp.has_shifts()) {
        w.pairs.shift_x.push_back(fp.shift_x[k]);
        w.pairs.shift_y.push_back(fp.shift_y[k]);
      }
      w.pair_full.push_back(static_cast<std::uint32_t>(k));
    }
    if (fp.shifted_begin >= fp.size()) w.pairs.shifted_begin = w.pairs.size();
    w.c = full.localize(e, s.pairs, w.e, w.pairs, w.view(), nullptr);
    ASSERT_TRUE(w.c->splits_forces());
    ASSERT_FALSE(w.c->needs_force_split());
    w.halo = {&w.e.x, &w.e.y, &w.e.theta, &w.e.vx, &w.e.vy, &w.e.omega};
    for (AlignedVector<double>* f : w.c->deferred_halo_fields(w.e)) w.halo.push_back(f);
  }
  auto owner = [&](std::size_t k) {
    int r = 0;
    while (k >= off[r + 1]) ++r;
    return r;
  };
  auto halo = [&]() {  // every ghost's halo fields from its owner
    for (int r = 0; r < nr; ++r)
      for (std::size_t k = 0; k < ne; ++k) {
        if (ranks[r].owned[k]) continue;
        const Rank& from = ranks[owner(k)];
        for (std::size_t f = 0; f < ranks[r].halo.size(); ++f)
          (*ranks[r].halo[f])[k] = (*from.halo[f])[k];
      }
  };
  const ForceSplit none;
  const int steps = 300;
  for (int it = 0; it < steps; ++it) {
    // serial
    kick(e, s, 0, ne, 0.5 * dt);
    drift(e, 0, ne, dt);
    e.clear_forces();
    full.add_forces(e, s.pairs, s.domain, dt);
    kick(e, s, 0, ne, 0.5 * dt);  // the Model's order: forces, half kick, plastic pass
    full.after_substep(e, s.pairs, s.domain, dt);
    // decomposed: the owned pass before the halo, the ghost pass after it
    for (int r = 0; r < nr; ++r) {
      Rank& w = ranks[r];
      kick(w.e, s, off[r], off[r + 1], 0.5 * dt);
      drift(w.e, off[r], off[r + 1], dt);
      w.e.clear_forces();
      w.c->add_forces_owned(w.e, w.pairs, none, s.domain, dt);
    }
    halo();
    for (int r = 0; r < nr; ++r) {
      Rank& w = ranks[r];
      w.c->after_halo(w.e, w.pairs);
      w.c->add_forces_ghost(w.e, w.pairs, none, s.domain, dt);
      kick(w.e, s, off[r], off[r + 1], 0.5 * dt);
      w.c->after_substep(w.e, w.pairs, s.domain, dt);
    }
    for (int r = 0; r < nr; ++r) {
      const ElementStore& l = ranks[r].e;
      for (std::size_t k = off[r]; k < off[r + 1]; ++k) {
        bool same = true;
        for (auto m : {&ElementStore::fx, &ElementStore::fy, &ElementStore::torque,
                       &ElementStore::x, &ElementStore::y, &ElementStore::vx, &ElementStore::vy,
                       &ElementStore::omega, &ElementStore::theta, &ElementStore::radius,
                       &ElementStore::ice_area, &ElementStore::mass})
          same = same && std::memcmp(&(l.*m)[k], &(e.*m)[k], sizeof(double)) == 0;
        ASSERT_TRUE(same) << "rank " << r << " element " << k << " differs after sub-step " << it;
      }
    }
  }
  // the scene cracked and ridged, across the blocks' borders too
  const BondTable& t = full.bonds();
  std::size_t broken = 0, broken_across = 0;
  for (std::size_t b = 0; b < t.size(); ++b) {
    if (t.intact[b]) continue;
    ++broken;
    broken_across += owner(t.i[b]) != owner(t.j[b]);
  }
  EXPECT_GT(t.counts().partial, 20u);
  EXPECT_GT(broken, 20u);
  EXPECT_GT(broken_across, 3u);
  EXPECT_GT(full.ridged_area(), 0.0);
  // the windows close (the halo of the last ridged footprints, after_halo), packed and
  // unpacked they give the serial model
  halo();
  for (Rank& w : ranks) w.c->after_halo(w.e, w.pairs);
  std::vector<std::vector<char>> packs(nr);
  std::vector<std::span<const char>> spans;
  for (int r = 0; r < nr; ++r) {
    ranks[r].c->pack_window(ranks[r].e, ranks[r].pairs, ranks[r].view(), packs[r]);
    spans.emplace_back(packs[r].data(), packs[r].size());
  }
  at_open.unpack_window(e, s.pairs, spans);
  const HopkinsContact::State a = full.state(), b = at_open.state();
  EXPECT_TRUE(same_bits(a.bonds.chi1, b.bonds.chi1));
  EXPECT_TRUE(same_bits(a.bonds.chi2, b.bonds.chi2));
  EXPECT_TRUE(same_bits(a.bonds.intact, b.bonds.intact));
  EXPECT_TRUE(same_bits(a.free_pairs, b.free_pairs));
  ASSERT_EQ(a.hist.size(), b.hist.size());
  EXPECT_EQ(std::memcmp(a.hist.data(), b.hist.data(), a.hist.size() * sizeof(a.hist[0])), 0);
  ASSERT_EQ(full.bonds().events().size(), at_open.bonds().events().size());
  for (std::size_t q = 0; q < full.bonds().events().size(); ++q) {
    EXPECT_EQ(full.bonds().events()[q].time, at_open.bonds().events()[q].time);
    EXPECT_EQ(full.bonds().events()[q].id_i, at_open.bonds().events()[q].id_i);
    EXPECT_EQ(full.bonds().events()[q].id_j, at_open.bonds().events()[q].id_j);
  }
  // the counts too: each partial failure once (by the rank canonical for its bond), though the
  // log holds only the full failures (one entry per bond that broke)
  const BondBreakCounts& ca = full.bonds().counts();
  const BondBreakCounts& cb = at_open.bonds().counts();
  EXPECT_EQ(ca.partial, cb.partial);
  EXPECT_EQ(ca.full_tension, cb.full_tension);
  EXPECT_EQ(ca.full_compression, cb.full_compression);
  EXPECT_EQ(ca.full_shear, cb.full_shear);
  EXPECT_EQ(full.bonds().events().size(), static_cast<std::size_t>(broken));
  EXPECT_EQ(at_open.bonds().events().size(), ca.full());
  EXPECT_EQ(full.ridged_area(), at_open.ridged_area());
}

// wind against the fixed row: tensile cracks, the broken bonds' contacts ridge
TEST(HopkinsWindow, CrackingPlateGivesTheSerialBits) {
  check(1e5, 4e5, 40.0, false);
}
// crushed: many bonds on both sides of a block border break in one sub-step and touch, so
// the ghost pass must put the new contacts back into bond order (a border element's sums in
// the order of the serial run)
TEST(HopkinsWindow, CrushedPlateGivesTheSerialBits) {
  check(1e5, 3e4, 1000.0, false);
}
// across the periodic edges: bonds by the nearest image, contacts by the pair list's shifts
TEST(HopkinsWindow, PeriodicShearedSheetGivesTheSerialBits) {
  check(1e5, 4e5, 100.0, true);
}

// The ridging pass applies the plastic-overlap growth its contact pass found; a model that has
// not run the contact pass on the current state (here: restored in between) computes every
// pair itself. Both give the same bits, sub-step after sub-step, on a plate that ridges.
TEST(HopkinsWindow, RidgingFromTheContactPassGivesTheSameBits) {
  HopkinsParams p;
  p.sigma_t0 = 1e5;
  p.sigma_c0 = 3e4;
  HopkinsContact a(p), b(p);
  Scene s = plate_scene(a, 1000.0);
  b.restore(a.state());
  ElementStore ea = s.e, eb = s.e;
  const double dt = 0.2;
  const std::size_t ne = ea.size();
  ea.clear_forces();
  a.add_forces(ea, s.pairs, s.domain, dt);
  eb.clear_forces();
  b.add_forces(eb, s.pairs, s.domain, dt);
  for (int it = 0; it < 200; ++it) {
    for (auto [e, c] : {std::pair{&ea, &a}, std::pair{&eb, &b}}) {
      kick(*e, s, 0, ne, 0.5 * dt);
      drift(*e, 0, ne, dt);
      e->clear_forces();
      c->add_forces(*e, s.pairs, s.domain, dt);
      kick(*e, s, 0, ne, 0.5 * dt);
      if (c == &b) b.restore(b.state());  // forgets what its contact pass found
      c->after_substep(*e, s.pairs, s.domain, dt);
    }
    ASSERT_TRUE(same_bits(ea.radius, eb.radius)) << "sub-step " << it;
    ASSERT_TRUE(same_bits(ea.ice_area, eb.ice_area)) << "sub-step " << it;
    ASSERT_TRUE(same_bits(ea.vx, eb.vx)) << "sub-step " << it;
    const HopkinsContact::State sa = a.state(), sb = b.state();
    ASSERT_EQ(std::memcmp(sa.hist.data(), sb.hist.data(), sa.hist.size() * sizeof(sa.hist[0])), 0)
        << "sub-step " << it;
  }
  EXPECT_GT(a.ridged_area(), 0.0);
  EXPECT_EQ(a.ridged_area(), b.ridged_area());
}

}  // namespace
