#include "contact/walls.hpp"

#include <algorithm>
#include <cmath>

#include "core/config.hpp"
#include "core/domain.hpp"

namespace floes {

void add_wall_forces(std::vector<Wall>& walls, const WallParams& p, ElementStore& e) {
  const std::size_t n = e.size();
  for (Wall& w : walls) {
    const double ux = w.velocity * w.nx, uy = w.velocity * w.ny;  // wall velocity
    double rx = 0, ry = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double delta = e.radius[i] - (w.nx * e.x[i] + w.ny * e.y[i] - w.position);
      if (delta <= 0 || e.is_fixed(i)) continue;
      const double m = e.mass[i];
      const double gamma = 2.0 * p.damping_ratio * std::sqrt(p.kn / m);
      const double dvx = e.vx[i] - ux, dvy = e.vy[i] - uy;
      const double vn = dvx * w.nx + dvy * w.ny;
      const double fn = std::max(0.0, p.kn * delta - gamma * m * vn);
      const double vtx = dvx - vn * w.nx, vty = dvy - vn * w.ny;
      const double vt = std::hypot(vtx, vty);
      const double ft = vt > 0 ? std::min(p.mu * fn, gamma * m * vt) / vt : 0.0;
      const double fx = fn * w.nx - ft * vtx, fy = fn * w.ny - ft * vty;
      e.fx[i] += fx;
      e.fy[i] += fy;
      rx -= fx;
      ry -= fy;
    }
    w.force_x = rx;
    w.force_y = ry;
  }
}

void move_walls(std::vector<Wall>& walls, double dt) {
  for (Wall& w : walls) w.position += w.velocity * dt;
}

namespace {
const char* kSides[4] = {"left", "right", "bottom", "top"};
}

void declare_wall_config(Schema& s) {
  for (const char* side : kSides) {
    const std::string k = std::string("walls.") + side;
    s.add_bool(k + ".enabled", false, std::string("a straight wall on the ") + side +
                                          " side of the domain (lab scenes)");
    s.add_double(k + ".velocity", 0.0, "m s-1", {}, {},
                 "wall speed along its inward normal (positive: moving into the domain)");
  }
  s.add_double("walls.kn", 1e8, "N m-1", 0.0, {}, "wall stiffness k_w");
  s.add_double("walls.damping_ratio", 0.3, "1", 0.0, 1.0, "wall damping ratio zeta_w");
  s.add_double("walls.mu", 0.0, "1", 0.0, {}, "wall friction coefficient");
}

std::vector<Wall> make_walls(const Config& cfg, const Domain& d, WallParams& p) {
  p.kn = cfg.get_double("walls.kn");
  p.damping_ratio = cfg.get_double("walls.damping_ratio");
  p.mu = cfg.get_double("walls.mu");
  std::vector<Wall> walls;
  for (const char* side : kSides) {
    const std::string k = std::string("walls.") + side;
    if (!cfg.get_bool(k + ".enabled")) continue;
    Wall w;
    w.side = side;
    w.velocity = cfg.get_double(k + ".velocity");
    const std::string sd = side;
    const bool along_x = sd == "left" || sd == "right";
    if ((along_x && d.periodic_x) || (!along_x && d.periodic_y)) {
      cfg.fail(k + ".enabled", "a wall cannot stand on a periodic side; set domain.periodic_" +
                                   std::string(along_x ? "x" : "y") + " to false");
    }
    if (sd == "left") w.nx = 1, w.position = d.xmin;
    if (sd == "right") w.nx = -1, w.position = -d.xmax;
    if (sd == "bottom") w.ny = 1, w.position = d.ymin;
    if (sd == "top") w.ny = -1, w.position = -d.ymax;
    walls.push_back(w);
  }
  return walls;
}

}  // namespace floes
