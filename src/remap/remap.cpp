#include "remap/remap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace floes {

namespace {

// Primitive of h(s) = sqrt(r^2 - s^2): G(s) = (s h(s) + r^2 asin(s / r)) / 2.
inline double chord_primitive(double s, double r) {
  const double q = std::clamp(s / r, -1.0, 1.0);
  return 0.5 * (s * std::sqrt(std::max(r * r - s * s, 0.0)) + r * r * std::asin(q));
}

std::string where(const ElementStore& st, std::size_t e) {
  std::ostringstream s;
  s << "element id " << st.id[e] << " at (" << st.x[e] << ", " << st.y[e] << ") m, radius "
    << st.radius[e] << " m";
  return s.str();
}

}  // namespace

double disc_rect_overlap(double cx, double cy, double r, double x0, double x1, double y0,
                         double y1) {
  if (!(r > 0)) return 0.0;
  const double Y0 = y0 - cy, Y1 = y1 - cy;
  const double a = std::max(x0 - cx, -r), b = std::min(x1 - cx, r);
  if (a >= b || Y0 >= Y1 || Y0 >= r || Y1 <= -r) return 0.0;
  double breaks[6];
  int nb = 0;
  breaks[nb++] = a;
  for (double Y : {Y0, Y1}) {
    if (std::abs(Y) < r) {
      const double s = std::sqrt(r * r - Y * Y);
      if (-s > a && -s < b) breaks[nb++] = -s;
      if (s > a && s < b) breaks[nb++] = s;
    }
  }
  breaks[nb++] = b;
  for (int k = 1; k < nb; ++k)  // insertion sort of at most 6 values
    for (int m = k; m > 0 && breaks[m] < breaks[m - 1]; --m) std::swap(breaks[m], breaks[m - 1]);
  double area = 0.0;
  for (int k = 0; k + 1 < nb; ++k) {
    const double p = breaks[k], q = breaks[k + 1];
    if (q <= p) continue;
    const double m = 0.5 * (p + q);
    const double h = std::sqrt(std::max(r * r - m * m, 0.0));
    if (std::min(Y1, h) <= std::max(Y0, -h)) continue;  // chord misses the rectangle here
    const double gh = chord_primitive(q, r) - chord_primitive(p, r);  // integral of h
    const double upper = (h < Y1) ? gh : Y1 * (q - p);
    const double lower = (-h > Y0) ? -gh : Y0 * (q - p);
    area += upper - lower;
  }
  return std::max(area, 0.0);
}

void RemapWeights::build(const Grid& grid, const ElementStore& st, const RemapParams& params) {
  const std::size_t ne = st.size(), nc = grid.size();
  mapped_.assign(ne, 0);
  unmapped_ids_.clear();
  w_.resize(static_cast<std::int64_t>(nc), static_cast<std::int64_t>(ne));
  w_.reserve(static_cast<std::int64_t>(ne * 9));
  struct Entry {
    std::int64_t c;
    double a;
  };
  std::vector<Entry> local;
  const double lx = grid.xmax() - grid.xmin(), ly = grid.ymax() - grid.ymin();
  const auto& xe = grid.x_edges();
  const auto& ye = grid.y_edges();
  // Ocean-cell overlaps of the disc (x, y, r), appended to `local` in increasing cell order.
  const auto add_overlaps = [&](double x, double y, double r) {
    if (!(x + r > grid.xmin() && x - r < grid.xmax() && y + r > grid.ymin() && y - r < grid.ymax()))
      return;
    const int i0 = std::max(grid.find_i(x - r), 0),
              i1 = std::min(grid.find_i(x + r), grid.nx() - 1);
    const int j0 = std::max(grid.find_j(y - r), 0),
              j1 = std::min(grid.find_j(y + r), grid.ny() - 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        if (!grid.is_ocean(i, j)) continue;
        const double a = disc_rect_overlap(x, y, r, xe[i], xe[i + 1], ye[j], ye[j + 1]);
        if (a > 0.0) local.push_back({static_cast<std::int64_t>(grid.index(i, j)), a});
      }
  };
  order_.resize(ne);
  column_.resize(ne);
  for (std::size_t e = 0; e < ne; ++e) order_[e] = e;
  std::sort(order_.begin(), order_.end(),
            [&](std::size_t a, std::size_t b) { return st.id[a] < st.id[b]; });
  for (std::size_t k = 0; k < ne; ++k) column_[order_[k]] = k;
  for (std::size_t k = 0; k < ne; ++k) {
    const std::size_t e = order_[k];
    w_.startVec(static_cast<std::int64_t>(k));  // column k (cells come in increasing order)
    if (st.is_fixed(e) && !params.include_fixed) continue;
    const double x = st.x[e], y = st.y[e], r = st.radius[e];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(r) || !(r > 0.0))
      throw InstabilityError("remap: " + where(st, e) +
                             " has a non-finite position or a non-positive radius");
    local.clear();
    double total = 0.0;
    // The disc and, in periodic directions, its images one period away when it crosses an edge.
    double sx[3] = {0.0, 0.0, 0.0}, sy[3] = {0.0, 0.0, 0.0};
    int nsx = 1, nsy = 1;
    if (params.periodic_x) {
      if (x - r < grid.xmin()) sx[nsx++] = lx;
      if (x + r > grid.xmax()) sx[nsx++] = -lx;
    }
    if (params.periodic_y) {
      if (y - r < grid.ymin()) sy[nsy++] = ly;
      if (y + r > grid.ymax()) sy[nsy++] = -ly;
    }
    for (int a = 0; a < nsx; ++a)
      for (int b = 0; b < nsy; ++b) add_overlaps(x + sx[a], y + sy[b], r);
    if (nsx * nsy > 1) {  // images may revisit cells: sort by cell and merge
      std::sort(local.begin(), local.end(),
                [](const Entry& p, const Entry& q) { return p.c < q.c; });
      std::size_t m = 0;
      for (std::size_t q = 0; q < local.size(); ++q) {
        if (m > 0 && local[m - 1].c == local[q].c)
          local[m - 1].a += local[q].a;
        else
          local[m++] = local[q];
      }
      local.resize(m);
    }
    for (const Entry& en : local) total += en.a;
    if (!(total > 1e-12 * constants::kPi * r * r)) {
      if (params.unmapped == UnmappedPolicy::Error)
        throw Error("remap: " + where(st, e) +
                    " covers no ocean cell of the grid (it is outside the grid or entirely "
                    "over land); check the initial ice placement and the land mask, and keep "
                    "coast elements with a contact model (coast.enabled, contact.model: with "
                    "contact.model none nothing stops ice drifting onto land)");
      unmapped_ids_.push_back(st.id[e]);
      continue;
    }
    mapped_[e] = 1;
    for (const Entry& en : local) w_.insertBack(en.c, static_cast<std::int64_t>(k)) = en.a / total;
  }
  w_.finalize();
}

std::vector<double> RemapWeights::to_grid(const std::vector<double>& q) const {
  if (q.size() != element_count())
    throw Error("remap: element field has " + std::to_string(q.size()) +
                " values, the weights were built for " + std::to_string(element_count()) +
                " elements (rebuild the weights after adding or removing elements)");
  Eigen::VectorXd qe(static_cast<Eigen::Index>(q.size()));
  for (std::size_t k = 0; k < q.size(); ++k) qe[static_cast<Eigen::Index>(k)] = q[order_[k]];
  std::vector<double> out(cell_count());
  Eigen::Map<Eigen::VectorXd> oc(out.data(), static_cast<Eigen::Index>(out.size()));
  oc = w_ * qe;
  return out;
}

std::vector<double> RemapWeights::to_elements_per_ice_area(const std::vector<double>& f) const {
  if (f.size() != cell_count())
    throw Error("remap: grid field has " + std::to_string(f.size()) + " values, the grid has " +
                std::to_string(cell_count()) + " cells");
  Eigen::Map<const Eigen::VectorXd> fc(f.data(), static_cast<Eigen::Index>(f.size()));
  const Eigen::VectorXd oe = w_.transpose() * fc;
  std::vector<double> out(element_count());
  for (std::size_t k = 0; k < out.size(); ++k) out[order_[k]] = oe[static_cast<Eigen::Index>(k)];
  return out;
}

std::vector<double> RemapWeights::distribute_extensive(const std::vector<double>& Q,
                                                       const std::vector<double>& A,
                                                       double* left_on_grid) const {
  const std::vector<double> a = to_grid(A);
  if (Q.size() != cell_count())
    throw Error("remap: grid totals have " + std::to_string(Q.size()) + " values, the grid has " +
                std::to_string(cell_count()) + " cells");
  std::vector<double> per_area(Q.size(), 0.0);
  double left = 0.0;
  for (std::size_t c = 0; c < Q.size(); ++c) {
    if (a[c] > 0.0)
      per_area[c] = Q[c] / a[c];
    else
      left += Q[c];
  }
  std::vector<double> q = to_elements_per_ice_area(per_area);
  for (std::size_t e = 0; e < q.size(); ++e) q[e] *= A[e];
  if (left_on_grid) *left_on_grid = left;
  return q;
}

GridIceState remap_ice_state(const Grid& grid, const ElementStore& st, const RemapWeights& w) {
  GridIceState s;
  const std::size_t ne = st.size(), nc = grid.size();
  std::vector<double> px(ne), py(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    px[e] = st.mass[e] * st.vx[e];
    py[e] = st.mass[e] * st.vy[e];
  }
  for (std::size_t k = 0; k < ne; ++k) {  // in id order, like the grid sums
    const std::size_t e = w.column_element(k);
    if (w.is_mapped(e)) {
      s.element_ice_area += st.ice_area[e];
      s.element_ice_volume += st.ice_volume[e];
    }
  }
  s.ice_area = w.to_grid(st.ice_area);
  s.ice_volume = w.to_grid(st.ice_volume);
  s.snow_volume = w.to_grid(st.snow_volume);
  s.mass = w.to_grid(st.mass);
  s.momentum_x = w.to_grid(px);
  s.momentum_y = w.to_grid(py);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.concentration.assign(nc, 0.0);
  s.thickness.assign(nc, nan);
  s.u.assign(nc, nan);
  s.v.assign(nc, nan);
  for (std::size_t c = 0; c < nc; ++c) {
    const double frac = s.ice_area[c] / grid.cell_area(c);
    s.max_concentration = std::max(s.max_concentration, frac);
    s.concentration[c] = std::min(frac, 1.0);
    s.clipped_area += std::max(s.ice_area[c] - grid.cell_area(c), 0.0);
    if (s.ice_area[c] > 0.0) s.thickness[c] = s.ice_volume[c] / s.ice_area[c];
    if (s.mass[c] > 0.0) {
      s.u[c] = s.momentum_x[c] / s.mass[c];
      s.v[c] = s.momentum_y[c] / s.mass[c];
    }
  }
  return s;
}

// ---- grid -> element sampling -------------------------------------------------------------

namespace {
// Bracketing centres k0, k1 and the weight t of k1 for coordinate x on the centres c. In a
// periodic direction of period L beyond the outer centres, k0 = n-1 and k1 = 0 (wrapped).
void bracket(const std::vector<double>& c, double x, bool periodic, double lo, double L, int& k0,
             int& k1, double& t) {
  const int n = static_cast<int>(c.size());
  if (periodic && n > 1) {
    x = lo + (x - lo) - L * std::floor((x - lo) / L);  // into [lo, lo + L)
    if (x < c.front() || x >= c.back()) {
      const double left = c.back() - L;  // the last centre's image left of the first
      const double xx = x < c.front() ? x : x - L;
      k0 = n - 1;
      k1 = 0;
      t = (xx - left) / (c.front() - left);
      return;
    }
  }
  if (x <= c.front()) {
    k0 = k1 = 0;
    t = 0.0;
    return;
  }
  if (x >= c.back()) {
    k0 = k1 = n - 1;
    t = 0.0;
    return;
  }
  k1 = static_cast<int>(std::upper_bound(c.begin(), c.end(), x) - c.begin());
  k0 = k1 - 1;
  t = (x - c[k0]) / (c[k1] - c[k0]);
}
}  // namespace

void GridSampler::build(const Grid& grid, const std::vector<double>& x,
                        const std::vector<double>& y, bool periodic_x, bool periodic_y) {
  std::vector<double> xc(grid.nx()), yc(grid.ny());
  for (int i = 0; i < grid.nx(); ++i) xc[i] = grid.xc(i);
  for (int j = 0; j < grid.ny(); ++j) yc[j] = grid.yc(j);
  const std::size_t n = x.size();
  cells_ = grid.size();
  idx_.assign(4 * n, 0);
  w_.assign(4 * n, 0.0);
  for (std::size_t p = 0; p < n; ++p) {
    if (!std::isfinite(x[p]) || !std::isfinite(y[p])) {
      std::ostringstream s;
      s << "remap: point " << p << " has a non-finite position (" << x[p] << ", " << y[p]
        << ") m; the model state became unphysical";
      throw InstabilityError(s.str());
    }
    int i0, i1, j0, j1;
    double tx, ty;
    bracket(xc, x[p], periodic_x, grid.xmin(), grid.xmax() - grid.xmin(), i0, i1, tx);
    bracket(yc, y[p], periodic_y, grid.ymin(), grid.ymax() - grid.ymin(), j0, j1, ty);
    const int is[4] = {i0, i1, i0, i1}, js[4] = {j0, j0, j1, j1};
    const double ws[4] = {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty};
    double sum = 0.0;
    for (int k = 0; k < 4; ++k) {
      const bool ocean = grid.is_ocean(is[k], js[k]);
      idx_[4 * p + k] = static_cast<std::int64_t>(grid.index(is[k], js[k]));
      w_[4 * p + k] = ocean ? ws[k] : 0.0;
      sum += w_[4 * p + k];
    }
    if (sum > 0.0) {
      for (int k = 0; k < 4; ++k) w_[4 * p + k] /= sum;
      continue;
    }
    // All four neighbours are land: nearest ocean centre within two cells.
    const int ic = std::clamp(grid.find_i(x[p]), 0, grid.nx() - 1);
    const int jc = std::clamp(grid.find_j(y[p]), 0, grid.ny() - 1);
    double best = std::numeric_limits<double>::infinity();
    std::int64_t best_c = -1;
    for (int j = std::max(jc - 2, 0); j <= std::min(jc + 2, grid.ny() - 1); ++j)
      for (int i = std::max(ic - 2, 0); i <= std::min(ic + 2, grid.nx() - 1); ++i) {
        if (!grid.is_ocean(i, j)) continue;
        const double d = std::hypot(grid.xc(i) - x[p], grid.yc(j) - y[p]);
        if (d < best) {
          best = d;
          best_c = static_cast<std::int64_t>(grid.index(i, j));
        }
      }
    if (best_c < 0) {
      std::ostringstream s;
      s << "remap: point " << p << " at (" << x[p] << ", " << y[p]
        << ") m has no ocean cell within two cells to sample the grid from (it is over land "
           "or far outside the grid); check the ice placement and the land mask";
      throw Error(s.str());
    }
    idx_[4 * p] = best_c;
    w_[4 * p] = 1.0;
    for (int k = 1; k < 4; ++k) {
      idx_[4 * p + k] = best_c;
      w_[4 * p + k] = 0.0;
    }
  }
}

std::vector<double> GridSampler::sample(const std::vector<double>& f) const {
  if (f.size() != cells_)
    throw Error("remap: grid field has " + std::to_string(f.size()) +
                " values, the sampler was built for " + std::to_string(cells_) + " cells");
  const std::size_t n = point_count();
  std::vector<double> out(n);
  for (std::size_t p = 0; p < n; ++p) {
    double v = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double wk = w_[4 * p + k];
      if (wk != 0.0) v += wk * f[static_cast<std::size_t>(idx_[4 * p + k])];
    }
    out[p] = v;
  }
  return out;
}

}  // namespace floes
