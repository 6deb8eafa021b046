// floes_bench_hopkins: cost of the hopkins contact model on a bonded hexagonal plate
// (bond loop + unbonded-contact loop + ridging pass + a plain velocity-Verlet update).
//   floes_bench_hopkins [--n 100] [--steps 2000]
// Prints element-steps per second of the force passes alone and with the integrator.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <ctime>

#include "bonds/hopkins_contact.hpp"
#include "bonds/lattice.hpp"

int main(int argc, char** argv) {
  using namespace floes;
  CLI::App app{"hopkins contact benchmark on a bonded hexagonal plate"};
  std::size_t n = 100;
  long steps = 2000;
  app.add_option("--n", n, "plate of n x n elements");
  app.add_option("--steps", steps, "sub-steps to time");
  bool no_damping = false, no_failure = false;
  app.add_flag("--no-damping", no_damping, "zeta_b = 0");
  app.add_flag("--no-failure", no_failure, "bonds never fail");
  CLI11_PARSE(app, argc, argv);
  ElementStore e;
  HexLatticeSpec s;
  s.nx = s.ny = n;
  s.spacing = 1000.0;
  s.thickness = 1.0;
  HexLattice lat = make_hex_lattice(e, s);
  HopkinsParams p;
  if (no_damping) p.zeta_b = 0;
  if (no_failure) p.failure = false;
  HopkinsContact c(p);
  c.bonds().create_from_edges(e, lat.domain, lat.edges);
  // pair list: nearest neighbours (all bonded) as the neighbor search would list them
  PairList pairs;
  for (const auto& b : lat.edges) {
    pairs.i.push_back(static_cast<std::uint32_t>(b.i));
    pairs.j.push_back(static_cast<std::uint32_t>(b.j));
  }
  pairs.shifted_begin = pairs.size();
  c.on_rebuild(e, pairs);
  double mmin = 1e300;
  for (double m : e.mass) mmin = std::min(mmin, m);
  const double dt = 0.1 * std::sqrt(mmin / c.max_stiffness(e));
  for (std::size_t k = 0; k < e.size(); ++k) e.vx[k] = 1e-3 * (k % 7);  // some strain
  using clock = std::chrono::steady_clock;
  double t_force = 0;
  const auto t0 = clock::now();
  const std::clock_t c0 = std::clock();
  for (long it = 0; it < steps; ++it) {
    for (std::size_t k = 0; k < e.size(); ++k) {
      e.vx[k] += 0.5 * dt * e.fx[k] / e.mass[k];
      e.vy[k] += 0.5 * dt * e.fy[k] / e.mass[k];
      e.omega[k] += 0.5 * dt * e.torque[k] / e.inertia[k];
      e.x[k] += dt * e.vx[k];
      e.y[k] += dt * e.vy[k];
      e.theta[k] += dt * e.omega[k];
    }
    const auto a = clock::now();
    e.clear_forces();
    c.add_forces(e, pairs, lat.domain, dt);
    c.after_substep(e, pairs, lat.domain, dt);
    t_force += std::chrono::duration<double>(clock::now() - a).count();
    for (std::size_t k = 0; k < e.size(); ++k) {
      e.vx[k] += 0.5 * dt * e.fx[k] / e.mass[k];
      e.vy[k] += 0.5 * dt * e.fy[k] / e.mass[k];
      e.omega[k] += 0.5 * dt * e.torque[k] / e.inertia[k];
    }
  }
  const double total = std::chrono::duration<double>(clock::now() - t0).count();
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  const double es = static_cast<double>(e.size()) * steps;
  std::printf("elements %zu, bonds %zu (intact %zu), pairs %zu, steps %ld\n", e.size(),
              c.bonds().size(), c.bonds().count_intact(), pairs.size(), steps);
  std::printf("force passes: %.3f s, %.2f M element-steps/s\n", t_force, es / t_force / 1e6);
  std::printf(
      "with integrator: %.3f s, %.2f M element-steps/s (wall); CPU time %.3f s, %.2f M "
      "element-steps/s\n",
      total, es / total / 1e6, cpu, es / cpu / 1e6);
  return 0;
}
