#include "neighbors/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>
#include <sstream>
#include <stdexcept>

#include "contact/window_pack.hpp"
#include "core/error.hpp"

namespace floes {

namespace {

/// One axis of the cell grid: n cells of width h starting at lo; periodic axes tile the domain.
struct Axis {
  double lo = 0, h = 1, length = 0;
  int n = 1;
  bool periodic = false;

  int cell(double x) const {
    double u = (x - lo) / h;
    if (periodic) u -= n * std::floor(u / n);  // fold any image into [0, n)
    const int c = static_cast<int>(u);
    return std::clamp(c, 0, n - 1);
  }
  /// The distinct cells c-1, c, c+1 (wrapped when periodic, clipped when not).
  int stencil(int c, int out[3]) const {
    int m = 0;
    for (int o = -1; o <= 1; ++o) {
      int d = c + o;
      if (periodic) {
        d = (d + n) % n;
      } else if (d < 0 || d >= n) {
        continue;
      }
      bool seen = false;
      for (int q = 0; q < m; ++q) seen = seen || out[q] == d;
      if (!seen) out[m++] = d;
    }
    return m;
  }
};

Axis make_axis(bool periodic, double dmin, double dmax, std::span<const double> pos, double width) {
  Axis a;
  a.periodic = periodic;
  if (periodic) {
    a.lo = dmin;
    a.length = dmax - dmin;
  } else {
    const auto [mn, mx] = std::minmax_element(pos.begin(), pos.end());
    a.lo = *mn;
    a.length = *mx - *mn;
  }
  a.n = std::max(1, static_cast<int>(std::floor(a.length / width)));
  a.h = a.length > 0 ? a.length / a.n : 1.0;
  return a;
}

std::uint64_t spread_bits(std::uint32_t v) {
  std::uint64_t x = v;
  x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
  x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
  x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
  x = (x | (x << 2)) & 0x3333333333333333ull;
  x = (x | (x << 1)) & 0x5555555555555555ull;
  return x;
}

}  // namespace

NeighborList::NeighborList(NeighborParams params) : params_(params) {
  if (!(params_.skin > 0)) {
    std::ostringstream msg;
    msg << "neighbor skin must be > 0 m (got " << params_.skin
        << "); set the Verlet skin to a fraction of the element radius";
    throw ConfigError(msg.str());
  }
}

const std::vector<std::size_t>& NeighborList::build(ElementStore& e, const Domain& domain,
                                                    const PairSearchSplit* split) {
  const std::size_t n = e.size();
  pairs_.clear();
  perm_.resize(n);
  std::iota(perm_.begin(), perm_.end(), std::size_t{0});
  x0_.clear();
  y0_.clear();
  built_ = true;
  bound_ = 0.0;
  ++builds_;
  if (n == 0) return perm_;

  // Periodic positions are wrapped here, and only here: the image shifts stored with the
  // pairs stay valid until the next build only if no position jumps by a period in between.
  if (domain.periodic_x || domain.periodic_y) {
    for (std::size_t k = 0; k < n; ++k) domain.wrap_position(e.x[k], e.y[k]);
  }

  // Cells at least as wide as the largest cutoff 2 r_max + skin; at most ~4 N cells.
  const double r_max = *std::max_element(e.radius.begin(), e.radius.end());
  const double cut_max = 2.0 * r_max + params_.skin;
  auto check_period = [&](bool periodic, double length, const char* axis) {
    if (periodic && !(length > 2.0 * cut_max)) {
      std::ostringstream msg;
      msg << "periodic domain length in " << axis << " (" << length
          << " m) must exceed twice the largest neighbor cutoff 2 (2 r_max + skin) = "
          << 2.0 * cut_max << " m; enlarge the domain or reduce the skin / element radius";
      throw ConfigError(msg.str());
    }
  };
  check_period(domain.periodic_x, domain.length_x(), "x");
  check_period(domain.periodic_y, domain.length_y(), "y");
  double width = cut_max;
  {
    Axis ax = make_axis(domain.periodic_x, domain.xmin, domain.xmax, e.x, width);
    Axis ay = make_axis(domain.periodic_y, domain.ymin, domain.ymax, e.y, width);
    const double cap = 4.0 * static_cast<double>(n) + 16.0;
    const double cells = static_cast<double>(ax.n) * static_cast<double>(ay.n);
    if (cells > cap) width *= std::sqrt(cells / cap);
  }
  const Axis ax = make_axis(domain.periodic_x, domain.xmin, domain.xmax, e.x, width);
  const Axis ay = make_axis(domain.periodic_y, domain.ymin, domain.ymax, e.y, width);
  const std::size_t ncell = static_cast<std::size_t>(ax.n) * static_cast<std::size_t>(ay.n);

  std::vector<std::uint32_t> cell(n);
  for (std::size_t k = 0; k < n; ++k) {
    cell[k] = static_cast<std::uint32_t>(ay.cell(e.y[k]) * ax.n + ax.cell(e.x[k]));
  }

  // Morton order of the cells; ties keep the old order (stable).
  if (params_.reorder) {
    std::vector<std::uint64_t> key(n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t cx = cell[k] % static_cast<std::uint32_t>(ax.n);
      const std::uint32_t cy = cell[k] / static_cast<std::uint32_t>(ax.n);
      key[k] = spread_bits(cx) | (spread_bits(cy) << 1);
    }
    std::stable_sort(perm_.begin(), perm_.end(),
                     [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    e.reorder(perm_);
    std::vector<std::uint32_t> c2(n);
    for (std::size_t k = 0; k < n; ++k) c2[k] = cell[perm_[k]];
    cell.swap(c2);
  }

  // Counting sort of elements by cell.
  std::vector<std::uint32_t> start(ncell + 1, 0), members(n);
  for (std::size_t k = 0; k < n; ++k) ++start[cell[k] + 1];
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < n; ++k) members[fill[cell[k]]++] = static_cast<std::uint32_t>(k);
  }

  // Candidate pairs a < b (local index) within r_a + r_b + skin at the nearest image. The
  // partners of each a are collected from its stencil cells, then sorted by b, so the pairs
  // come out sorted by (a, b).
  const bool periodic = domain.periodic_x || domain.periodic_y;
  const bool per_x = domain.periodic_x, per_y = domain.periodic_y;
  const double lx = domain.length_x(), ly = domain.length_y();
  const double half_lx = 0.5 * lx, half_ly = 0.5 * ly;
  const double skin = params_.skin;
  const double* __restrict px = e.x.data();
  const double* __restrict py = e.y.data();
  const double* __restrict pr = e.radius.data();
  const std::uint8_t* __restrict pk = e.kind.data();
  const std::uint32_t* __restrict pm = members.data();
  const std::uint32_t* __restrict ps = start.data();
  // The image shift along a periodic axis: -L nearbyint(d / L), without the division. The
  // positions are wrapped, so |d| <= L and nearbyint(d / L) is -1, 0 or 1 (the zero carries
  // the sign of d, as nearbyint's does; a pair at exactly half a period is beyond any cutoff).
  auto image = [](double dd, double len, double half) {
    const double q = dd > half ? 1.0 : (dd < -half ? -1.0 : std::copysign(0.0, dd));
    return -len * q;
  };
  struct Partner {
    std::uint32_t b;
    double shx, shy;
  };
  std::vector<Partner> found;
  found.reserve(64);
  // This rank's block of the elements i (all of them without a split): the pairs come out
  // sorted by i, so the blocks' pairs in rank order are the whole list.
  const bool shared = split != nullptr;
  const std::size_t a_lo = shared ? split->begin : 0, a_hi = shared ? split->end : n;
  if (a_lo > a_hi || a_hi > n)
    throw std::logic_error("NeighborList: the split search's block is not within the elements");
  std::vector<std::uint32_t> pa, pb;
  std::vector<double> psx, psy;
  pa.reserve(3 * (a_hi - a_lo));
  pb.reserve(3 * (a_hi - a_lo));
  if (periodic) {
    psx.reserve(3 * (a_hi - a_lo));
    psy.reserve(3 * (a_hi - a_lo));
  }
  const std::uint8_t fixed = static_cast<std::uint8_t>(ElementKind::Fixed);
  for (std::size_t a = a_lo; a < a_hi; ++a) {
    const int cx = static_cast<int>(cell[a] % static_cast<std::uint32_t>(ax.n));
    const int cy = static_cast<int>(cell[a] / static_cast<std::uint32_t>(ax.n));
    int sx[3], sy[3];
    const int mx = ax.stencil(cx, sx), my = ay.stencil(cy, sy);
    const double xa = px[a], ya = py[a], ra = pr[a];
    const bool fa = pk[a] == fixed;
    found.clear();
    for (int qy = 0; qy < my; ++qy) {
      for (int qx = 0; qx < mx; ++qx) {
        const std::size_t c = static_cast<std::size_t>(sy[qy]) * ax.n + sx[qx];
        for (std::uint32_t m = ps[c]; m < ps[c + 1]; ++m) {
          const std::uint32_t b = pm[m];
          if (b <= a) continue;
          if (fa && pk[b] == fixed) continue;
          double dx = px[b] - xa, dy = py[b] - ya;
          const double shx = per_x ? image(dx, lx, half_lx) : 0.0;
          const double shy = per_y ? image(dy, ly, half_ly) : 0.0;
          dx += shx;
          dy += shy;
          const double cut = ra + pr[b] + skin;  // same expression as brute_force_pairs
          if (dx * dx + dy * dy >= cut * cut) continue;
          found.push_back({b, shx, shy});
        }
      }
    }
    // Insertion sort by b (a handful of partners).
    for (std::size_t q = 1; q < found.size(); ++q) {
      const Partner v = found[q];
      std::size_t r = q;
      for (; r > 0 && found[r - 1].b > v.b; --r) found[r] = found[r - 1];
      found[r] = v;
    }
    for (const Partner& f : found) {
      pa.push_back(static_cast<std::uint32_t>(a));
      pb.push_back(f.b);
      if (periodic) {
        psx.push_back(f.shx);
        psy.push_back(f.shy);
      }
    }
  }

  if (shared) gather_search(*split, periodic, pa, pb, psx, psy);

  // Order: the unshifted pairs, then the shifted ones, each part keeping the (i, j) order of
  // the search (a stable partition). Every pair has i < j (local index) by construction.
  const std::size_t np = pa.size();
  auto shifted = [&](std::size_t k) { return periodic && (psx[k] != 0.0 || psy[k] != 0.0); };
  std::size_t n_unshifted = 0;
  for (std::size_t k = 0; k < np; ++k) n_unshifted += !shifted(k);
  pairs_.shifted_begin = n_unshifted;
  pairs_.i.resize(np);
  pairs_.j.resize(np);
  if (periodic) {
    pairs_.shift_x.resize(np);
    pairs_.shift_y.resize(np);
  }
  std::size_t q0 = 0, q1 = n_unshifted;
  for (std::size_t k = 0; k < np; ++k) {
    const std::size_t q = shifted(k) ? q1++ : q0++;
    pairs_.i[q] = pa[k];
    pairs_.j[q] = pb[k];
    if (periodic) {
      pairs_.shift_x[q] = psx[k];
      pairs_.shift_y[q] = psy[k];
    }
  }

  x0_.assign(e.x.begin(), e.x.end());
  y0_.assign(e.y.begin(), e.y.end());
  return perm_;
}

void NeighborList::gather_search(const PairSearchSplit& split, bool periodic,
                                 std::vector<std::uint32_t>& pa, std::vector<std::uint32_t>& pb,
                                 std::vector<double>& psx, std::vector<double>& psy) {
  namespace wp = window_pack;
  // Per rank: i, j and (periodic) the image shifts of its pairs.
  search_mine_.clear();
  wp::put_vector(search_mine_, pa);
  wp::put_vector(search_mine_, pb);
  if (periodic) {
    wp::put_vector(search_mine_, psx);
    wp::put_vector(search_mine_, psy);
  }
  std::vector<std::size_t> bytes;
  split.concat(search_mine_, search_all_, bytes);
  pa.clear();
  pb.clear();
  psx.clear();
  psy.clear();
  for (std::size_t at = 0, r = 0; r < bytes.size(); at += bytes[r], ++r) {
    wp::Reader in(std::span<const char>(search_all_.data() + at, bytes[r]));
    in.append_vector(pa);
    in.append_vector(pb);
    if (periodic) {
      in.append_vector(psx);
      in.append_vector(psy);
    }
    if (!in.done() || pb.size() != pa.size() || (periodic && psx.size() != pa.size()))
      throw std::logic_error("NeighborList: a rank's pair search does not match its size");
  }
}

bool NeighborList::needs_rebuild(const ElementStore& e, const Domain& domain,
                                 double step_displacement,
                                 const std::vector<std::uint32_t>& full_index, std::size_t begin,
                                 std::size_t end, const std::function<double(double)>& global_max) {
  if (!built_) return true;
  bound_ += step_displacement;
  if (bound_ <= 0.5 * params_.skin) return false;
  double worst = 0.0;
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t f = full_index[k];
    double dx = e.x[k] - x0_[f], dy = e.y[k] - y0_[f];
    if (domain.periodic_x) dx = domain.wrap_dx(dx);
    if (domain.periodic_y) dy = domain.wrap_dy(dy);
    worst = std::max(worst, dx * dx + dy * dy);
  }
  bound_ = std::sqrt(global_max(worst));
  return bound_ > 0.5 * params_.skin;
}

double NeighborList::max_displacement2(const ElementStore& e, const Domain& domain) const {
  const std::size_t n = e.size();
  const double* x = e.x.data();
  const double* y = e.y.data();
  const double* x0 = x0_.data();
  const double* y0 = y0_.data();
  double worst = 0.0;
  if (!domain.periodic_x && !domain.periodic_y) {
    for (std::size_t k = 0; k < n; ++k) {
      const double dx = x[k] - x0[k], dy = y[k] - y0[k];
      worst = std::max(worst, dx * dx + dy * dy);
    }
  } else {
    for (std::size_t k = 0; k < n; ++k) {
      const double dx = domain.wrap_dx(x[k] - x0[k]), dy = domain.wrap_dy(y[k] - y0[k]);
      worst = std::max(worst, dx * dx + dy * dy);
    }
  }
  return worst;
}

bool NeighborList::needs_rebuild(const ElementStore& e, const Domain& domain) const {
  if (!built_ || e.size() != x0_.size()) return true;
  return max_displacement2(e, domain) > 0.25 * params_.skin * params_.skin;
}

bool NeighborList::needs_rebuild(const ElementStore& e, const Domain& domain,
                                 double step_displacement) {
  if (!built_ || e.size() != x0_.size()) return true;
  bound_ += step_displacement;
  if (bound_ <= 0.5 * params_.skin) return false;
  // The bound is spent: measure, and restart the bound from the true largest displacement.
  bound_ = std::sqrt(max_displacement2(e, domain));
  return bound_ > 0.5 * params_.skin;
}

std::vector<std::pair<std::int64_t, std::int64_t>> brute_force_pairs(const ElementStore& e,
                                                                     const Domain& domain,
                                                                     double skin) {
  std::vector<std::pair<std::int64_t, std::int64_t>> out;
  const std::uint8_t fixed = static_cast<std::uint8_t>(ElementKind::Fixed);
  for (std::size_t a = 0; a < e.size(); ++a) {
    for (std::size_t b = a + 1; b < e.size(); ++b) {
      if (e.kind[a] == fixed && e.kind[b] == fixed) continue;
      const double dx = domain.wrap_dx(e.x[b] - e.x[a]);
      const double dy = domain.wrap_dy(e.y[b] - e.y[a]);
      const double cut = e.radius[a] + e.radius[b] + skin;
      if (dx * dx + dy * dy < cut * cut) {
        out.emplace_back(std::min(e.id[a], e.id[b]), std::max(e.id[a], e.id[b]));
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace floes
