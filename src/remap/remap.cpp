#include "remap/remap.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "parallel/decomposition.hpp"
#include "parallel/exact_sum.hpp"
#include "parallel/slot_sums.hpp"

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

namespace {
const Comm& serial_comm() {
  static const Comm c;
  return c;
}
}  // namespace

const Comm& RemapWeights::comm() const {
  return comm_ ? *comm_ : serial_comm();
}

void RemapWeights::build(const Grid& grid, const ElementStore& st, const RemapParams& params,
                         const Comm* comm) {
  comm_ = comm ? comm : &serial_comm();
  n_ = st.size();
  off_ = block_offsets(n_, comm_->size());
  lo_ = off_[comm_->rank()];
  const std::size_t hi = off_[comm_->rank() + 1], nown = hi - lo_, nc = grid.size();
  mapped_.assign(nown, 0);
  std::vector<std::int64_t> unmapped;
  w_.resize(static_cast<std::int64_t>(nc), static_cast<std::int64_t>(nown));
  w_.reserve(static_cast<std::int64_t>(nown * 9));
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
  // The first error among the own elements; reported on every rank after the loop.
  enum class Failure : char { None = '0', Input = 'E', Instability = 'I' };
  Failure failure = Failure::None;
  std::string message;
  for (std::size_t k = 0; k < nown && failure == Failure::None; ++k) {
    const std::size_t e = lo_ + k;
    w_.startVec(static_cast<std::int64_t>(k));  // column k (cells come in increasing order)
    if (st.is_fixed(e) && !params.include_fixed) continue;
    const double x = st.x[e], y = st.y[e], r = st.radius[e];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(r) || !(r > 0.0)) {
      failure = Failure::Instability;
      message = "remap: " + where(st, e) + " has a non-finite position or a non-positive radius";
      break;
    }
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
      if (params.unmapped == UnmappedPolicy::Error) {
        failure = Failure::Input;
        message = "remap: " + where(st, e) +
                  " covers no ocean cell of the grid (it is outside the grid or entirely "
                  "over land); check the initial ice placement and the land mask, and keep "
                  "coast elements with a contact model (coast.enabled, contact.model: with "
                  "contact.model none nothing stops ice drifting onto land)";
        break;
      }
      unmapped.push_back(st.id[e]);
      continue;
    }
    mapped_[k] = 1;
    for (const Entry& en : local) w_.insertBack(en.c, static_cast<std::int64_t>(k)) = en.a / total;
  }
  if (failure == Failure::None) w_.finalize();
  // Every rank throws the error of the lowest failing rank.
  if (comm_->any(failure != Failure::None)) {
    std::vector<char> mine;
    if (failure != Failure::None) {
      mine.push_back(static_cast<char>(failure));
      mine.insert(mine.end(), message.begin(), message.end());
    }
    // The lowest failing rank's message comes first in the concatenation.
    std::vector<std::size_t> counts;
    const std::vector<char> all = comm_->allgatherv(mine, &counts);
    const std::size_t len =
        *std::find_if(counts.begin(), counts.end(), [](std::size_t c) { return c > 0; });
    const std::string text(all.begin() + 1, all.begin() + static_cast<std::ptrdiff_t>(len));
    if (all[0] == static_cast<char>(Failure::Instability)) throw InstabilityError(text);
    throw Error(text);
  }
  unmapped_ids_ = comm_->allgatherv(unmapped);
  std::sort(unmapped_ids_.begin(), unmapped_ids_.end());
  plan_sums(nc);
}

void RemapWeights::plan_sums(std::size_t nc) {
  const std::int64_t* inner = w_.innerIndexPtr();
  const std::size_t nnz = static_cast<std::size_t>(w_.nonZeros());
  std::vector<std::int64_t> slot_of(nc, -1);
  for (std::size_t p = 0; p < nnz; ++p) slot_of[static_cast<std::size_t>(inner[p])] = 0;
  cells_.clear();
  for (std::size_t c = 0; c < nc; ++c)
    if (slot_of[c] == 0) {
      slot_of[c] = static_cast<std::int64_t>(cells_.size());
      cells_.push_back(c);
    }
  entry_slot_.resize(nnz);
  for (std::size_t p = 0; p < nnz; ++p)
    entry_slot_[p] = static_cast<std::uint32_t>(slot_of[static_cast<std::size_t>(inner[p])]);
  const int nr = comm().size(), me = comm().rank();
  send_.assign(nr, {});
  recv_.assign(nr, {});
  owned_.clear();
  std::vector<std::size_t> counts;
  const std::vector<std::int64_t> all =
      comm().allgatherv(std::vector<std::int64_t>(cells_.begin(), cells_.end()), &counts);
  std::vector<int> owner(nc, -1);  // the lowest rank reaching the cell
  for (int r = 0, at = 0; r < nr; at += static_cast<int>(counts[r]), ++r)
    for (std::size_t k = 0; k < counts[r]; ++k) {
      const std::size_t c = static_cast<std::size_t>(all[at + k]);
      if (owner[c] < 0) owner[c] = r;
    }
  gathered_cells_.clear();
  owned_counts_.assign(nr, 0);
  for (int r = 0, at = 0; r < nr; at += static_cast<int>(counts[r]), ++r)
    for (std::size_t k = 0; k < counts[r]; ++k) {
      const std::size_t c = static_cast<std::size_t>(all[at + k]);
      if (owner[c] == r) {
        gathered_cells_.push_back(c);
        ++owned_counts_[r];
      } else if (owner[c] == me) {
        recv_[r].push_back(static_cast<std::size_t>(slot_of[c]));  // r adds to a cell of mine
      }
    }
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    const int o = owner[cells_[k]];
    if (o == me)
      owned_.push_back(k);
    else
      send_[o].push_back(k);
  }
}

std::vector<std::vector<double>> RemapWeights::to_grid(
    const std::vector<std::span<const double>>& fields) const {
  std::vector<const double*> own;
  own.reserve(fields.size());
  for (const std::span<const double> q : fields) {
    if (q.size() != element_count())
      throw Error("remap: element field has " + std::to_string(q.size()) +
                  " values, the weights were built for " + std::to_string(element_count()) +
                  " elements (rebuild the weights after adding or removing elements)");
    own.push_back(q.data() + lo_);
  }
  return to_grid_own(own);
}

std::vector<std::vector<double>> RemapWeights::to_grid_own(
    const std::vector<const double*>& fields) const {
  const std::size_t nf = fields.size(), nc = cell_count(), hi = own_end() - lo_;
  std::vector<double> bound(nf, 0.0);
  std::size_t f = 0;
  for (const double* v : fields) {
    double b[4] = {0.0, 0.0, 0.0, 0.0};  // locals (a store to bound[f] would chain the loop)
    std::size_t e = 0;
    const auto finite_abs = [](double x) {
      const double a = std::abs(x);
      return a <= std::numeric_limits<double>::max() ? a : 0.0;  // inf, NaN: 0
    };
    for (; e + 4 <= hi; e += 4)
      for (int j = 0; j < 4; ++j) b[j] = std::max(b[j], finite_abs(v[e + j]));
    for (; e < hi; ++e) b[0] = std::max(b[0], finite_abs(v[e]));
    bound[f++] = std::max(std::max(b[0], b[1]), std::max(b[2], b[3]));
  }
  comm().max(bound.data(), nf);  // |w q| <= |q|: w <= 1
  SlotSums& acc = sums_;
  acc.reset(cells_.size(), bound);
  constexpr int kW = SlotSums::kWords;
  constexpr std::size_t kWordBytes = kW * sizeof(std::int64_t);  // one sum, sent as doubles
  const double* __restrict val = w_.valuePtr();
  const std::int64_t* __restrict outer = w_.outerIndexPtr();
  const std::uint32_t* __restrict slot_of = entry_slot_.data();
  const std::int64_t ncol = w_.outerSize();
  for (f = 0; f < nf; ++f) {  // field by field: raw pointers, nothing reloaded per weight
    std::int64_t* __restrict a = acc.group_words(f);
    const int low = acc.group_low(f);
    const double* __restrict q = fields[f];
    for (std::int64_t k = 0; k < ncol; ++k) {
      const double qk = q[k];
      for (std::int64_t p = outer[k]; p < outer[k + 1]; ++p)
        SlotSums::add_to(a + kW * slot_of[p], low, val[p] * qk);
    }
    acc.counted(static_cast<std::size_t>(w_.nonZeros()));
  }
  const int nr = comm().size();
  if (nr > 1) {  // the sums of shared cells to their owners, exactly
    acc.normalize();
    std::vector<std::vector<double>> sendb(nr), recvb(nr);
    for (int r = 0; r < nr; ++r) {
      sendb[r].resize(send_[r].size() * nf * kW);
      double* out = sendb[r].data();
      for (std::size_t slot : send_[r])
        for (f = 0; f < nf; ++f, out += kW) std::memcpy(out, acc.words(f, slot), kWordBytes);
      recvb[r].resize(recv_[r].size() * nf * kW);
    }
    comm().exchange(sendb, recvb);
    std::int64_t w[kW];
    for (int r = 0; r < nr; ++r) {
      const double* in = recvb[r].data();
      for (std::size_t slot : recv_[r])
        for (f = 0; f < nf; ++f, in += kW) {
          std::memcpy(w, in, kWordBytes);
          acc.add_words(f, slot, w);
        }
    }
  }
  // Every rank's owned cells (field by field), gathered into the whole grid.
  const std::size_t no = owned_.size();
  std::vector<double> mine(nf * no);
  for (f = 0; f < nf; ++f)
    for (std::size_t k = 0; k < no; ++k) mine[f * no + k] = acc.value(f, owned_[k]);
  const std::vector<double> allv = nr > 1 ? comm().allgatherv(mine) : std::move(mine);
  std::vector<std::vector<double>> out(nf, std::vector<double>(nc, 0.0));
  for (std::size_t r = 0, at = 0, cat = 0; r < owned_counts_.size(); ++r) {
    const std::size_t n_r = owned_counts_[r];
    for (f = 0; f < nf; ++f)
      for (std::size_t k = 0; k < n_r; ++k)
        out[f][gathered_cells_[cat + k]] = allv[at + f * n_r + k];
    at += nf * n_r;
    cat += n_r;
  }
  return out;
}

std::vector<double> RemapWeights::to_grid(std::span<const double> q) const {
  return std::move(to_grid({q})[0]);
}

std::vector<double> RemapWeights::to_elements_per_ice_area(const std::vector<double>& f) const {
  if (f.size() != cell_count())
    throw Error("remap: grid field has " + std::to_string(f.size()) + " values, the grid has " +
                std::to_string(cell_count()) + " cells");
  std::vector<double> out(element_count(), 0.0);
  for (std::int64_t k = 0; k < w_.outerSize(); ++k) {
    double v = 0.0;
    for (Matrix::InnerIterator it(w_, k); it; ++it)
      v += it.value() * f[static_cast<std::size_t>(it.row())];
    out[lo_ + static_cast<std::size_t>(k)] = v;
  }
  comm().allgather_blocks(out.data(), off_);
  return out;
}

std::vector<double> RemapWeights::distribute_extensive(const std::vector<double>& Q,
                                                       std::span<const double> A,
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
  const std::size_t nc = grid.size();
  if (st.size() != w.element_count())
    throw Error("remap: the store has " + std::to_string(st.size()) +
                " elements, the weights were built for " + std::to_string(w.element_count()) +
                " (rebuild the weights after adding or removing elements)");
  // The momenta of the own elements, in storage kept between calls (a coupling step at 1M
  // elements would otherwise fault in 16 MB of fresh pages here).
  static thread_local std::vector<double> px, py;
  const std::size_t lo = w.own_begin(), nown = w.own_end() - lo;
  px.resize(nown);
  py.resize(nown);
  for (std::size_t k = 0; k < nown; ++k) {
    px[k] = st.mass[lo + k] * st.vx[lo + k];
    py[k] = st.mass[lo + k] * st.vy[lo + k];
  }
  ExactSum area, volume;  // over the mapped elements of every rank
  for (std::size_t e = w.own_begin(); e < w.own_end(); ++e) {
    if (w.is_mapped(e)) {
      area.add(st.ice_area[e]);
      volume.add(st.ice_volume[e]);
    }
  }
  area.allreduce(w.comm());
  volume.allreduce(w.comm());
  s.element_ice_area = area.value();
  s.element_ice_volume = volume.value();
  auto g = w.to_grid_own({st.ice_area.data() + lo, st.ice_volume.data() + lo,
                          st.snow_volume.data() + lo, st.mass.data() + lo, px.data(), py.data()});
  s.ice_area = std::move(g[0]);
  s.ice_volume = std::move(g[1]);
  s.snow_volume = std::move(g[2]);
  s.mass = std::move(g[3]);
  s.momentum_x = std::move(g[4]);
  s.momentum_y = std::move(g[5]);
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

void GridSampler::build(const Grid& grid, std::span<const double> x, std::span<const double> y,
                        bool periodic_x, bool periodic_y) {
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
