#include "elements/power_diagram.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace floes {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kBoundaryLabel = -1;  // edge on a closed domain side (or the start box)

/// Convex polygon with one label per edge: edge k runs from vertex k to vertex k+1 and was
/// cut by neighbour slot lab[k] (or kBoundaryLabel).
struct Polygon {
  std::vector<double> x, y;
  std::vector<int> lab;
  std::size_t size() const { return x.size(); }
  void clear() {
    x.clear();
    y.clear();
    lab.clear();
  }
  void push(double px, double py, int l) {
    x.push_back(px);
    y.push_back(py);
    lab.push_back(l);
  }
};

/// Sutherland–Hodgman step: keep the part of convex `in` where a x + b y <= c; the new edge
/// gets `label`. Returns false (and leaves `out` untouched) when nothing is cut off.
bool clip_half_plane(const Polygon& in, Polygon& out, double a, double b, double c, int label,
                     std::vector<double>& s) {
  const std::size_t n = in.size();
  s.resize(n);
  bool any_out = false, any_in = false;
  for (std::size_t k = 0; k < n; ++k) {
    s[k] = a * in.x[k] + b * in.y[k] - c;
    if (s[k] > 0) {
      any_out = true;
    } else {
      any_in = true;
    }
  }
  if (!any_out) return false;
  out.clear();
  if (!any_in) return true;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t kn = k + 1 == n ? 0 : k + 1;
    const double sc = s[k], sn = s[kn];
    if (sc <= 0) {
      if (sn > 0 && sc == 0) {
        out.push(in.x[k], in.y[k], label);  // vertex on the line: the edge leaves along it
      } else {
        out.push(in.x[k], in.y[k], in.lab[k]);
        if (sn > 0) {
          const double t = sc / (sc - sn);
          out.push(in.x[k] + t * (in.x[kn] - in.x[k]), in.y[k] + t * (in.y[kn] - in.y[k]), label);
        }
      }
    } else if (sn < 0) {
      const double t = sc / (sc - sn);
      out.push(in.x[k] + t * (in.x[kn] - in.x[k]), in.y[k] + t * (in.y[kn] - in.y[k]), in.lab[k]);
    }
  }
  return true;
}

/// Shoelace area of a polygon (anticlockwise positive), m2.
double shoelace(const double* px, const double* py, std::size_t n) {
  double s = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t kn = k + 1 == n ? 0 : k + 1;
    s += px[k] * py[kn] - px[kn] * py[k];
  }
  return 0.5 * s;
}

/// Keep the part of polygon (in) where sign * (coord - value) <= 0, coord = x (axis 0) or y.
void clip_axis(const std::vector<double>& ix, const std::vector<double>& iy,
               std::vector<double>& ox, std::vector<double>& oy, int axis, double value,
               double sign) {
  ox.clear();
  oy.clear();
  const std::size_t n = ix.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t kn = k + 1 == n ? 0 : k + 1;
    const double sc = sign * ((axis == 0 ? ix[k] : iy[k]) - value);
    const double sn = sign * ((axis == 0 ? ix[kn] : iy[kn]) - value);
    if (sc <= 0) {
      ox.push_back(ix[k]);
      oy.push_back(iy[k]);
      if (sn > 0) {
        const double t = sc / (sc - sn);
        ox.push_back(ix[k] + t * (ix[kn] - ix[k]));
        oy.push_back(iy[k] + t * (iy[kn] - iy[k]));
      }
    } else if (sn < 0) {
      const double t = sc / (sc - sn);
      ox.push_back(ix[k] + t * (ix[kn] - ix[k]));
      oy.push_back(iy[k] + t * (iy[kn] - iy[k]));
    }
  }
}

[[noreturn]] void input_error(const std::string& msg) {
  throw InputError("power diagram: " + msg);
}

/// Disjoint land rectangles (clipped to the domain) binned on a uniform grid.
class LandIndex {
 public:
  LandIndex(const Domain& d, const std::vector<Rect>& land) : d_(d) {
    double wsum = 0, hsum = 0;
    for (std::size_t k = 0; k < land.size(); ++k) {
      const Rect& q = land[k];
      if (!(q.xmin <= q.xmax) || !(q.ymin <= q.ymax) || !std::isfinite(q.xmin) ||
          !std::isfinite(q.xmax) || !std::isfinite(q.ymin) || !std::isfinite(q.ymax)) {
        std::ostringstream s;
        s << "land rectangle " << k << " [" << q.xmin << ", " << q.xmax << "] x [" << q.ymin << ", "
          << q.ymax << "] is malformed (need xmin <= xmax, ymin <= ymax, finite)";
        input_error(s.str());
      }
      Rect c{std::max(q.xmin, d.xmin), std::min(q.xmax, d.xmax), std::max(q.ymin, d.ymin),
             std::min(q.ymax, d.ymax)};
      if (c.xmin >= c.xmax || c.ymin >= c.ymax) continue;
      rects_.push_back(c);
      wsum += c.xmax - c.xmin;
      hsum += c.ymax - c.ymin;
    }
    if (rects_.empty()) return;
    const double n = static_cast<double>(rects_.size());
    const auto bins = [&](double length, double mean) {
      const double b = std::clamp(std::floor(length / std::max(mean, 1e-300)), 1.0,
                                  std::max(1.0, std::min(4096.0, 4.0 * std::sqrt(n))));
      return static_cast<int>(b);
    };
    nx_ = bins(d.length_x(), wsum / n);
    ny_ = bins(d.length_y(), hsum / n);
    hx_ = d.length_x() / nx_;
    hy_ = d.length_y() / ny_;
    std::vector<std::vector<std::uint32_t>> lists(static_cast<std::size_t>(nx_) * ny_);
    for (std::size_t k = 0; k < rects_.size(); ++k) {
      const Rect& q = rects_[k];
      int i0, i1, j0, j1;
      range(q.xmin, q.xmax, q.ymin, q.ymax, i0, i1, j0, j1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i)
          lists[static_cast<std::size_t>(j) * nx_ + i].push_back(static_cast<std::uint32_t>(k));
    }
    start_.assign(lists.size() + 1, 0);
    for (std::size_t c = 0; c < lists.size(); ++c) start_[c + 1] = start_[c] + lists[c].size();
    items_.reserve(start_.back());
    for (const auto& l : lists) items_.insert(items_.end(), l.begin(), l.end());
    stamp_.assign(rects_.size(), 0);
  }

  bool empty() const { return rects_.empty(); }
  const std::vector<Rect>& rects() const { return rects_; }

  /// Bins overlapped by [x0,x1] x [y0,y1] (inside the domain frame).
  void range(double x0, double x1, double y0, double y1, int& i0, int& i1, int& j0, int& j1) const {
    i0 = clampi(static_cast<int>(std::floor((x0 - d_.xmin) / hx_)), nx_);
    i1 = clampi(static_cast<int>(std::floor((x1 - d_.xmin) / hx_)), nx_);
    j0 = clampi(static_cast<int>(std::floor((y0 - d_.ymin) / hy_)), ny_);
    j1 = clampi(static_cast<int>(std::floor((y1 - d_.ymin) / hy_)), ny_);
  }

  /// Call f(rect, shift_x, shift_y) once for every land rectangle image (shifted by whole
  /// periods) whose box meets [x0,x1] x [y0,y1] (absolute coordinates).
  template <class F>
  void for_each_near(double x0, double x1, double y0, double y1, F&& f) {
    if (rects_.empty()) return;
    const double lx = d_.length_x(), ly = d_.length_y();
    int qx0 = 0, qx1 = 0, qy0 = 0, qy1 = 0;
    if (d_.periodic_x) {
      qx0 = static_cast<int>(std::floor((x0 - d_.xmin) / lx));
      qx1 = static_cast<int>(std::floor((x1 - d_.xmin) / lx));
    }
    if (d_.periodic_y) {
      qy0 = static_cast<int>(std::floor((y0 - d_.ymin) / ly));
      qy1 = static_cast<int>(std::floor((y1 - d_.ymin) / ly));
    }
    for (int qy = qy0; qy <= qy1; ++qy) {
      for (int qx = qx0; qx <= qx1; ++qx) {
        const double sx = qx * lx, sy = qy * ly;
        const double bx0 = x0 - sx, bx1 = x1 - sx, by0 = y0 - sy, by1 = y1 - sy;
        if (bx1 < d_.xmin || bx0 > d_.xmax || by1 < d_.ymin || by0 > d_.ymax) continue;
        ++counter_;
        int i0, i1, j0, j1;
        range(bx0, bx1, by0, by1, i0, i1, j0, j1);
        for (int j = j0; j <= j1; ++j) {
          for (int i = i0; i <= i1; ++i) {
            const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
            for (std::size_t m = start_[c]; m < start_[c + 1]; ++m) {
              const std::uint32_t k = items_[m];
              if (stamp_[k] == counter_) continue;
              stamp_[k] = counter_;
              const Rect& q = rects_[k];
              if (q.xmax < bx0 || q.xmin > bx1 || q.ymax < by0 || q.ymin > by1) continue;
              f(q, sx, sy);
            }
          }
        }
      }
    }
  }

  /// True when the point (inside the domain frame) is on land.
  bool on_land(double px, double py) const {
    if (rects_.empty()) return false;
    const int i = clampi(static_cast<int>(std::floor((px - d_.xmin) / hx_)), nx_);
    const int j = clampi(static_cast<int>(std::floor((py - d_.ymin) / hy_)), ny_);
    const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
    for (std::size_t m = start_[c]; m < start_[c + 1]; ++m) {
      const Rect& q = rects_[items_[m]];
      if (px >= q.xmin && px < q.xmax && py >= q.ymin && py < q.ymax) return true;
    }
    return false;
  }

 private:
  static int clampi(int v, int n) { return v < 0 ? 0 : (v >= n ? n - 1 : v); }
  Domain d_;
  std::vector<Rect> rects_;
  int nx_ = 1, ny_ = 1;
  double hx_ = 1, hy_ = 1;
  std::vector<std::size_t> start_;
  std::vector<std::uint32_t> items_;
  std::vector<std::uint64_t> stamp_;
  std::uint64_t counter_ = 0;
};

}  // namespace

double convex_polygon_rect_area(const double* px, const double* py, std::size_t n,
                                const Rect& rect) {
  if (n < 3) return 0;
  double bx0 = kInf, bx1 = -kInf, by0 = kInf, by1 = -kInf;
  for (std::size_t k = 0; k < n; ++k) {
    bx0 = std::min(bx0, px[k]);
    bx1 = std::max(bx1, px[k]);
    by0 = std::min(by0, py[k]);
    by1 = std::max(by1, py[k]);
  }
  if (bx1 <= rect.xmin || bx0 >= rect.xmax || by1 <= rect.ymin || by0 >= rect.ymax) return 0;
  if (bx0 >= rect.xmin && bx1 <= rect.xmax && by0 >= rect.ymin && by1 <= rect.ymax) {
    return shoelace(px, py, n);
  }
  std::vector<double> ax(px, px + n), ay(py, py + n), bx, by;
  bx.reserve(n + 4);
  by.reserve(n + 4);
  clip_axis(ax, ay, bx, by, 0, rect.xmin, -1.0);
  clip_axis(bx, by, ax, ay, 0, rect.xmax, 1.0);
  clip_axis(ax, ay, bx, by, 1, rect.ymin, -1.0);
  clip_axis(bx, by, ax, ay, 1, rect.ymax, 1.0);
  if (ax.size() < 3) return 0;
  return shoelace(ax.data(), ay.data(), ax.size());
}

std::vector<Rect> land_rects_from_mask(const std::vector<double>& x_edges,
                                       const std::vector<double>& y_edges,
                                       const std::vector<std::uint8_t>& ocean_mask) {
  if (x_edges.size() < 2 || y_edges.size() < 2 ||
      ocean_mask.size() != (x_edges.size() - 1) * (y_edges.size() - 1)) {
    input_error("land mask of size " + std::to_string(ocean_mask.size()) +
                " does not match the grid edges (" + std::to_string(x_edges.size()) + " x " +
                std::to_string(y_edges.size()) + ")");
  }
  const std::size_t nx = x_edges.size() - 1, ny = y_edges.size() - 1;
  std::vector<Rect> out;
  for (std::size_t j = 0; j < ny; ++j) {
    std::size_t i = 0;
    while (i < nx) {
      if (ocean_mask[j * nx + i] != 0) {
        ++i;
        continue;
      }
      const std::size_t i0 = i;
      while (i < nx && ocean_mask[j * nx + i] == 0) ++i;
      out.push_back({x_edges[i0], x_edges[i], y_edges[j], y_edges[j + 1]});
    }
  }
  return out;
}

double land_area(const Domain& domain, const std::vector<Rect>& land) {
  LandIndex index(domain, land);
  double a = 0;
  for (const Rect& q : index.rects()) a += q.area();
  return a;
}

std::function<bool(double, double)> ocean_predicate(const Domain& domain, std::vector<Rect> land) {
  auto index = std::make_shared<const LandIndex>(domain, land);
  return [index, domain](double px, double py) {
    domain.wrap_position(px, py);
    if (px < domain.xmin || px > domain.xmax || py < domain.ymin || py > domain.ymax) return false;
    return !index->on_land(px, py);
  };
}

PowerDiagram power_diagram(const Domain& domain, const std::vector<double>& x,
                           const std::vector<double>& y, const std::vector<double>& r,
                           const std::vector<Rect>& land, const PowerDiagramOptions& options) {
  const std::size_t n = x.size();
  if (y.size() != n || r.size() != n) input_error("x, y and r differ in length");
  if (!(domain.xmax > domain.xmin) || !(domain.ymax > domain.ymin)) {
    input_error("the domain has no area");
  }
  PowerDiagram out;
  out.area.assign(n, 0.0);
  out.ocean_area.assign(n, 0.0);
  if (options.keep_polygons) out.vertex_offset.assign(n + 1, 0);
  if (n == 0) return out;

  const double lx = domain.length_x(), ly = domain.length_y();
  // Wrapped positions; closed sides: the centre must be inside.
  std::vector<double> wx(n), wy(n);
  double rmax = 0;
  for (std::size_t k = 0; k < n; ++k) {
    double px = x[k], py = y[k];
    if (!std::isfinite(px) || !std::isfinite(py) || !(r[k] > 0) || !std::isfinite(r[k])) {
      std::ostringstream s;
      s << "element " << k << " has position (" << px << ", " << py << ") m and radius " << r[k]
        << " m; need finite values and a positive radius";
      input_error(s.str());
    }
    domain.wrap_position(px, py);
    if (px < domain.xmin || px > domain.xmax || py < domain.ymin || py > domain.ymax) {
      std::ostringstream s;
      s << "element " << k << " at (" << px << ", " << py << ") m lies outside the domain ["
        << domain.xmin << ", " << domain.xmax << "] x [" << domain.ymin << ", " << domain.ymax
        << "] m";
      input_error(s.str());
    }
    wx[k] = px;
    wy[k] = py;
    rmax = std::max(rmax, r[k]);
  }

  // Bin the discs on a uniform grid with about two discs per bin.
  const double h = std::sqrt(2.0 * domain.area() / static_cast<double>(n));
  const int nbx = static_cast<int>(std::clamp(std::floor(lx / h), 1.0, 1.0e5));
  const int nby = static_cast<int>(std::clamp(std::floor(ly / h), 1.0, 1.0e5));
  const double hx = lx / nbx, hy = ly / nby;
  const std::size_t nbins = static_cast<std::size_t>(nbx) * nby;
  std::vector<int> bin_x(n), bin_y(n);
  std::vector<std::size_t> start(nbins + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    bin_x[k] = std::min(nbx - 1, std::max(0, static_cast<int>((wx[k] - domain.xmin) / hx)));
    bin_y[k] = std::min(nby - 1, std::max(0, static_cast<int>((wy[k] - domain.ymin) / hy)));
    ++start[static_cast<std::size_t>(bin_y[k]) * nbx + bin_x[k] + 1];
  }
  for (std::size_t c = 0; c < nbins; ++c) start[c + 1] += start[c];
  std::vector<std::size_t> order(n);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < n; ++k) {
      order[fill[static_cast<std::size_t>(bin_y[k]) * nbx + bin_x[k]]++] = k;
    }
  }
  std::vector<double> sx(n), sy(n), sr2(n);
  for (std::size_t m = 0; m < n; ++m) {
    sx[m] = wx[order[m]];
    sy[m] = wy[order[m]];
    sr2[m] = r[order[m]] * r[order[m]];
  }

  LandIndex land_index(domain, land);
  Polygon poly, work;
  poly.x.reserve(64);
  work.x.reserve(64);
  std::vector<double> svals;
  struct Slot {
    std::size_t m;  // sorted index of the neighbour
  };
  std::vector<Slot> slots;
  struct Candidate {
    double ux, uy, rhs;  // radical line p.u = rhs, relative to the centre
    double t;            // signed distance of the line from the centre, m
    std::size_t m;       // sorted index
  };
  std::vector<Candidate> cand;
  cand.reserve(64);
  std::vector<std::vector<double>> cell_vx, cell_vy;
  if (options.keep_polygons) {
    cell_vx.resize(n);
    cell_vy.resize(n);
  }
  const double rmax2 = rmax * rmax;

  for (std::size_t m = 0; m < n; ++m) {
    const std::size_t i = order[m];
    const double xi = sx[m], yi = sy[m], ri2 = sr2[m];
    const int cx = bin_x[i], cy = bin_y[i];
    // Start box in coordinates relative to the centre: the closed sides, or +-one period.
    const double x0 = domain.periodic_x ? -lx : domain.xmin - xi;
    const double x1 = domain.periodic_x ? lx : domain.xmax - xi;
    const double y0 = domain.periodic_y ? -ly : domain.ymin - yi;
    const double y1 = domain.periodic_y ? ly : domain.ymax - yi;
    poly.clear();
    poly.push(x0, y0, kBoundaryLabel);
    poly.push(x1, y0, kBoundaryLabel);
    poly.push(x1, y1, kBoundaryLabel);
    poly.push(x0, y1, kBoundaryLabel);
    slots.clear();
    cand.clear();
    auto max_r2 = [&]() {
      double v = 0;
      for (std::size_t k = 0; k < poly.size(); ++k) {
        v = std::max(v, poly.x[k] * poly.x[k] + poly.y[k] * poly.y[k]);
      }
      return v;
    };
    double big_r2 = max_r2();
    bool empty = false;

    for (int ring = 0; !empty; ++ring) {
      for (int b = -ring; b <= ring && !empty; ++b) {
        const bool edge_row = (b == -ring || b == ring);
        const int astep = edge_row ? 1 : 2 * ring;
        for (int a = -ring; a <= ring && !empty; a += astep) {
          int ix = cx + a, iy = cy + b;
          double shx = 0, shy = 0;
          if (domain.periodic_x) {
            const int q = (ix >= 0) ? ix / nbx : -((-ix + nbx - 1) / nbx);
            ix -= q * nbx;
            shx = q * lx;
          } else if (ix < 0 || ix >= nbx) {
            continue;
          }
          if (domain.periodic_y) {
            const int q = (iy >= 0) ? iy / nby : -((-iy + nby - 1) / nby);
            iy -= q * nby;
            shy = q * ly;
          } else if (iy < 0 || iy >= nby) {
            continue;
          }
          const std::size_t c = static_cast<std::size_t>(iy) * nbx + ix;
          for (std::size_t mj = start[c]; mj < start[c + 1]; ++mj) {
            if (mj == m && shx == 0 && shy == 0) continue;
            const double ux = sx[mj] + shx - xi, uy = sy[mj] + shy - yi;
            const double uu = ux * ux + uy * uy;
            const double rhs = 0.5 * (uu + ri2 - sr2[mj]);  // radical line: p.u = rhs
            if (uu == 0) {
              // Coincident centres: the larger disc (or the lower index) owns the cell.
              const std::size_t j = order[mj];
              if (sr2[mj] > ri2 || (sr2[mj] == ri2 && j < i)) empty = true;
              if (empty) break;
              continue;
            }
            if (rhs >= 0 && rhs * rhs >= big_r2 * uu) continue;  // cuts nothing
            cand.push_back({ux, uy, rhs, rhs / std::sqrt(uu), mj});
          }
        }
      }
      if (empty) break;
      if (ring == 0) continue;  // rings 0 and 1 are clipped together
      // Clip with the nearest radical lines first: the cell shrinks fast and most farther
      // candidates are then skipped by the cheap test.
      std::sort(cand.begin(), cand.end(),
                [](const Candidate& p, const Candidate& q) { return p.t < q.t; });
      for (const Candidate& cd : cand) {
        if (cd.rhs >= 0 && cd.rhs * cd.rhs >= big_r2 * (cd.ux * cd.ux + cd.uy * cd.uy)) continue;
        if (clip_half_plane(poly, work, cd.ux, cd.uy, cd.rhs, static_cast<int>(slots.size()),
                            svals)) {
          slots.push_back({cd.m});
          std::swap(poly, work);
          if (poly.size() < 3) {
            empty = true;
            break;
          }
          big_r2 = max_r2();
        }
      }
      cand.clear();
      if (empty) break;
      // Every disc not yet seen is at least D away; its radical line is then at least
      // t = D/2 + (r_i^2 - r_max^2) / (2 D) from the centre (t grows with distance).
      const double inf = kInf;
      const double left =
          (!domain.periodic_x && cx - ring <= 0) ? inf : xi - (domain.xmin + (cx - ring) * hx);
      const double right = (!domain.periodic_x && cx + ring >= nbx - 1)
                               ? inf
                               : domain.xmin + (cx + ring + 1) * hx - xi;
      const double down =
          (!domain.periodic_y && cy - ring <= 0) ? inf : yi - (domain.ymin + (cy - ring) * hy);
      const double up = (!domain.periodic_y && cy + ring >= nby - 1)
                            ? inf
                            : domain.ymin + (cy + ring + 1) * hy - yi;
      const double dist = std::min(std::min(left, right), std::min(down, up));
      if (dist == inf) break;
      if (dist > 0) {
        const double tmin = 0.5 * dist + 0.5 * (ri2 - rmax2) / dist;
        if (tmin > 0 && tmin * tmin >= big_r2) break;
      }
    }
    if (empty) poly.clear();

    const std::size_t nv = poly.size();
    const double a = nv >= 3 ? shoelace(poly.x.data(), poly.y.data(), nv) : 0.0;
    out.area[i] = a;
    double ocean = a;
    if (nv >= 3 && !land_index.empty()) {
      double bx0 = kInf, bx1 = -kInf, by0 = kInf, by1 = -kInf;
      for (std::size_t k = 0; k < nv; ++k) {
        bx0 = std::min(bx0, poly.x[k]);
        bx1 = std::max(bx1, poly.x[k]);
        by0 = std::min(by0, poly.y[k]);
        by1 = std::max(by1, poly.y[k]);
      }
      land_index.for_each_near(
          xi + bx0, xi + bx1, yi + by0, yi + by1, [&](const Rect& q, double shx, double shy) {
            const Rect local{q.xmin + shx - xi, q.xmax + shx - xi, q.ymin + shy - yi,
                             q.ymax + shy - yi};
            ocean -= convex_polygon_rect_area(poly.x.data(), poly.y.data(), nv, local);
          });
    }
    out.ocean_area[i] = ocean;

    for (std::size_t k = 0; k < nv; ++k) {
      if (poly.lab[k] < 0) continue;
      const std::size_t j = order[slots[static_cast<std::size_t>(poly.lab[k])].m];
      if (j <= i) continue;
      const std::size_t kn = k + 1 == nv ? 0 : k + 1;
      const double len = std::hypot(poly.x[kn] - poly.x[k], poly.y[kn] - poly.y[k]);
      if (len <= options.min_edge_fraction * (r[i] + r[j])) continue;
      out.edges.push_back({i, j, len});
    }
    if (options.keep_polygons) {
      cell_vx[i].resize(nv);
      cell_vy[i].resize(nv);
      for (std::size_t k = 0; k < nv; ++k) {
        cell_vx[i][k] = poly.x[k] + xi;
        cell_vy[i][k] = poly.y[k] + yi;
      }
    }
  }

  // Sort the edges; a pair that shares two edges (through two periodic images, only in a
  // domain a few cells across) is reported once with the summed length.
  std::sort(out.edges.begin(), out.edges.end(), [](const SharedEdge& p, const SharedEdge& q) {
    return p.i != q.i ? p.i < q.i : (p.j != q.j ? p.j < q.j : p.length < q.length);
  });
  std::size_t w = 0;
  for (std::size_t k = 0; k < out.edges.size(); ++k) {
    if (w > 0 && out.edges[w - 1].i == out.edges[k].i && out.edges[w - 1].j == out.edges[k].j) {
      out.edges[w - 1].length += out.edges[k].length;
    } else {
      out.edges[w++] = out.edges[k];
    }
  }
  out.edges.resize(w);

  if (options.keep_polygons) {
    for (std::size_t k = 0; k < n; ++k)
      out.vertex_offset[k + 1] = out.vertex_offset[k] + cell_vx[k].size();
    out.vx.reserve(out.vertex_offset[n]);
    out.vy.reserve(out.vertex_offset[n]);
    for (std::size_t k = 0; k < n; ++k) {
      out.vx.insert(out.vx.end(), cell_vx[k].begin(), cell_vx[k].end());
      out.vy.insert(out.vy.end(), cell_vy[k].begin(), cell_vy[k].end());
    }
  }
  return out;
}

}  // namespace floes
