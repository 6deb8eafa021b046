#include "elements/packing.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>

#include "core/config.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "elements/element_file.hpp"

namespace floes {

namespace {

constexpr double kPi = constants::kPi;
// Lattice counts round up when a length is a whole number of spacings to within round-off.
constexpr double kLatticeSlack = 1e-9;
// Random packing: overlapping pairs are pushed apart to a gap of kPushMargin overlap
// tolerances (at most kPushMarginMax radius_min), so that touching pairs do not re-overlap
// at once; this speeds the relaxation several-fold.
constexpr double kPushMargin = 5.0;
constexpr double kPushMarginMax = 0.01;
// Random packing: extra positions tried per disc during random sequential addition.
constexpr int kAdditionAttempts = 30;

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t v, int k) {
  return (v << k) | (v >> (64 - k));
}

/// The box to fill and which of its directions wrap.
struct FillBox {
  double x0, x1, y0, y1;
  bool px, py;  // periodic (the box spans the whole periodic direction)
  double lx() const { return x1 - x0; }
  double ly() const { return y1 - y0; }
};

FillBox fill_box(const Domain& d, const Placement& p) {
  FillBox b{d.xmin, d.xmax, d.ymin, d.ymax, d.periodic_x, d.periodic_y};
  if (p.box) {
    const Rect& q = *p.box;
    if (!(q.xmin < q.xmax) || !(q.ymin < q.ymax)) {
      throw InputError("packing box [" + std::to_string(q.xmin) + ", " + std::to_string(q.xmax) +
                       "] x [" + std::to_string(q.ymin) + ", " + std::to_string(q.ymax) +
                       "] m is empty");
    }
    b.x0 = std::max(q.xmin, d.xmin);
    b.x1 = std::min(q.xmax, d.xmax);
    b.y0 = std::max(q.ymin, d.ymin);
    b.y1 = std::min(q.ymax, d.ymax);
    if (!(b.x0 < b.x1) || !(b.y0 < b.y1)) throw InputError("packing box lies outside the domain");
    b.px = d.periodic_x && b.x0 == d.xmin && b.x1 == d.xmax;
    b.py = d.periodic_y && b.y0 == d.ymin && b.y1 == d.ymax;
  }
  return b;
}

/// Uniform cell list over a box for discs with pair cutoff `cutoff`; along periodic
/// directions pairs use the minimum image (the box must be at least 2 cutoff long).
class CellList {
 public:
  CellList(const FillBox& b, double cutoff) : b_(b) {
    const auto count = [](double length, double c, bool periodic, const char* axis) {
      if (periodic && length < 2 * c) {
        throw InputError(std::string("packing: the periodic ") + axis + " length " +
                         std::to_string(length) + " m is shorter than two disc diameters (" +
                         std::to_string(2 * c) + " m); enlarge the domain or use smaller discs");
      }
      return static_cast<int>(std::clamp(std::floor(length / c), 1.0, 65536.0));
    };
    nx_ = count(b.lx(), cutoff, b.px, "x");
    ny_ = count(b.ly(), cutoff, b.py, "y");
    hx_ = b.lx() / nx_;
    hy_ = b.ly() / ny_;
  }

  void build(const std::vector<double>& x, const std::vector<double>& y) {
    const std::size_t n = x.size();
    const std::size_t nc = static_cast<std::size_t>(nx_) * ny_;
    cell_.resize(n);
    start_.assign(nc + 1, 0);
    for (std::size_t k = 0; k < n; ++k) {
      cell_[k] = cell_of(x[k], y[k]);
      ++start_[cell_[k] + 1];
    }
    for (std::size_t c = 0; c < nc; ++c) start_[c + 1] += start_[c];
    items_.resize(n);
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t k = 0; k < n; ++k) items_[fill[cell_[k]]++] = k;
  }

  std::size_t cell_of(double px, double py) const {
    const int i = std::clamp(static_cast<int>(std::floor((px - b_.x0) / hx_)), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>(std::floor((py - b_.y0) / hy_)), 0, ny_ - 1);
    return static_cast<std::size_t>(j) * nx_ + i;
  }

  double dx(double d) const { return b_.px ? d - b_.lx() * std::nearbyint(d / b_.lx()) : d; }
  double dy(double d) const { return b_.py ? d - b_.ly() * std::nearbyint(d / b_.ly()) : d; }

  /// The distinct cells around (and including) cell c.
  int neighbours(std::size_t c, std::size_t out[9]) const {
    const int ci = static_cast<int>(c % nx_), cj = static_cast<int>(c / nx_);
    int n = 0;
    for (int b = -1; b <= 1; ++b) {
      int j = cj + b;
      if (b_.py) {
        j = (j + ny_) % ny_;
      } else if (j < 0 || j >= ny_) {
        continue;
      }
      for (int a = -1; a <= 1; ++a) {
        int i = ci + a;
        if (b_.px) {
          i = (i + nx_) % nx_;
        } else if (i < 0 || i >= nx_) {
          continue;
        }
        const std::size_t q = static_cast<std::size_t>(j) * nx_ + i;
        if (std::find(out, out + n, q) == out + n) out[n++] = q;
      }
    }
    return n;
  }

  /// f(k, dx, dy) for every disc k in the cells around point (px, py); d = x_k - p.
  template <class F>
  void for_each_near(double px, double py, const std::vector<double>& x,
                     const std::vector<double>& y, F&& f) const {
    std::size_t cells[9];
    const int nn = neighbours(cell_of(px, py), cells);
    for (int q = 0; q < nn; ++q) {
      for (std::size_t m = start_[cells[q]]; m < start_[cells[q] + 1]; ++m) {
        const std::size_t k = items_[m];
        f(k, dx(x[k] - px), dy(y[k] - py));
      }
    }
  }

  /// Incremental use: start empty, insert discs one by one, query the inserted ones.
  void start_incremental(std::size_t capacity) {
    head_.assign(static_cast<std::size_t>(nx_) * ny_, kNone);
    next_.assign(capacity, kNone);
  }
  void insert(std::size_t k, double px, double py) {
    const std::size_t c = cell_of(px, py);
    next_[k] = head_[c];
    head_[c] = k;
  }
  /// f(k, dx, dy) for every inserted disc k in the cells around (px, py); d = x_k - p.
  template <class F>
  void for_each_inserted_near(double px, double py, const std::vector<double>& x,
                              const std::vector<double>& y, F&& f) const {
    std::size_t cells[9];
    const int nn = neighbours(cell_of(px, py), cells);
    for (int q = 0; q < nn; ++q) {
      for (std::size_t k = head_[cells[q]]; k != kNone; k = next_[k]) {
        f(k, dx(x[k] - px), dy(y[k] - py));
      }
    }
  }

  /// f(i, j, dx, dy) once for every pair i < j in neighbouring cells; d = x_j - x_i.
  template <class F>
  void for_each_pair(const std::vector<double>& x, const std::vector<double>& y, F&& f) const {
    const std::size_t nc = static_cast<std::size_t>(nx_) * ny_;
    std::size_t cells[9];
    for (std::size_t c = 0; c < nc; ++c) {
      if (start_[c] == start_[c + 1]) continue;
      const int nn = neighbours(c, cells);
      for (std::size_t mi = start_[c]; mi < start_[c + 1]; ++mi) {
        const std::size_t i = items_[mi];
        for (int q = 0; q < nn; ++q) {
          for (std::size_t mj = start_[cells[q]]; mj < start_[cells[q] + 1]; ++mj) {
            const std::size_t j = items_[mj];
            if (j <= i) continue;
            f(i, j, dx(x[j] - x[i]), dy(y[j] - y[i]));
          }
        }
      }
    }
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  FillBox b_;
  int nx_ = 1, ny_ = 1;
  double hx_ = 1, hy_ = 1;
  std::vector<std::size_t> cell_, start_, items_;
  std::vector<std::size_t> head_, next_;
};

/// Admission tests shared by the packings: inside the box (closed directions), in the ocean,
/// clear of existing elements.
class Admission {
 public:
  Admission(const Domain& d, const FillBox& b, const Placement& p, double rmax)
      : d_(d), b_(b), p_(p) {
    build_land(rmax);
    if (p.existing && p.existing->size() > 0) {
      double remax = 0;
      for (double v : p.existing->r) remax = std::max(remax, v);
      // Existing elements may sit anywhere in the domain; index them over the whole domain.
      FillBox whole{d.xmin, d.xmax, d.ymin, d.ymax, d.periodic_x, d.periodic_y};
      existing_ = std::make_unique<CellList>(whole, rmax + remax);
      ex_.resize(p.existing->size());
      ey_.resize(p.existing->size());
      for (std::size_t k = 0; k < p.existing->size(); ++k) {
        double px = p.existing->x[k], py = p.existing->y[k];
        d.wrap_position(px, py);
        ex_[k] = px;
        ey_[k] = py;
      }
      existing_->build(ex_, ey_);
    }
  }

  bool in_box(double px, double py, double r) const {
    if (!b_.px && (px - r < b_.x0 || px + r > b_.x1)) return false;
    if (!b_.py && (py - r < b_.y0 || py + r > b_.y1)) return false;
    return true;
  }

  bool ocean_at(double px, double py) const {
    d_.wrap_position(px, py);
    return p_.ocean(px, py);
  }

  bool in_ocean(double px, double py, double r) const {
    if (!land_.empty() && meets_land(px, py, p_.whole_disc_in_ocean ? r : 0.0)) return false;
    if (!p_.ocean) return true;
    if (!ocean_at(px, py)) return false;
    if (!p_.whole_disc_in_ocean) return true;
    static const double c = std::sqrt(0.5);
    const double ox[8] = {1, c, 0, -c, -1, -c, 0, c};
    const double oy[8] = {0, c, 1, c, 0, -c, -1, -c};
    for (int k = 0; k < 8; ++k) {
      if (!ocean_at(px + r * ox[k], py + r * oy[k])) return false;
    }
    return true;
  }

  /// Largest overlap with an existing element and the push (away from it) that removes it.
  double existing_overlap(double px, double py, double r, double& push_x, double& push_y) const {
    push_x = push_y = 0;
    if (!existing_) return 0;
    double worst = 0;
    double qx = px, qy = py;
    d_.wrap_position(qx, qy);
    existing_->for_each_near(qx, qy, ex_, ey_, [&](std::size_t k, double ddx, double ddy) {
      const double dist = std::hypot(ddx, ddy);
      const double ov = r + p_.existing->r[k] - dist;
      if (ov <= 0) return;
      worst = std::max(worst, ov);
      if (dist > 0) {
        push_x -= ov * ddx / dist;
        push_y -= ov * ddy / dist;
      } else {
        push_x += ov;
      }
    });
    return worst;
  }

  /// True when the disc (centre wrapped into the domain, radius r >= 0) meets a land
  /// rectangle: distance from the centre to the rectangle < r (or centre inside it).
  bool meets_land(double px, double py, double r) const {
    d_.wrap_position(px, py);
    const std::size_t c = land_bin(px, py);
    const double lx = d_.length_x(), ly = d_.length_y();
    for (std::size_t m = land_start_[c]; m < land_start_[c + 1]; ++m) {
      const Rect& q = land_[land_items_[m]];
      double best = std::numeric_limits<double>::infinity();
      for (int sx = -1; sx <= 1; ++sx) {
        if (sx != 0 && !d_.periodic_x) continue;
        for (int sy = -1; sy <= 1; ++sy) {
          if (sy != 0 && !d_.periodic_y) continue;
          const double qx = px + sx * lx, qy = py + sy * ly;
          if (qx >= q.xmin && qx < q.xmax && qy >= q.ymin && qy < q.ymax) return true;
          const double gx = std::max({q.xmin - qx, 0.0, qx - q.xmax});
          const double gy = std::max({q.ymin - qy, 0.0, qy - q.ymax});
          best = std::min(best, gx * gx + gy * gy);
        }
      }
      if (best < r * r) return true;
    }
    return false;
  }

  void wrap(double& px, double& py) const {
    if (b_.px) px = b_.x0 + (px - b_.x0) - b_.lx() * std::floor((px - b_.x0) / b_.lx());
    if (b_.py) py = b_.y0 + (py - b_.y0) - b_.ly() * std::floor((py - b_.y0) / b_.ly());
  }

  /// Clamp a centre into the box along closed directions.
  void clamp_box(double& px, double& py, double r) const {
    if (!b_.px) px = std::clamp(px, b_.x0 + r, std::max(b_.x0 + r, b_.x1 - r));
    if (!b_.py) py = std::clamp(py, b_.y0 + r, std::max(b_.y0 + r, b_.y1 - r));
  }

 private:
  /// Bin the land rectangles (clipped to the domain), each into every bin within rmax.
  void build_land(double rmax) {
    for (const Rect& q : p_.land) {
      const Rect c{std::max(q.xmin, d_.xmin), std::min(q.xmax, d_.xmax), std::max(q.ymin, d_.ymin),
                   std::min(q.ymax, d_.ymax)};
      if (c.xmin < c.xmax && c.ymin < c.ymax) land_.push_back(c);
    }
    if (land_.empty()) return;
    double w = 0, h = 0;
    for (const Rect& q : land_) {
      w += q.xmax - q.xmin;
      h += q.ymax - q.ymin;
    }
    w = std::max(w / land_.size(), 2 * rmax);
    h = std::max(h / land_.size(), 2 * rmax);
    lnx_ = static_cast<int>(std::clamp(std::floor(d_.length_x() / w), 1.0, 2048.0));
    lny_ = static_cast<int>(std::clamp(std::floor(d_.length_y() / h), 1.0, 2048.0));
    lhx_ = d_.length_x() / lnx_;
    lhy_ = d_.length_y() / lny_;
    std::vector<std::vector<std::uint32_t>> lists(static_cast<std::size_t>(lnx_) * lny_);
    const auto span = [](double lo, double hi, double origin, double step, int n, bool periodic,
                         std::vector<int>& out) {
      out.clear();
      int a = static_cast<int>(std::floor((lo - origin) / step));
      int b = static_cast<int>(std::floor((hi - origin) / step));
      if (periodic) {
        if (b - a + 1 >= n) {
          a = 0;
          b = n - 1;
        }
        for (int k = a; k <= b; ++k) out.push_back(((k % n) + n) % n);
      } else {
        for (int k = std::max(a, 0); k <= std::min(b, n - 1); ++k) out.push_back(k);
      }
    };
    std::vector<int> is, js;
    for (std::size_t k = 0; k < land_.size(); ++k) {
      const Rect& q = land_[k];
      span(q.xmin - rmax, q.xmax + rmax, d_.xmin, lhx_, lnx_, d_.periodic_x, is);
      span(q.ymin - rmax, q.ymax + rmax, d_.ymin, lhy_, lny_, d_.periodic_y, js);
      for (int j : js)
        for (int i : is)
          lists[static_cast<std::size_t>(j) * lnx_ + i].push_back(static_cast<std::uint32_t>(k));
    }
    land_start_.assign(lists.size() + 1, 0);
    for (std::size_t c = 0; c < lists.size(); ++c) {
      land_start_[c + 1] = land_start_[c] + lists[c].size();
    }
    for (const auto& l : lists) land_items_.insert(land_items_.end(), l.begin(), l.end());
  }

  std::size_t land_bin(double px, double py) const {
    const int i = std::clamp(static_cast<int>(std::floor((px - d_.xmin) / lhx_)), 0, lnx_ - 1);
    const int j = std::clamp(static_cast<int>(std::floor((py - d_.ymin) / lhy_)), 0, lny_ - 1);
    return static_cast<std::size_t>(j) * lnx_ + i;
  }

  const Domain& d_;
  FillBox b_;
  const Placement& p_;
  std::vector<Rect> land_;
  int lnx_ = 1, lny_ = 1;
  double lhx_ = 1, lhy_ = 1;
  std::vector<std::size_t> land_start_;
  std::vector<std::uint32_t> land_items_;
  std::unique_ptr<CellList> existing_;
  std::vector<double> ex_, ey_;
};

}  // namespace

Rng::Rng(std::uint64_t seed) {
  std::uint64_t st = seed;
  for (auto& w : s_) w = splitmix64(st);
}

std::uint64_t Rng::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

Packing hexagonal_packing(const Domain& domain, const HexagonalParams& params,
                          const Placement& placement) {
  const double r = params.radius;
  if (!(r > 0) || !std::isfinite(r)) {
    throw InputError("hexagonal packing: radius " + std::to_string(r) + " m must be positive");
  }
  const FillBox b = fill_box(domain, placement);
  Admission admit(domain, b, placement, r);
  const double dy = std::sqrt(3.0) * r;
  // Rows: closed -> as many as fit, the block centred between the sides; periodic -> an
  // even number of rows from the side.
  long nrows;
  double y_first;
  if (b.py) {
    nrows = static_cast<long>(std::floor(b.ly() / dy + kLatticeSlack));
    if (nrows % 2 == 1) --nrows;
    y_first = b.y0 + 0.5 * dy;
  } else {
    nrows = b.ly() >= 2 * r
                ? static_cast<long>(std::floor((b.ly() - 2 * r) / dy + kLatticeSlack)) + 1
                : 0;
    const double height = nrows > 0 ? 2 * r + static_cast<double>(nrows - 1) * dy : 0.0;
    y_first = b.y0 + r + std::max(0.0, 0.5 * (b.ly() - height));
  }
  // Columns of the unshifted (even) and shifted (odd) rows; closed -> centred.
  const auto columns = [&](double shift) -> long {
    if (b.px) return static_cast<long>(std::floor(b.lx() / (2 * r) + kLatticeSlack));
    const double avail = b.lx() - 2 * r - shift;
    return avail >= 0 ? static_cast<long>(std::floor(avail / (2 * r) + kLatticeSlack)) + 1 : 0;
  };
  const long ncol_even = columns(0.0), ncol_odd = nrows > 1 ? columns(r) : 0;
  double x_origin = b.x0 + 0.5 * r;  // periodic: from the side
  if (!b.px) {
    const double width = std::max(2 * r * static_cast<double>(ncol_even),
                                  ncol_odd > 0 ? r + 2 * r * static_cast<double>(ncol_odd) : 0.0);
    x_origin = b.x0 + r + std::max(0.0, 0.5 * (b.lx() - width));
  }
  Packing out;
  for (long row = 0; row < nrows; ++row) {
    const double yc = y_first + static_cast<double>(row) * dy;
    const bool odd = row % 2 == 1;
    const long ncol = odd ? ncol_odd : ncol_even;
    const double x_first = x_origin + (odd ? r : 0.0);
    for (long col = 0; col < ncol; ++col) {
      double xc = x_first + 2.0 * r * static_cast<double>(col);
      double yy = yc;
      admit.wrap(xc, yy);
      if (!admit.in_ocean(xc, yy, r)) continue;
      double px_, py_;
      if (admit.existing_overlap(xc, yy, r, px_, py_) > 0) continue;
      out.push(xc, yy, r);
    }
  }
  return out;
}

Packing random_packing(const Domain& domain, const RandomPackingParams& p,
                       const Placement& placement, PackingStats* stats_out) {
  if (!(p.radius_min > 0) || !(p.radius_max >= p.radius_min) || !std::isfinite(p.radius_max)) {
    throw InputError("random packing: need 0 < radius_min <= radius_max, got radius_min = " +
                     std::to_string(p.radius_min) +
                     " m, radius_max = " + std::to_string(p.radius_max) + " m");
  }
  if (!(p.area_fraction > 0 && p.area_fraction < 0.9)) {
    throw InputError("random packing: area_fraction " + std::to_string(p.area_fraction) +
                     " must lie in (0, 0.9) (random disc packings jam near 0.84)");
  }
  const FillBox b = fill_box(domain, placement);
  Admission admit(domain, b, placement, p.radius_max);
  PackingStats st;
  Rng rng(p.seed);
  const double a = p.radius_min, c = p.radius_max;
  const double mean_r2 = (a * a + a * c + c * c) / 3.0;  // E[r^2] for r ~ U[a, c]
  const double box_area = b.lx() * b.ly();
  const auto target =
      static_cast<std::size_t>(std::llround(p.area_fraction * box_area / (kPi * mean_r2)));

  Packing out;
  out.x.reserve(target);
  out.y.reserve(target);
  out.r.reserve(target);
  for (std::size_t k = 0; k < target; ++k) {
    // Centres uniform over the box, kept a radius from its closed sides.
    const double rr = rng.uniform(a, c);
    const double ux = rng.uniform(), uy = rng.uniform();
    const double xlo = b.px ? b.x0 : b.x0 + rr, xhi = b.px ? b.x1 : b.x1 - rr;
    const double ylo = b.py ? b.y0 : b.y0 + rr, yhi = b.py ? b.y1 : b.y1 - rr;
    double px = xlo + (xhi - xlo) * ux;
    double py = ylo + (yhi - ylo) * uy;
    ++st.drawn;
    admit.wrap(px, py);
    double qx, qy;
    if (!admit.in_box(px, py, rr) || !admit.in_ocean(px, py, rr) ||
        admit.existing_overlap(px, py, rr, qx, qy) > 0) {
      ++st.rejected;
      continue;
    }
    out.push(px, py, rr);
  }

  const std::size_t n = out.size();
  CellList cells(b, 2 * c);
  // Random sequential addition, largest disc first: each kept disc tries up to
  // kAdditionAttempts more admissible positions and takes the first clear of the discs
  // placed so far (or the one with the least summed overlap). This leaves far less overlap
  // for the relaxation than the plain draws.
  {
    std::vector<std::size_t> by_size(n);
    for (std::size_t k = 0; k < n; ++k) by_size[k] = k;
    std::stable_sort(by_size.begin(), by_size.end(),
                     [&](std::size_t u, std::size_t v) { return out.r[u] > out.r[v]; });
    Packing placed;
    placed.x.reserve(n);
    placed.y.reserve(n);
    placed.r.reserve(n);
    cells.start_incremental(n);
    const auto overlap_sum = [&](double px, double py, double rr) {
      double sum = 0;
      cells.for_each_inserted_near(px, py, placed.x, placed.y,
                                   [&](std::size_t k, double ddx, double ddy) {
                                     const double s2 = rr + placed.r[k];
                                     const double d2 = ddx * ddx + ddy * ddy;
                                     if (d2 < s2 * s2) sum += s2 - std::sqrt(d2);
                                   });
      return sum;
    };
    for (std::size_t k : by_size) {
      const double rr = out.r[k];
      double bx = out.x[k], by = out.y[k];
      double best = overlap_sum(bx, by, rr);
      for (int attempt = 0; attempt < kAdditionAttempts && best > 0; ++attempt) {
        const double ux = rng.uniform(), uy = rng.uniform();
        const double xlo = b.px ? b.x0 : b.x0 + rr, xhi = b.px ? b.x1 : b.x1 - rr;
        const double ylo = b.py ? b.y0 : b.y0 + rr, yhi = b.py ? b.y1 : b.y1 - rr;
        double px = xlo + (xhi - xlo) * ux;
        double py = ylo + (yhi - ylo) * uy;
        admit.wrap(px, py);
        const double ov = overlap_sum(px, py, rr);
        if (ov >= best) continue;
        double qx, qy;
        if (!admit.in_box(px, py, rr) || !admit.in_ocean(px, py, rr) ||
            admit.existing_overlap(px, py, rr, qx, qy) > 0) {
          continue;
        }
        best = ov;
        bx = px;
        by = py;
      }
      cells.insert(placed.size(), bx, by);
      placed.push(bx, by, rr);
    }
    out = std::move(placed);
  }
  // Sort the discs along the cell list once, so neighbours stay near in memory.
  {
    cells.build(out.x, out.y);
    std::vector<std::size_t> idx(n);
    for (std::size_t k = 0; k < n; ++k) idx[k] = k;
    std::vector<std::size_t> key(n);
    for (std::size_t k = 0; k < n; ++k) key[k] = cells.cell_of(out.x[k], out.y[k]);
    std::stable_sort(idx.begin(), idx.end(),
                     [&](std::size_t u, std::size_t v) { return key[u] < key[v]; });
    Packing sorted;
    for (std::size_t k : idx) sorted.push(out.x[k], out.y[k], out.r[k]);
    out = std::move(sorted);
  }

  const double tol = p.overlap_tolerance * a;                             // m
  const double margin = std::min(kPushMargin * tol, kPushMarginMax * a);  // m
  const double max_step = 0.5 * a;  // largest push per pair, m
  std::vector<double> mx(n), my(n);
  // One Gauss–Seidel sweep: overlapping pairs are pushed apart at once (later pairs see the
  // moved centres), then each moved disc is checked against the box, land and ocean, and its
  // move is halved or undone when it fails. Returns the largest overlap met, m.
  auto sweep = [&](bool move) {
    double worst = 0;
    cells.build(out.x, out.y);
    if (move) {
      std::fill(mx.begin(), mx.end(), 0.0);
      std::fill(my.begin(), my.end(), 0.0);
    }
    cells.for_each_pair(out.x, out.y, [&](std::size_t i, std::size_t j, double ddx, double ddy) {
      const double ri = out.r[i], rj = out.r[j];
      const double d2 = ddx * ddx + ddy * ddy;
      const double sum_r = ri + rj;
      if (d2 >= sum_r * sum_r) return;
      const double dist = std::sqrt(d2);
      const double ov = sum_r - dist;
      worst = std::max(worst, ov);
      if (!move) return;
      double nx = 1, ny = 0;
      if (dist > 0) {
        nx = ddx / dist;
        ny = ddy / dist;
      }
      const double push = std::min(ov + margin, max_step);
      const double wi = rj * rj / (ri * ri + rj * rj), wj = 1.0 - wi;
      out.x[i] -= push * wi * nx;
      out.y[i] -= push * wi * ny;
      out.x[j] += push * wj * nx;
      out.y[j] += push * wj * ny;
      mx[i] -= push * wi * nx;
      my[i] -= push * wi * ny;
      mx[j] += push * wj * nx;
      my[j] += push * wj * ny;
    });
    for (std::size_t k = 0; k < n; ++k) {
      double qx, qy;
      const double ov = admit.existing_overlap(out.x[k], out.y[k], out.r[k], qx, qy);
      if (ov <= 0) continue;
      worst = std::max(worst, ov);
      if (!move) continue;
      const double len = std::hypot(qx, qy);
      const double f = std::min(1 + margin / len, max_step / len);
      out.x[k] += qx * f;
      out.y[k] += qy * f;
      mx[k] += qx * f;
      my[k] += qy * f;
    }
    if (!move) return worst;
    for (std::size_t k = 0; k < n; ++k) {
      if (mx[k] == 0 && my[k] == 0) continue;
      const double ox = out.x[k] - mx[k], oy = out.y[k] - my[k];  // before the sweep
      // The whole move; else slide along x or y only (land is made of axis-aligned
      // rectangles, so this slides a disc along a coast); else half or a quarter of it.
      static constexpr double kTries[5][2] = {{1, 1}, {1, 0}, {0, 1}, {0.5, 0.5}, {0.25, 0.25}};
      bool placed = false;
      for (int attempt = 0; attempt < 5 && !placed; ++attempt) {
        double px = ox + kTries[attempt][0] * mx[k], py = oy + kTries[attempt][1] * my[k];
        admit.clamp_box(px, py, out.r[k]);
        admit.wrap(px, py);
        if (admit.in_ocean(px, py, out.r[k])) {
          out.x[k] = px;
          out.y[k] = py;
          placed = true;
        }
      }
      if (!placed) {
        out.x[k] = ox;
        out.y[k] = oy;
      }
    }
    return worst;
  };

  // Sweep until a sweep meets no overlap beyond tolerance; its own small pushes are then
  // checked by a read-only sweep.
  int it = 0;
  double worst = sweep(false);
  while (worst > tol && it < p.max_iterations) {
    ++it;
    if (sweep(true) <= tol) worst = sweep(false);
  }
  st.iterations = it;

  if (worst > tol) {
    // Remove the later disc of every pair still overlapping beyond tolerance, and discs
    // still overlapping an existing element.
    std::vector<char> keep(n, 1);
    cells.build(out.x, out.y);
    cells.for_each_pair(out.x, out.y, [&](std::size_t i, std::size_t j, double ddx, double ddy) {
      if (!keep[i] || !keep[j]) return;
      const double ov = out.r[i] + out.r[j] - std::hypot(ddx, ddy);
      if (ov > tol) keep[j] = 0;
    });
    for (std::size_t k = 0; k < n; ++k) {
      double qx, qy;
      if (keep[k] && admit.existing_overlap(out.x[k], out.y[k], out.r[k], qx, qy) > tol) {
        keep[k] = 0;
      }
    }
    Packing kept;
    for (std::size_t k = 0; k < n; ++k) {
      if (keep[k]) {
        kept.push(out.x[k], out.y[k], out.r[k]);
      } else {
        ++st.removed;
      }
    }
    out = std::move(kept);
  }
  // Final figures.
  double disc_area = 0;
  for (double rr : out.r) disc_area += kPi * rr * rr;
  st.area_fraction = disc_area / box_area;
  {
    CellList fin(b, 2 * c);
    fin.build(out.x, out.y);
    double w = 0;
    fin.for_each_pair(out.x, out.y, [&](std::size_t i, std::size_t j, double ddx, double ddy) {
      w = std::max(w, out.r[i] + out.r[j] - std::hypot(ddx, ddy));
    });
    for (std::size_t k = 0; k < out.size(); ++k) {
      double qx, qy;
      w = std::max(w, admit.existing_overlap(out.x[k], out.y[k], out.r[k], qx, qy));
    }
    st.max_overlap = w / a;
  }
  if (stats_out) *stats_out = st;
  return out;
}

double max_overlap(const Domain& domain, const Packing& packing) {
  if (packing.size() < 2) return 0;
  double rmax = 0;
  for (double v : packing.r) rmax = std::max(rmax, v);
  const FillBox b{domain.xmin, domain.xmax,       domain.ymin,
                  domain.ymax, domain.periodic_x, domain.periodic_y};
  CellList cells(b, 2 * rmax);
  std::vector<double> x = packing.x, y = packing.y;
  for (std::size_t k = 0; k < x.size(); ++k) domain.wrap_position(x[k], y[k]);
  cells.build(x, y);
  double w = 0;
  cells.for_each_pair(x, y, [&](std::size_t i, std::size_t j, double ddx, double ddy) {
    w = std::max(w, packing.r[i] + packing.r[j] - std::hypot(ddx, ddy));
  });
  return w;
}

InitialElements add_elements(ElementStore& store, const Packing& packing,
                             const PowerDiagram& diagram, const IceState& ice,
                             const ElementColumns& col) {
  const std::size_t n = packing.size();
  if (diagram.ocean_area.size() < n) {
    throw std::invalid_argument("add_elements: the power diagram has fewer cells than discs");
  }
  const auto check = [n](const auto& v, const char* name) {
    if (!v.empty() && v.size() != n) {
      throw std::invalid_argument(std::string("add_elements: column ") + name +
                                  " has the wrong length");
    }
  };
  check(col.thickness, "thickness");
  check(col.snow_depth, "snow_depth");
  check(col.vx, "vx");
  check(col.vy, "vy");
  check(col.area, "area");
  check(col.kind, "kind");

  InitialElements res;
  res.first = store.size();
  std::vector<std::size_t> index(n, static_cast<std::size_t>(-1));
  store.reserve(store.size() + n);
  for (std::size_t k = 0; k < n; ++k) {
    const ElementKind kind = col.kind.empty() ? ElementKind::Mobile : col.kind[k];
    double area = col.area.empty() ? diagram.ocean_area[k] : col.area[k];
    if (col.area.empty() && kind == ElementKind::Fixed) area = kPi * packing.r[k] * packing.r[k];
    if (!(area > 0)) {
      ++res.dropped;
      continue;
    }
    const double h = col.thickness.empty() ? ice.thickness : col.thickness[k];
    const double hs = col.snow_depth.empty() ? ice.snow_depth : col.snow_depth[k];
    ElementInit e;
    e.x = packing.x[k];
    e.y = packing.y[k];
    e.vx = col.vx.empty() ? 0.0 : col.vx[k];
    e.vy = col.vy.empty() ? 0.0 : col.vy[k];
    e.radius = packing.r[k];
    e.ice_area = area;
    e.ice_volume = area * h;
    e.snow_volume = area * hs;
    e.kind = kind;
    index[k] = store.add(e);
    ++res.added;
  }
  for (const SharedEdge& s : diagram.edges) {
    if (s.i >= n || s.j >= n) continue;
    const std::size_t a = index[s.i], b = index[s.j];
    if (a == static_cast<std::size_t>(-1) || b == static_cast<std::size_t>(-1)) continue;
    res.edges.push_back({std::min(a, b), std::max(a, b), s.length});
  }
  return res;
}

std::vector<BondEdge> gap_pairs(const Domain& domain, const ElementStore& store, std::size_t first,
                                double gap_tolerance) {
  std::vector<BondEdge> out;
  if (first >= store.size()) return out;
  if (!(gap_tolerance >= 0)) {
    throw std::invalid_argument("gap_pairs: gap_tolerance must not be negative");
  }
  const std::size_t n = store.size() - first;
  std::vector<double> x(n), y(n);
  double rmax = 0;
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = store.x[first + k];
    y[k] = store.y[first + k];
    domain.wrap_position(x[k], y[k]);
    rmax = std::max(rmax, store.radius[first + k]);
  }
  const FillBox b{domain.xmin, domain.xmax,       domain.ymin,
                  domain.ymax, domain.periodic_x, domain.periodic_y};
  CellList cells(b, 2 * rmax + gap_tolerance);
  cells.build(x, y);
  cells.for_each_pair(x, y, [&](std::size_t i, std::size_t j, double ddx, double ddy) {
    const double ri = store.radius[first + i], rj = store.radius[first + j];
    const double reach = ri + rj + gap_tolerance;
    if (ddx * ddx + ddy * ddy > reach * reach) return;
    out.push_back({first + i, first + j, 2 * std::min(ri, rj)});
  });
  std::sort(out.begin(), out.end(), [](const BondEdge& p, const BondEdge& q) {
    return p.i != q.i ? p.i < q.i : p.j < q.j;
  });
  return out;
}

void declare_packing_config(Schema& s) {
  s.add_choice("packing.kind", "hexagonal", {"hexagonal", "random", "file", "lammps", "none"},
               "How the initial elements are made: hexagonal lattice of equal discs, random "
               "polydisperse packing, read from packing.file (element file, or LAMMPS data "
               "file of atom_style sphere with kind lammps), or none");
  s.add_double("packing.radius", 1000.0, "m", 1e-9, {}, "Disc radius of the hexagonal packing");
  s.add_double("packing.radius_min", 800.0, "m", 1e-9, {},
               "Smallest disc radius of the random packing");
  s.add_double("packing.radius_max", 1200.0, "m", 1e-9, {},
               "Largest disc radius of the random packing (radii uniform in [min, max])");
  s.add_int("packing.seed", 1, 0, {}, "Seed of the random packing (same seed, same packing)");
  s.add_double("packing.area_fraction", 0.7, "1", 0.05, 0.85,
               "Random packing: target disc area / box area before overlap removal");
  s.add_double("packing.overlap_tolerance", 1e-3, "1", 1e-12, 0.5,
               "Random packing: largest overlap kept, as a fraction of radius_min");
  s.add_int("packing.max_iterations", 3000, 1, {},
            "Random packing: most overlap-removal sweeps; discs still overlapping are removed");
  s.add_string("packing.file", "",
               "Element file (text/CSV, docs/user-guide-elements.md) for packing.kind: file, "
               "or LAMMPS data file for packing.kind: lammps; relative to the configuration "
               "file");
  s.add_bool("packing.whole_disc_in_ocean", true,
             "Place a disc only where its centre and 8 rim points are ocean (false: centre)");
  s.add_double_list("packing.box", {}, "m", {}, {},
                    "Part of the domain to fill [xmin, xmax, ymin, ymax]; empty: whole domain");
  s.add_double("ice.thickness", 1.0, "m", 0.0, 100.0, "Initial ice thickness h0");
  s.add_double("ice.snow_depth", 0.0, "m", 0.0, 100.0, "Initial snow depth hs0");
}

InitialElements build_initial_elements(const Config& config, const Domain& domain,
                                       const std::vector<Rect>& land, ElementStore& store) {
  const std::string kind = config.get_string("packing.kind");
  InitialElements res;
  if (kind == "none") {
    res.first = store.size();
    return res;
  }
  // Land outside the packing box counts as land for the cell areas, so that cells at the
  // edge of the box do not claim the open water around it.
  std::vector<Rect> area_land = land;
  Placement place;
  const std::vector<double>& boxv = config.get_double_list("packing.box");
  if (!boxv.empty()) {
    if (boxv.size() != 4 || !(boxv[0] < boxv[1]) || !(boxv[2] < boxv[3])) {
      config.fail("packing.box", "must be [xmin, xmax, ymin, ymax] with xmin < xmax, ymin < ymax");
    }
    const Rect q{std::max(boxv[0], domain.xmin), std::min(boxv[1], domain.xmax),
                 std::max(boxv[2], domain.ymin), std::min(boxv[3], domain.ymax)};
    if (!(q.xmin < q.xmax) || !(q.ymin < q.ymax)) {
      config.fail("packing.box", "lies outside the domain");
    }
    place.box = q;
    area_land.clear();
    for (const Rect& l : land) {  // land inside the box, then the four bands outside it
      const Rect c{std::max(l.xmin, q.xmin), std::min(l.xmax, q.xmax), std::max(l.ymin, q.ymin),
                   std::min(l.ymax, q.ymax)};
      if (c.xmin < c.xmax && c.ymin < c.ymax) area_land.push_back(c);
    }
    const Domain& d = domain;
    if (q.ymin > d.ymin) area_land.push_back({d.xmin, d.xmax, d.ymin, q.ymin});
    if (q.ymax < d.ymax) area_land.push_back({d.xmin, d.xmax, q.ymax, d.ymax});
    if (q.xmin > d.xmin) area_land.push_back({d.xmin, q.xmin, q.ymin, q.ymax});
    if (q.xmax < d.xmax) area_land.push_back({q.xmax, d.xmax, q.ymin, q.ymax});
  }
  place.land = land;
  place.whole_disc_in_ocean = config.get_bool("packing.whole_disc_in_ocean");
  Packing existing;
  for (std::size_t k = 0; k < store.size(); ++k) {
    existing.push(store.x[k], store.y[k], store.radius[k]);
  }
  if (existing.size() > 0) place.existing = &existing;

  IceState ice{config.get_double("ice.thickness"), config.get_double("ice.snow_depth")};
  Packing discs;
  ElementColumns columns;
  if (kind == "hexagonal") {
    discs = hexagonal_packing(domain, {config.get_double("packing.radius")}, place);
  } else if (kind == "random") {
    RandomPackingParams rp;
    rp.radius_min = config.get_double("packing.radius_min");
    rp.radius_max = config.get_double("packing.radius_max");
    if (rp.radius_max < rp.radius_min) {
      config.fail("packing.radius_max", "is smaller than packing.radius_min");
    }
    rp.seed = static_cast<std::uint64_t>(config.get_int("packing.seed"));
    rp.area_fraction = config.get_double("packing.area_fraction");
    rp.overlap_tolerance = config.get_double("packing.overlap_tolerance");
    rp.max_iterations = static_cast<int>(config.get_int("packing.max_iterations"));
    discs = random_packing(domain, rp, place, &res.packing);
  } else {  // file or lammps
    std::string path = config.get_string("packing.file");
    if (path.empty()) config.fail("packing.file", "must name a file when packing.kind is " + kind);
    std::filesystem::path fp(path);
    if (fp.is_relative()) {
      const std::filesystem::path src(config.source());
      if (!config.source().empty() && std::filesystem::is_regular_file(src)) {
        fp = src.parent_path() / fp;
      }
    }
    if (kind == "file") {
      ElementFileData data = read_element_file(fp.string());
      discs = std::move(data.discs);
      columns = std::move(data.columns);
    } else {
      // LAMMPS coordinates are taken as metres; velocities come along, thickness from
      // ice.thickness.
      LammpsData data = read_lammps_data(fp.string());
      discs = std::move(data.discs);
      columns.vx = std::move(data.vx);
      columns.vy = std::move(data.vy);
    }
  }
  if (discs.size() == 0) {
    throw ConfigError("packing: packing.kind '" + kind +
                      "' placed no elements in the domain (check packing.radius, packing.box "
                      "and the land mask)");
  }

  // Power diagram of the new discs followed by the existing mobile elements (which keep
  // their cells). Existing fixed elements (coast, normally on land cells) are obstacles for
  // placement only, so the new cells tile all the ocean.
  Packing all = discs;
  for (std::size_t k = 0; k < existing.size(); ++k) {
    if (store.is_fixed(k)) continue;
    double px = existing.x[k], py = existing.y[k];
    domain.wrap_position(px, py);
    all.push(px, py, existing.r[k]);
  }
  PowerDiagram diagram;
  try {
    diagram = power_diagram(domain, all.x, all.y, all.r, area_land);
  } catch (const InputError& e) {
    if (kind == "file") {
      throw InputError(config.get_string("packing.file") + " (packing.file): " + e.what() +
                       " (element k is the k-th data line of the file, from 0)");
    }
    if (kind == "lammps") {
      throw InputError(config.get_string("packing.file") + " (packing.file): " + e.what() +
                       " (element k is the atom with the k-th smallest id, from 0; the "
                       "domain must contain the LAMMPS box)");
    }
    throw;
  }
  const PackingStats stats = res.packing;
  res = add_elements(store, discs, diagram, ice, columns);
  res.packing = stats;
  return res;
}

}  // namespace floes
