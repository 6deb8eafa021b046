#include "bonds/bond_table.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "contact/window_pack.hpp"
#include "core/error.hpp"

namespace floes {

std::size_t BondTable::count_intact() const {
  return static_cast<std::size_t>(std::count(intact.begin(), intact.end(), std::uint8_t{1}));
}

void BondTable::push_back_raw() {
  for (auto* v : {&width, &thickness, &rest_length, &p1ix, &p1iy, &p2ix, &p2iy, &p1jx, &p1jy, &p2jx,
                  &p2jy, &chi1, &chi2})
    v->push_back(0.0);
  id_i.push_back(-1);
  id_j.push_back(-1);
  i.push_back(0);
  j.push_back(0);
  intact.push_back(1);
}

std::size_t BondTable::add(const ElementStore& e, const Domain& domain, const BondSpec& s) {
  if (s.i >= e.size() || s.j >= e.size())
    throw Error("bond (" + std::to_string(s.i) + ", " + std::to_string(s.j) +
                "): element index out of range (" + std::to_string(e.size()) + " elements)");
  if (s.i == s.j) throw Error("bond of element " + std::to_string(s.i) + " with itself");
  if (!(s.width > 0))
    throw Error("bond between ids " + std::to_string(e.id[s.i]) + " and " +
                std::to_string(e.id[s.j]) + ": width must be > 0 m, got " +
                std::to_string(s.width));
  // element i of the bond is the one with the lower global id
  std::size_t a = s.i, b = s.j;
  if (e.id[b] < e.id[a]) std::swap(a, b);
  const IdPair key(e.id[a], e.id[b]);
  if (lookup_stale_) rebuild_lookup();
  if (lookup_.count(key))
    throw Error("duplicate bond between element ids " + std::to_string(key.lo) + " and " +
                std::to_string(key.hi));
  const double dx = domain.wrap_dx(e.x[b] - e.x[a]), dy = domain.wrap_dy(e.y[b] - e.y[a]);
  const double d = std::sqrt(dx * dx + dy * dy);
  if (!(d > 0))
    throw Error("bond between element ids " + std::to_string(key.lo) + " and " +
                std::to_string(key.hi) + ": the elements coincide");
  const double nx = dx / d, ny = dy / d, tx = -ny, ty = nx;
  const double ra = e.radius[a], rb = e.radius[b];
  const double along = (d * d + ra * ra - rb * rb) / (2.0 * d);  // radical line from x_a
  const double cx = along * nx, cy = along * ny;                 // centre relative to x_a
  const double hl = 0.5 * s.width;
  const double P1x = cx - hl * tx, P1y = cy - hl * ty;  // relative to x_a
  const double P2x = cx + hl * tx, P2y = cy + hl * ty;
  const std::size_t k = size();
  push_back_raw();
  id_i[k] = key.lo;
  id_j[k] = key.hi;
  i[k] = static_cast<std::uint32_t>(a);
  j[k] = static_cast<std::uint32_t>(b);
  width[k] = s.width;
  thickness[k] = s.thickness >= 0 ? s.thickness : std::min(e.thickness(a), e.thickness(b));
  if (!(thickness[k] > 0))
    throw Error("bond between element ids " + std::to_string(key.lo) + " and " +
                std::to_string(key.hi) + ": thickness must be > 0 m (element without ice?)");
  rest_length[k] = d;
  // body frames: p = R(-theta) (P - x)
  auto to_body = [](double theta, double px, double py, double& bx, double& by) {
    const double c = std::cos(theta), sn = std::sin(theta);
    bx = c * px + sn * py;
    by = -sn * px + c * py;
  };
  to_body(e.theta[a], P1x, P1y, p1ix[k], p1iy[k]);
  to_body(e.theta[a], P2x, P2y, p2ix[k], p2iy[k]);
  to_body(e.theta[b], P1x - dx, P1y - dy, p1jx[k], p1jy[k]);
  to_body(e.theta[b], P2x - dx, P2y - dy, p2jx[k], p2jy[k]);
  chi1[k] = 0.0;
  chi2[k] = 1.0;
  intact[k] = 1;
  lookup_.emplace(key, static_cast<std::uint32_t>(k));
  ++version_;
  return k;
}

void BondTable::create_from_edges(const ElementStore& e, const Domain& domain,
                                  const std::vector<BondSpec>& edges) {
  for (const auto& s : edges) add(e, domain, s);
}

std::size_t BondTable::create_from_tessellation(const ElementStore& e, const Domain& domain,
                                                const std::vector<BondSpec>& edges,
                                                double max_gap) {
  std::size_t created = 0;
  for (BondSpec s : edges) {
    const double rmin = std::min(e.radius[s.i], e.radius[s.j]);
    const double dx = domain.wrap_dx(e.x[s.j] - e.x[s.i]);
    const double dy = domain.wrap_dy(e.y[s.j] - e.y[s.i]);
    if (std::hypot(dx, dy) - e.radius[s.i] - e.radius[s.j] > max_gap * rmin) continue;
    s.width = std::min(s.width, 2.0 * rmin);
    add(e, domain, s);
    ++created;
  }
  return created;
}

std::size_t BondTable::create_by_gap(const ElementStore& e, const Domain& domain,
                                     double gap_tolerance, double width_factor,
                                     double relative_tolerance) {
  const std::size_t n = e.size();
  if (n < 2) return 0;
  double rmax = 0;
  for (double r : e.radius) rmax = std::max(rmax, r);
  const double cell = 2.0 * rmax + std::max(gap_tolerance + relative_tolerance * rmax, 0.0);
  double xmin = e.x[0], ymin = e.y[0], xmax = e.x[0], ymax = e.y[0];
  for (std::size_t k = 0; k < n; ++k) {
    xmin = std::min(xmin, e.x[k]);
    xmax = std::max(xmax, e.x[k]);
    ymin = std::min(ymin, e.y[k]);
    ymax = std::max(ymax, e.y[k]);
  }
  // periodic directions use the domain as the binning box so images wrap onto cells
  const bool px = domain.periodic_x, py = domain.periodic_y;
  if (px) {
    xmin = domain.xmin;
    xmax = domain.xmax;
  }
  if (py) {
    ymin = domain.ymin;
    ymax = domain.ymax;
  }
  const long nx = std::max(1L, static_cast<long>((xmax - xmin) / cell));
  const long ny = std::max(1L, static_cast<long>((ymax - ymin) / cell));
  const double cwx = (xmax - xmin) / nx + 1e-300, cwy = (ymax - ymin) / ny + 1e-300;
  std::vector<std::vector<std::size_t>> bins(static_cast<std::size_t>(nx * ny));
  auto bin_of = [&](double v, double lo, double w, long m) {
    long c = static_cast<long>((v - lo) / w);
    return std::clamp(c, 0L, m - 1);
  };
  for (std::size_t k = 0; k < n; ++k)
    bins[bin_of(e.y[k], ymin, cwy, ny) * nx + bin_of(e.x[k], xmin, cwx, nx)].push_back(k);
  std::size_t created = 0;
  std::vector<BondSpec> found;
  for (std::size_t a = 0; a < n; ++a) {
    const long bx = bin_of(e.x[a], xmin, cwx, nx), by = bin_of(e.y[a], ymin, cwy, ny);
    for (long oy = -1; oy <= 1; ++oy)
      for (long ox = -1; ox <= 1; ++ox) {
        long cx = bx + ox, cy = by + oy;
        if (px)
          cx = (cx + nx) % nx;
        else if (cx < 0 || cx >= nx)
          continue;
        if (py)
          cy = (cy + ny) % ny;
        else if (cy < 0 || cy >= ny)
          continue;
        // on small periodic grids a cell can be visited twice; add() is guarded by find()
        for (std::size_t b : bins[cy * nx + cx]) {
          if (b <= a) continue;
          if (e.is_fixed(a) && e.is_fixed(b)) continue;
          const double dx = domain.wrap_dx(e.x[b] - e.x[a]), dy = domain.wrap_dy(e.y[b] - e.y[a]);
          const double d = std::sqrt(dx * dx + dy * dy);
          const double rmin = std::min(e.radius[a], e.radius[b]);
          if (d - e.radius[a] - e.radius[b] < gap_tolerance + relative_tolerance * rmin)
            found.push_back({a, b, width_factor * 2.0 * std::min(e.radius[a], e.radius[b])});
        }
      }
  }
  for (const auto& s : found) {
    if (find(e.id[s.i], e.id[s.j]) >= 0) continue;
    add(e, domain, s);
    ++created;
  }
  return created;
}

void BondTable::rebuild_lookup() const {
  lookup_stale_ = false;
  lookup_.clear();
  lookup_.reserve(size());
  for (std::size_t k = 0; k < size(); ++k)
    lookup_.emplace(IdPair(id_i[k], id_j[k]), static_cast<std::uint32_t>(k));
}

std::size_t BondTable::refresh_indices(const ElementStore& e) {
  std::unordered_map<std::int64_t, std::uint32_t> where;
  where.reserve(e.size());
  for (std::size_t k = 0; k < e.size(); ++k) where.emplace(e.id[k], static_cast<std::uint32_t>(k));
  std::size_t lost = 0;
  for (std::size_t k = 0; k < size(); ++k) {
    auto a = where.find(id_i[k]), b = where.find(id_j[k]);
    if (a == where.end() || b == where.end()) {
      intact[k] = 0;
      ++lost;
      continue;
    }
    i[k] = a->second;
    j[k] = b->second;
  }
  if (lost) compact();
  sort_by_elements();
  ++version_;
  return lost;
}

void BondTable::sort_by_elements() {
  const std::size_t n = size();
  auto key = [&](std::size_t k) {
    const std::uint64_t lo = std::min(i[k], j[k]), hi = std::max(i[k], j[k]);
    return (lo << 32) | hi;
  };
  bool sorted = true;
  for (std::size_t k = 1; k < n && sorted; ++k) sorted = key(k - 1) < key(k);
  if (sorted) return;
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), std::size_t{0});
  // keys are unique (one bond per element pair), so the order is total
  std::sort(perm.begin(), perm.end(),
            [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  auto apply = [&](auto& v) {
    auto old = v;
    for (std::size_t k = 0; k < n; ++k) v[k] = old[perm[k]];
  };
  apply(id_i);
  apply(id_j);
  apply(i);
  apply(j);
  apply(intact);
  for (auto* v : {&width, &thickness, &rest_length, &p1ix, &p1iy, &p2ix, &p2iy, &p1jx, &p1jy, &p2jx,
                  &p2jy, &chi1, &chi2})
    apply(*v);
  lookup_stale_ = true;  // the id lookup is rebuilt on the next find()
  ++version_;
}

BondTable BondTable::subset(const std::vector<std::uint32_t>& keep,
                            const std::vector<std::int64_t>& local_of, BondTable* spare) const {
  BondTable t;
  const std::size_t n = keep.size();
  namespace wp = window_pack;
  if (spare) {
    wp::recycle(t.id_i, spare->id_i);
    wp::recycle(t.id_j, spare->id_j);
    wp::recycle(t.intact, spare->intact);
    wp::recycle(t.i, spare->i);
    wp::recycle(t.j, spare->j);
    for (auto [d, s] : {std::pair{&t.width, &spare->width},
                        {&t.thickness, &spare->thickness},
                        {&t.rest_length, &spare->rest_length},
                        {&t.p1ix, &spare->p1ix},
                        {&t.p1iy, &spare->p1iy},
                        {&t.p2ix, &spare->p2ix},
                        {&t.p2iy, &spare->p2iy},
                        {&t.p1jx, &spare->p1jx},
                        {&t.p1jy, &spare->p1jy},
                        {&t.p2jx, &spare->p2jx},
                        {&t.p2jy, &spare->p2jy},
                        {&t.chi1, &spare->chi1},
                        {&t.chi2, &spare->chi2}})
      wp::recycle(*d, *s);
  }
  wp::gather(id_i, keep, t.id_i);
  wp::gather(id_j, keep, t.id_j);
  wp::gather(intact, keep, t.intact);
  const std::vector<double>* src[] = {&width, &thickness, &rest_length, &p1ix, &p1iy, &p2ix, &p2iy,
                                      &p1jx,  &p1jy,      &p2jx,        &p2jy, &chi1, &chi2};
  std::vector<double>* dst[] = {&t.width, &t.thickness, &t.rest_length, &t.p1ix, &t.p1iy,
                                &t.p2ix,  &t.p2iy,      &t.p1jx,        &t.p1jy, &t.p2jx,
                                &t.p2jy,  &t.chi1,      &t.chi2};
  for (std::size_t a = 0; a < std::size(src); ++a) wp::gather(*src[a], keep, *dst[a]);
  t.i.resize(n);
  t.j.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    t.i[k] = static_cast<std::uint32_t>(local_of[i[keep[k]]]);
    t.j[k] = static_cast<std::uint32_t>(local_of[j[keep[k]]]);
  }
  t.lookup_stale_ = true;  // built on the first find(): a window's copy rarely needs it
  return t;
}

void BondTable::compact() {
  std::size_t w = 0;
  for (std::size_t k = 0; k < size(); ++k) {
    if (!intact[k]) continue;
    if (w != k) {
      id_i[w] = id_i[k];
      id_j[w] = id_j[k];
      i[w] = i[k];
      j[w] = j[k];
      for (auto* v : {&width, &thickness, &rest_length, &p1ix, &p1iy, &p2ix, &p2iy, &p1jx, &p1jy,
                      &p2jx, &p2jy, &chi1, &chi2})
        (*v)[w] = (*v)[k];
      intact[w] = 1;
    }
    ++w;
  }
  if (w == size()) return;
  id_i.resize(w);
  id_j.resize(w);
  i.resize(w);
  j.resize(w);
  intact.resize(w);
  for (auto* v : {&width, &thickness, &rest_length, &p1ix, &p1iy, &p2ix, &p2iy, &p1jx, &p1jy, &p2jx,
                  &p2jy, &chi1, &chi2})
    v->resize(w);
  lookup_stale_ = true;  // the id lookup is rebuilt on the next find()
  ++version_;
}

std::int64_t BondTable::find(std::int64_t a, std::int64_t b) const {
  if (lookup_stale_) rebuild_lookup();
  auto it = lookup_.find(IdPair(a, b));
  return it == lookup_.end() ? -1 : static_cast<std::int64_t>(it->second);
}

void BondTable::record(const BondBreakEvent& ev) {
  if (!ev.full) {
    ++counts_.partial;
    return;
  }
  events_.push_back(ev);
  switch (ev.mode) {
    case BondFailureMode::Tension:
      ++counts_.full_tension;
      break;
    case BondFailureMode::Compression:
      ++counts_.full_compression;
      break;
    default:
      ++counts_.full_shear;
      break;
  }
}

std::vector<BondBreakEvent> BondTable::take_events() {
  std::vector<BondBreakEvent> out;
  out.swap(events_);
  return out;
}

void BondTable::clear() {
  *this = BondTable{};
}

}  // namespace floes
