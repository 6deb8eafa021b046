// Cost switches (issue 8, "skip what a scene doesn't need"): switching a process off must
// remove its cost. Runs variants of one scene side by side (round-robin, median of
// --repeat runs each) and prints a markdown table of wall time per run, per element-step
// and relative to "all on".
//
// Scene: 2500 discs (r = 1 km, 1.5 m ice) in a periodic box under a uniform 10 m/s wind,
// 1 hour in one coupling step. The sub-step is fixed at the hooke stable step of the dense
// pack (dynamics.max_substep, so every variant does the same number of sub-steps):
//   dense   hexagonal lattice, every element touching six neighbours (100 x 86.6 km box)
//   sparse  the same elements on a square lattice 4 km apart (200 km box): no neighbours
//           within contact range, free drift
// Variants: all on (hooke + zero_layer thermodynamics + ocean drag + Coriolis), and each
// switched off in turn; the sparse scene with hooke on and off.
//
// Usage: cost_switches [--repeat 5]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "model/model.hpp"

using namespace floes;

namespace {

Config make_config(const std::string& yaml) {
  return Config::from_yaml(Model::schema(), yaml, "cost_switches.yaml");
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Variant {
  Variant(std::string n, std::string y, int steps = 1) : name(n), yaml(y), coupling_steps(steps) {}
  std::string name, yaml;
  int coupling_steps = 1;  // 1-hour coupling steps per run
  std::vector<double> wall;
  double element_steps = 0;
  long substeps = 0;
  std::size_t elements = 0;
};

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--repeat") repeat = std::max(1, std::atoi(argv[i + 1]));
  }
  const double r = 1000.0, h = 1.5, kn = 1e7;
  const double cell = 2 * std::sqrt(3.0) * r * r;  // hexagonal cell area, m2
  const double mass = 917.0 * h * cell;
  const double dt = 0.15 * std::sqrt(0.5 * mass / kn);  // hooke stable step, cfl 0.15
  const char* tmp = std::getenv("TMPDIR");
  const std::string sparse_file = std::string(tmp ? tmp : "/tmp") + "/floes_cost_sparse.txt";
  {
    std::ofstream f(sparse_file);
    f << "x y r thickness area\n";
    for (int j = 0; j < 50; ++j) {
      for (int i = 0; i < 50; ++i) {
        f << 2e3 + 4e3 * i << " " << 2e3 + 4e3 * j << " " << r << " " << h << " " << cell << "\n";
      }
    }
  }
  const std::string common =
      "domain: {periodic_x: true, periodic_y: true}\n"
      "forcing: {wind: {kind: uniform, u: 10 m/s, v: 3 m/s}}\n";
  const std::string dense = common +
                            "grid: {nx: 10, ny: 10, dx: 10 km, dy: 8.660254037844386 km}\n"
                            "packing: {kind: hexagonal, radius: 1 km}\nice: {thickness: 1.5 m}\n";
  const std::string sparse = common +
                             "grid: {nx: 20, ny: 20, dx: 10 km, dy: 10 km}\n"
                             "packing: {kind: file, file: " +
                             sparse_file + "}\n";
  char dyn[256];
  std::snprintf(dyn, sizeof dyn, "latitude: 80, max_substep: %.17g", dt);
  char hooke[128];
  std::snprintf(hooke, sizeof hooke, "hooke: {kn: %g, damping_ratio: 0.3, mu: 0.5}", kn);
  auto with = [&](const std::string& scene, const std::string& c, const std::string& t,
                  const std::string& cor, const std::string& drag) {
    return scene + "contact: {model: " + c + ", " + hooke + "}\nthermo: {model: " + t +
           "}\ndynamics: {coriolis: " + cor + ", ocean_drag: " + drag + ", " + dyn + "}\n";
  };
  std::vector<Variant> vs = {
      {"dense, all on (hooke, zero_layer, drag, Coriolis)",
       with(dense, "hooke", "zero_layer", "f_plane", "true")},
      {"dense, contact none", with(dense, "none", "zero_layer", "f_plane", "true")},
      {"dense, thermo none", with(dense, "hooke", "none", "f_plane", "true")},
      {"dense, Coriolis none", with(dense, "hooke", "zero_layer", "none", "true")},
      {"dense, ocean drag off", with(dense, "hooke", "zero_layer", "f_plane", "false")},
      {"dense, Coriolis and drag off", with(dense, "hooke", "zero_layer", "none", "false")},
      {"dense, everything off (contact, thermo, drag, Coriolis)",
       with(dense, "none", "none", "none", "false")},
      {"sparse free drift, hooke on", with(sparse, "hooke", "zero_layer", "f_plane", "true")},
      {"sparse free drift, contact none", with(sparse, "none", "zero_layer", "f_plane", "true")},
      // Thermodynamics alone (dynamics.enabled: false), one day of 1-hour coupling steps:
      {"dense, dynamics off, zero_layer (24 coupling steps)",
       dense + "contact: {model: none}\nthermo: {model: zero_layer}\ndynamics: {enabled: false}\n",
       24},
      {"dense, dynamics off, thermo none (24 coupling steps)",
       dense + "contact: {model: none}\nthermo: {model: none}\ndynamics: {enabled: false}\n", 24},
  };
  for (int rep = 0; rep < repeat; ++rep) {
    for (Variant& v : vs) {
      Model m(make_config(v.yaml));
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < v.coupling_steps; ++k) m.advance(3600.0);
      v.wall.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      v.element_steps = m.stats().element_substeps;
      v.substeps = m.stats().substeps;
      v.elements = m.elements().size();
    }
    std::fprintf(stderr, "round %d of %d done\n", rep + 1, repeat);
  }
  const double base = median(vs[0].wall) / vs[0].element_steps;
  std::printf(
      "Sub-step %.3f s (hooke stable step of the dense pack at cfl 0.15), 1 hour in one "
      "coupling step, median of %d runs each, variants run round-robin.\n\n",
      dt, repeat);
  std::printf(
      "| variant | elements | sub-steps | wall per run, s | ns per element-step | vs all on |\n");
  std::printf("|---|---:|---:|---:|---:|---:|\n");
  for (const Variant& v : vs) {
    const double w = median(v.wall);
    if (v.substeps == 0) continue;
    const double per = w / v.element_steps;
    std::printf("| %s | %zu | %ld | %.3f | %.1f | %.2f |\n", v.name.c_str(), v.elements, v.substeps,
                w, 1e9 * per, per / base);
  }
  std::printf("\nThermodynamics alone, cost per element and coupling step:\n\n");
  std::printf(
      "| variant | elements | coupling steps | wall per run, s | us per element-coupling-step |\n");
  std::printf("|---|---:|---:|---:|---:|\n");
  for (const Variant& v : vs) {
    if (v.substeps != 0) continue;
    const double w = median(v.wall);
    std::printf("| %s | %zu | %d | %.4f | %.3f |\n", v.name.c_str(), v.elements, v.coupling_steps,
                w, 1e6 * w / (static_cast<double>(v.elements) * v.coupling_steps));
  }
  return 0;
}
