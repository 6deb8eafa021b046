#include "io/deformation.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace floes {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool has_velocity(const std::vector<double>& u, const std::vector<double>& v, std::size_t c) {
  return std::isfinite(u[c]) && std::isfinite(v[c]);
}

}  // namespace

StrainRateFields strain_rate_invariants(const DeformationGrid& g, const std::vector<double>& u,
                                        const std::vector<double>& v) {
  const std::size_t n = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
  if (g.nx <= 0 || g.ny <= 0 || !(g.dx > 0) || !(g.dy > 0)) {
    throw Error("deformation: the grid needs nx, ny >= 1 and dx, dy > 0");
  }
  if (u.size() != n || v.size() != n) {
    throw Error("deformation: velocity fields have " + std::to_string(u.size()) + " and " +
                std::to_string(v.size()) + " values, the grid " + std::to_string(g.nx) + " x " +
                std::to_string(g.ny) + " has " + std::to_string(n) + " cells");
  }
  StrainRateFields f;
  f.divergence.assign(n, kNaN);
  f.shear.assign(n, kNaN);
  f.total.assign(n, kNaN);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * g.nx + i;
      if (!has_velocity(u, v, c)) continue;
      // Neighbours along x (l, r) and along y (b, t) with a velocity; the difference spans
      // the two cells used (centred: 2 dx; one-sided: dx).
      const bool l = i > 0 && has_velocity(u, v, c - 1);
      const bool r = i + 1 < g.nx && has_velocity(u, v, c + 1);
      const bool b = j > 0 && has_velocity(u, v, c - g.nx);
      const bool t = j + 1 < g.ny && has_velocity(u, v, c + g.nx);
      if (!(l || r) || !(b || t)) continue;
      const std::size_t cl = l ? c - 1 : c, cr = r ? c + 1 : c;
      const std::size_t cb = b ? c - g.nx : c, ct = t ? c + g.nx : c;
      const double wx = ((l ? 1 : 0) + (r ? 1 : 0)) * g.dx;
      const double wy = ((b ? 1 : 0) + (t ? 1 : 0)) * g.dy;
      const double dudx = (u[cr] - u[cl]) / wx, dvdx = (v[cr] - v[cl]) / wx;
      const double dudy = (u[ct] - u[cb]) / wy, dvdy = (v[ct] - v[cb]) / wy;
      const double e12 = 0.5 * (dudy + dvdx);
      const double d = dudx + dvdy;
      const double s = std::sqrt((dudx - dvdy) * (dudx - dvdy) + 4.0 * e12 * e12);
      f.divergence[c] = d;
      f.shear[c] = s;
      f.total[c] = std::sqrt(d * d + s * s);
    }
  }
  return f;
}

DeformationStats deformation_statistics(const StrainRateFields& f,
                                        const DeformationStatsParams& p) {
  if (!(p.lkf_threshold >= 0) || !(p.tail_min > 0)) {
    throw Error("deformation statistics: the LKF threshold must be >= 0 and the tail minimum > 0");
  }
  DeformationStats s;
  double sum_t = 0, sum_d = 0, sum_s = 0, sum_log = 0;
  std::size_t above = 0;
  for (std::size_t c = 0; c < f.total.size(); ++c) {
    const double e = f.total[c];
    if (!std::isfinite(e)) continue;
    ++s.cells;
    sum_t += e;
    sum_d += f.divergence[c];
    sum_s += f.shear[c];
    if (e > p.lkf_threshold) ++above;
    if (e >= p.tail_min) {
      ++s.tail_cells;
      sum_log += std::log(e / p.tail_min);
    }
  }
  if (s.cells == 0) {
    s.mean_total = s.mean_divergence = s.mean_shear = s.lkf_fraction = s.tail_exponent = kNaN;
    return s;
  }
  const double n = static_cast<double>(s.cells);
  s.mean_total = sum_t / n;
  s.mean_divergence = sum_d / n;
  s.mean_shear = sum_s / n;
  s.lkf_fraction = static_cast<double>(above) / n;
  s.tail_exponent =
      s.tail_cells >= 2 && sum_log > 0 ? 1.0 + static_cast<double>(s.tail_cells) / sum_log : kNaN;
  return s;
}

}  // namespace floes
