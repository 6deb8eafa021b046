// bench_remap N_ELEMENTS GRID_N REPS: N elements of equal radius on a hexagonal lattice over a
// GRID_N x GRID_N grid of 20 km cells; prints the median time of the weight build, of
// to_grid for 1 and for 6 fields (one reduction), of to_elements_per_ice_area, and of a plain
// double sparse product W q over the same weights (the pre-decomposition remap, the
// reference), each per call. Under mpirun the ranks split the elements (RemapWeights) and
// the reference runs on each rank's own columns.
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "elements/element_store.hpp"
#include "grid/grid.hpp"
#include "parallel/comm.hpp"
#include "remap/remap.hpp"

using namespace floes;

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
template <class F>
double time_it(const Comm& comm, int reps, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    comm.barrier();
    const auto a = std::chrono::steady_clock::now();
    f();
    comm.barrier();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  return median(t);
}
}  // namespace

int main(int argc, char** argv) {
  MpiSession mpi(&argc, &argv);
  const Comm comm = Comm::world();
  const long n_req = argc > 1 ? std::atol(argv[1]) : 1000000;
  const int gn = argc > 2 ? std::atoi(argv[2]) : 50;
  const int reps = argc > 3 ? std::atoi(argv[3]) : 11;
  const Grid grid = Grid::uniform(gn, gn, 0.0, 0.0, 20e3, 20e3);
  const double L = gn * 20e3;
  // Hexagonal lattice of n_req discs covering the square (area fraction ~0.9).
  const double r = std::sqrt(0.9 * L * L / (static_cast<double>(n_req) * M_PI));
  ElementStore st;
  const double dy = r * std::sqrt(3.0);
  std::int64_t id = 0;
  for (int j = 0; (j + 0.5) * dy < L; ++j)
    for (int i = 0; (i + 0.5) * 2 * r + (j % 2) * r < L; ++i)
    {
      ElementInit e;
      e.x = (2 * i + 1 + (j % 2)) * r;
      e.y = (j + 0.5) * dy;
      e.radius = r;
      e.ice_area = M_PI * r * r;
      e.ice_volume = 1.5 * e.ice_area;
      e.snow_volume = 0.1 * e.ice_area;
      e.id = ++id;
      st.add(e);
    }
  const std::size_t n = st.size();
  std::vector<std::vector<double>> q(6, std::vector<double>(n));
  for (std::size_t e = 0; e < n; ++e)
    for (int f = 0; f < 6; ++f) q[f][e] = (1.0 + 0.1 * f) * st.ice_area[e] * (1 + 1e-3 * (e % 97));
  RemapWeights w;
  const double t_build = time_it(comm, reps, [&] { w.build(grid, st, {}, &comm); });
  std::vector<double> sink(grid.size());
  const double t1 = time_it(comm, reps, [&] { sink = w.to_grid(q[0]); });
  const double t6 = time_it(comm, reps, [&] {
    auto g = w.to_grid({q[0], q[1], q[2], q[3], q[4], q[5]});
    sink = g[5];
  });
  std::vector<double> per_element;
  const double te = time_it(comm, reps, [&] { per_element = w.to_elements_per_ice_area(sink); });
  // Reference: a double sparse product over this rank's columns (not reproducible over ranks).
  Eigen::VectorXd qe(static_cast<Eigen::Index>(w.matrix().cols()));
  const double tref = time_it(comm, reps, [&] {
    for (Eigen::Index k = 0; k < qe.size(); ++k)
      qe[k] = q[0][w.own_begin() + static_cast<std::size_t>(k)];
    const Eigen::VectorXd g = w.matrix() * qe;
    sink[0] = g[0];
  });
  if (comm.root())
    std::printf(
        "bench_remap: %zu elements (r = %.0f m), %d x %d cells, %d ranks, %ld weights on rank 0,"
        " median of %d\n"
        "  build %.3f ms | to_grid 1 field %.3f ms, 6 fields %.3f ms (%.3f per field) | "
        "to_elements %.3f ms | double product (reference) %.3f ms | to_grid / reference %.2f\n",
        n, r, gn, gn, comm.size(), static_cast<long>(w.matrix().nonZeros()), reps, 1e3 * t_build,
        1e3 * t1, 1e3 * t6, 1e3 * t6 / 6, 1e3 * te, 1e3 * tref, t1 / tref);
  return 0;
}
