// Under mpirun: a Model on all ranks (Comm::world()) and a serial Model (Comm()) advanced side
// by side from the same scene hold the same whole state after every coupling step — element
// store, pair list, tangential springs and plastic overlaps by pair, bonds with their state,
// thermodynamics, clock (Model::save_state, compared value by value, bit for bit) — and the
// same grid fields (exports and history fields, which the ranks remap together, each adding
// its own elements), while elements change owner at the neighbor rebuilds. Also the intact bond
// count of every element id, and the sum of the tangential springs, printed per step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>

#include "bonds/hopkins_contact.hpp"
#include "core/config.hpp"
#include "driver/run_loop.hpp"
#include "model/coupling_fields.hpp"
#include "model/model.hpp"
#include "neighbors/neighbor_list.hpp"
#include "parallel/comm.hpp"
#include "parallel/decomposition.hpp"
#include "remap/simip_fields.hpp"

using namespace floes;

namespace {

// First differing entry of two bundles, or "" when identical bit for bit.
std::string first_difference(const StateBundle& a, const StateBundle& b) {
  if (a.reals.size() != b.reals.size() || a.integers.size() != b.integers.size())
    return "entry count";
  for (const auto& [name, va] : a.reals) {
    const auto it = b.reals.find(name);
    if (it == b.reals.end()) return "missing " + name;
    const auto& vb = it->second;
    if (va.size() != vb.size()) return name + " length";
    if (!va.empty() && std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)) != 0) {
      for (std::size_t k = 0; k < va.size(); ++k) {
        if (std::memcmp(&va[k], &vb[k], sizeof(double)) != 0) {
          return name + "[" + std::to_string(k) + "]: " + std::to_string(va[k]) + " vs " +
                 std::to_string(vb[k]);
        }
      }
    }
  }
  for (const auto& [name, va] : a.integers) {
    const auto it = b.integers.find(name);
    if (it == b.integers.end()) return "missing " + name;
    if (va != it->second) return name;
  }
  if (a.texts != b.texts) return "texts";
  return "";
}

// First differing value of two grid fields ("" when identical bit for bit, NaN included).
std::string grid_difference(const std::string& name, const std::vector<double>& a,
                            const std::vector<double>& b) {
  if (a.size() != b.size()) return name + " length";
  for (std::size_t c = 0; c < a.size(); ++c)
    if (std::memcmp(&a[c], &b[c], sizeof(double)) != 0)
      return name + "[" + std::to_string(c) + "]: " + std::to_string(a[c]) + " vs " +
             std::to_string(b[c]);
  return "";
}

// The grid side: every export field and every history field, remapped by the ranks together
// (each rank adds its own elements) against the serial remap.
std::string grid_fields_difference(const Model& par, const Model& ser, double dt) {
  for (const CouplingFieldInfo& f : export_field_info()) {
    const std::string d =
        grid_difference(f.name, par.export_field(f.name), ser.export_field(f.name));
    if (!d.empty()) return "export " + d;
  }
  const GriddedFields ga = compute_simip_fields(par.grid(), par.elements(), par.remap_weights(),
                                                par.time(), dt, nullptr);
  const GriddedFields gb = compute_simip_fields(ser.grid(), ser.elements(), ser.remap_weights(),
                                                ser.time(), dt, nullptr);
  if (ga.fields.size() != gb.fields.size()) return "history field count";
  for (const auto& [name, va] : ga.fields) {
    const std::string d = grid_difference(name, va, gb.fields.at(name));
    if (!d.empty()) return "history " + d;
  }
  for (const auto& [name, v] : ga.scalars)
    if (std::memcmp(&v, &gb.scalars.at(name), sizeof v) != 0) return "history scalar " + name;
  return "";
}

std::map<std::int64_t, int> intact_bonds_by_id(const Model& m) {
  std::map<std::int64_t, int> count;
  if (!m.hopkins()) return count;
  const BondTable& t = m.hopkins()->bonds();
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!t.intact[k]) continue;
    ++count[t.id_i[k]];
    ++count[t.id_j[k]];
  }
  return count;
}

// The balance checks recorded (Model::set_record_balance_checks, `floes run
// --trace-balance`): one every kBalanceCheck sub-steps of a window, a rebalance wherever the
// window closed and reopened, the lead as the rule defines it from the busy times, and the
// same record on every rank (the decision is collective).
void check_balance_records(const Model& par, bool always) {
  const std::vector<BalanceCheck>& checks = par.balance_checks();
  std::int64_t rebalanced = 0;
  std::vector<double> flat;
  for (const BalanceCheck& c : checks) {
    EXPECT_EQ(c.substep % kBalanceCheck, 0);
    EXPECT_GT(c.span, 0);
    EXPECT_LE(c.span, c.substep);
    EXPECT_EQ(c.span % kBalanceCheck, 0);
    ASSERT_EQ(c.busy.size(), static_cast<std::size_t>(par.comm().size()));
    double mx = c.busy[0], sum = 0;
    for (const double b : c.busy) mx = std::max(mx, b), sum += b;
    const double mean = sum / static_cast<double>(c.busy.size());
    EXPECT_EQ(c.verdict.lead, mx / mean - 1.0);
    EXPECT_EQ(c.busy[c.verdict.slowest], mx);
    EXPECT_EQ(c.rebalanced, always || c.verdict.rebalance);
    rebalanced += c.rebalanced;
    flat.insert(flat.end(), c.busy.begin(), c.busy.end());
    flat.insert(flat.end(), {static_cast<double>(c.substep), c.reopen, c.verdict.loss,
                             static_cast<double>(c.rebalanced)});
  }
  EXPECT_EQ(rebalanced, par.stats().rebalances);
  const std::vector<double> all = par.comm().allgatherv(flat);
  ASSERT_EQ(all.size(), flat.size() * static_cast<std::size_t>(par.comm().size()));
  for (std::size_t k = 0; k < all.size(); ++k)
    ASSERT_EQ(std::memcmp(&all[k], &flat[k % flat.size()], sizeof(double)), 0) << "entry " << k;
}

void side_by_side(const std::string& scene, const std::vector<std::string>& sets, int steps,
                  std::int64_t min_owner_changes, std::int64_t min_rebalances = 0,
                  std::int64_t min_plans_kept = 0) {
  const Schema schema = build_schema();
  Config cfg = Config::from_file(schema, scene);
  for (const auto& s : sets) cfg.set_override(s);
  const Comm world = Comm::world();
  Model par(cfg, world), ser(cfg, Comm());
  par.set_rebalance_at_every_check(min_rebalances > 0);
  par.set_record_balance_checks(true);  // a record only: the state must not change by it
  const double dt = cfg.get_double("run.coupling_interval");
  std::size_t bonds_checked = 0;
  for (int step = 0; step < steps; ++step) {
    par.advance(dt);
    ser.advance(dt);
    StateBundle a, b;
    par.save_state(a);
    ser.save_state(b);
    ASSERT_EQ(first_difference(a, b), "") << scene << " after step " << step + 1;
    ASSERT_EQ(grid_fields_difference(par, ser, dt), "") << scene << " after step " << step + 1;
    const auto ca = intact_bonds_by_id(par), cb = intact_bonds_by_id(ser);
    ASSERT_EQ(ca, cb) << "intact bonds per id, step " << step + 1;
    bonds_checked += ca.size();
  }
  if (world.root()) {
    std::printf(
        "%s: %d steps, %lld rebuilds, %lld owner changes, %lld rebalances, %lld windows (%lld "
        "planned), %zu element bond counts compared, %zu elements\n",
        scene.c_str(), steps, static_cast<long long>(par.stats().neighbor_builds),
        static_cast<long long>(par.stats().owner_changes),
        static_cast<long long>(par.stats().rebalances),
        static_cast<long long>(par.stats().window_opens),
        static_cast<long long>(par.stats().window_plans), bonds_checked, par.elements().size());
  }
  if (world.parallel()) {
    EXPECT_GE(par.stats().owner_changes, min_owner_changes);
    EXPECT_GE(par.stats().rebalances, min_rebalances);
    EXPECT_GE(par.stats().window_opens - par.stats().window_plans, min_plans_kept);
    check_balance_records(par, min_rebalances > 0);
  }
}

}  // namespace

TEST(StateMpi, BondedHopkinsEveryStep) {
  // Bonds breaking, ridging, drag and Coriolis: the default scene coarsened and shortened.
  side_by_side(
      FLOES_SOURCE_DIR "/configs/default.yaml",
      {"packing.radius=20 km", "run.coupling_interval=10 min", "dynamics.skin_fraction=0.02"}, 18,
      40);
}

TEST(StateMpi, MigrationEveryTwoMinutes) {
  // Decomposed dynamics: the window closes every coupling step (2 min here) and at every
  // neighbor rebuild (a tiny skin: a rebuild every few sub-steps), so elements change rank
  // many times; the whole state, every spring, plastic overlap and bond span, is compared with
  // the serial model after each coupling step, for 3 hours. Blocks by the cost model: with the
  // measured balance (timings) the owner changes varied from run to run (39-52 on 2 ranks,
  // under the bound below in one CI run); by the model they are 50 on 2 ranks and 115 on 4
  // every time. The other cases keep the measured balance.
  side_by_side(FLOES_SOURCE_DIR "/configs/default.yaml",
               {"packing.radius=20 km", "run.coupling_interval=2 min",
                "dynamics.skin_fraction=0.005", "parallel.balance=model"},
               90, 40);
}

TEST(StateMpi, RebalanceMidStep) {
  // The window closed and reopened every 50 sub-steps inside the coupling steps (measured
  // balance, forced here whatever it pays): blocks move without a neighbor rebuild, with
  // bonds breaking and ridging; the state is compared after every coupling step.
  side_by_side(FLOES_SOURCE_DIR "/configs/default.yaml",
               {"packing.radius=20 km", "run.coupling_interval=30 min", "dynamics.max_substep=5 s",
                "dynamics.skin_fraction=0.02"},
               6, 40, 30);
}

TEST(StateMpi, WindowPlanKeptAcrossCouplingSteps) {
  // A skin wide enough for the list to outlast several coupling steps: the window reopening
  // at the next step keeps the last one's blocks, ghosts, halo lists and local pairs
  // (model.cpp open_window) while bonds break and ice ridges; the state is compared after
  // every coupling step, and windows opened with a kept plan are counted (the cost model's
  // blocks: measured timings on oversubscribed ranks move the blocks past the 1 % slack).
  // Bonded: 12 steps, 1 rebuild, 13 windows of which 8 (2 ranks) or 9 (4 ranks) planned, as
  // bonds broke. Then the hooke sheet (springs carried by the full model between windows): 1
  // of 13 planned.
  side_by_side(FLOES_SOURCE_DIR "/configs/default.yaml",
               {"packing.radius=20 km", "run.coupling_interval=5 min", "dynamics.skin_fraction=0.5",
                "parallel.balance=model"},
               12, 0, 0, 3);
  side_by_side(FLOES_SOURCE_DIR "/configs/default.yaml",
               {"packing.radius=20 km", "run.coupling_interval=5 min", "dynamics.skin_fraction=0.5",
                "parallel.balance=model", "contact.model=hooke", "dynamics.ocean_drag=false",
                "contact.hooke.kn=1e7", "dynamics.max_substep=0.5"},
               12, 0, 0, 10);
}

TEST(StateMpi, ReplicatedDynamics) {
  // parallel.dynamics = replicated: every rank does every pair, the drag kicks in blocks.
  side_by_side(FLOES_SOURCE_DIR "/configs/default.yaml",
               {"packing.radius=20 km", "run.coupling_interval=10 min",
                "dynamics.skin_fraction=0.02", "parallel.dynamics=replicated"},
               6, 40);
}

TEST(StateMpi, ThermodynamicsCreationRemovalEveryStep) {
  side_by_side(FLOES_SOURCE_DIR "/tests/regression/mpi/thermo_scene.yaml", {}, 16, 50);
}

// The pair search shared by the ranks (PairSearchSplit, each rank its block of the elements)
// gives every rank the list and the reorder of a serial build: random discs of mixed radii and
// some coast elements, periodic or not, from a few elements (fewer than the ranks: empty
// blocks) to thousands.
TEST(NeighborSplit, SharedSearchGivesTheSerialList) {
  const Comm& world = Comm::world();
  for (const bool periodic : {false, true})
    for (const std::size_t n :
         {std::size_t{0}, std::size_t{3}, std::size_t{401}, std::size_t{5000}}) {
      SCOPED_TRACE(::testing::Message() << "periodic " << periodic << ", " << n << " elements");
      const Domain d{0.0, 15e3, 0.0, 12e3, periodic, periodic};  // 15 km x 12 km
      ElementStore serial;
      std::uint64_t seed = 12345;  // the same discs on every rank
      auto uniform = [&seed]() {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(seed >> 11) * 0x1.0p-53;
      };
      for (std::size_t k = 0; k < n; ++k) {
        ElementInit in;
        in.x = 15e3 * uniform();
        in.y = 12e3 * uniform();
        in.radius = 200.0 + 300.0 * uniform();
        in.ice_area = M_PI * in.radius * in.radius;
        in.ice_volume = in.ice_area;
        in.kind = uniform() < 0.1 ? ElementKind::Fixed : ElementKind::Mobile;
        serial.add(in);
      }
      ElementStore shared = serial;
      NeighborList a(NeighborParams{100.0, true}), b(NeighborParams{100.0, true});
      const std::vector<std::size_t> pa = a.build(serial, d);
      PairSearchSplit split;
      const std::vector<std::size_t> block = block_offsets(n, world.size());
      split.begin = block[world.rank()];
      split.end = block[world.rank() + 1];
      split.concat = [&world](const std::vector<char>& mine, AlignedVector<char>& all,
                              std::vector<std::size_t>& counts) {
        world.allgatherv_into(mine.data(), mine.size(), all, counts);
      };
      const std::vector<std::size_t> pb = b.build(shared, d, &split);
      EXPECT_EQ(pa, pb);
      const PairList &la = a.pairs(), &lb = b.pairs();
      EXPECT_EQ(la.i, lb.i);
      EXPECT_EQ(la.j, lb.j);
      EXPECT_EQ(la.shifted_begin, lb.shifted_begin);
      ASSERT_EQ(la.shift_x.size(), lb.shift_x.size());
      if (!la.shift_x.empty()) {
        EXPECT_EQ(std::memcmp(la.shift_x.data(), lb.shift_x.data(), la.shift_x.size() * 8), 0);
        EXPECT_EQ(std::memcmp(la.shift_y.data(), lb.shift_y.data(), la.shift_y.size() * 8), 0);
      }
      if (n >= 401) {
        EXPECT_GT(la.size(), n);  // the scene has pairs to find
      }
    }
}

int main(int argc, char** argv) {
  MpiSession mpi(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (!Comm::world().root()) {
    ::testing::TestEventListeners& l = ::testing::UnitTest::GetInstance()->listeners();
    delete l.Release(l.default_result_printer());
  }
  return RUN_ALL_TESTS();
}
