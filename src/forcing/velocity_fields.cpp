#include "forcing/velocity_fields.hpp"

#include <cmath>

#include "core/config.hpp"
#include "core/constants.hpp"
#include "core/domain.hpp"

namespace floes {
namespace {

class ZeroField final : public VelocityField {
 public:
  std::string name() const override { return "none"; }
  bool is_zero() const override { return true; }
  void sample(double, std::size_t n, const double*, const double*, double* u,
              double* v) const override {
    for (std::size_t k = 0; k < n; ++k) u[k] = v[k] = 0.0;
  }
};

class UniformField final : public VelocityField {
 public:
  UniformField(double u, double v) : u_(u), v_(v) {}
  std::string name() const override { return "uniform"; }
  bool is_zero() const override { return u_ == 0.0 && v_ == 0.0; }
  void sample(double, std::size_t n, const double*, const double*, double* u,
              double* v) const override {
    for (std::size_t k = 0; k < n; ++k) {
      u[k] = u_;
      v[k] = v_;
    }
  }

 private:
  double u_, v_;
};

class CycloneField final : public VelocityField {
 public:
  explicit CycloneField(const CycloneParams& p) : p_(p) {}
  std::string name() const override { return "cyclone"; }
  bool is_steady() const override { return p_.cvx == 0.0 && p_.cvy == 0.0; }
  void sample(double t, std::size_t n, const double* x, const double* y, double* u,
              double* v) const override {
    const double cx = p_.x0 + p_.cvx * t, cy = p_.y0 + p_.cvy * t;
    const double a = p_.angle_deg * constants::kPi / 180.0;
    const double ca = std::cos(a), sa = std::sin(a);
    for (std::size_t k = 0; k < n; ++k) {
      const double xp = x[k] - cx, yp = y[k] - cy;
      const double s = p_.s0 * std::exp(-std::sqrt(xp * xp + yp * yp) / p_.r0);
      u[k] = -p_.speed * s * (ca * xp + sa * yp);
      v[k] = -p_.speed * s * (-sa * xp + ca * yp);
    }
  }

 private:
  CycloneParams p_;
};

class GyreField final : public VelocityField {
 public:
  GyreField(const Domain& d, double speed) : d_(d), speed_(speed) {}
  std::string name() const override { return "gyre"; }
  bool is_zero() const override { return speed_ == 0.0; }
  void sample(double, std::size_t n, const double* x, const double* y, double* u,
              double* v) const override {
    for (std::size_t k = 0; k < n; ++k) {
      u[k] = speed_ * (2.0 * (y[k] - d_.ymin) / d_.length_y() - 1.0);
      v[k] = speed_ * (1.0 - 2.0 * (x[k] - d_.xmin) / d_.length_x());
    }
  }

 private:
  Domain d_;
  double speed_;
};

}  // namespace

std::unique_ptr<VelocityField> make_uniform_field(double u, double v) {
  return std::make_unique<UniformField>(u, v);
}
std::unique_ptr<VelocityField> make_zero_field() { return std::make_unique<ZeroField>(); }
std::unique_ptr<VelocityField> make_cyclone_field(const CycloneParams& p) {
  return std::make_unique<CycloneField>(p);
}
std::unique_ptr<VelocityField> make_gyre_field(const Domain& d, double speed) {
  return std::make_unique<GyreField>(d, speed);
}

void declare_velocity_field_config(Schema& s) {
  s.add_choice("forcing.wind.kind", "none", {"none", "uniform", "vortex", "cyclone"},
               "analytic wind field: none, uniform (u, v), vortex (a steady cyclone at "
               "center), cyclone (moving, Mehlmann et al. 2021)");
  s.add_double("forcing.wind.u", 0.0, "m s-1", {}, {}, "eastward wind of the uniform field");
  s.add_double("forcing.wind.v", 0.0, "m s-1", {}, {}, "northward wind of the uniform field");
  s.add_double_list("forcing.wind.center", {}, "m", {}, {},
                    "vortex/cyclone centre (x, y) at t = 0; default the domain centre");
  s.add_double_list("forcing.wind.center_velocity", {0.0, 0.0}, "m s-1", {}, {},
                    "cyclone centre velocity (cx, cy); Mehlmann's box test: 51.2 km/day each");
  s.add_double("forcing.wind.speed_scale", 30.0, "m s-1", 0.0, {},
               "W in u = -W s (cos a x' + sin a y'); peak speed W s0 r0 / e");
  s.add_double("forcing.wind.s0", 1e-5, "m-1", 0.0, {}, "s0 in s = s0 exp(-r / r0)");
  s.add_double("forcing.wind.decay_radius", 100e3, "m", 1.0, {}, "r0 in s = s0 exp(-r / r0)");
  s.add_double("forcing.wind.convergence_angle", 72.0, "degree", 0.0, 180.0,
               "a: 90 is a pure anticlockwise vortex, less than 90 converges");
  s.add_choice("forcing.ocean.kind", "none", {"none", "uniform", "gyre"},
               "analytic ocean current: none, uniform (u, v), gyre (the box test's)");
  s.add_double("forcing.ocean.u", 0.0, "m s-1", {}, {}, "eastward current of the uniform field");
  s.add_double("forcing.ocean.v", 0.0, "m s-1", {}, {}, "northward current of the uniform field");
  s.add_double("forcing.ocean.gyre_speed", 0.01, "m s-1", {}, {},
               "U of the gyre u = U (2y/L - 1), v = U (1 - 2x/L)");
}

std::unique_ptr<VelocityField> make_wind_field(const Config& cfg, const Domain& d) {
  const std::string& kind = cfg.get_string("forcing.wind.kind");
  if (kind == "none") return make_zero_field();
  if (kind == "uniform") {
    return make_uniform_field(cfg.get_double("forcing.wind.u"), cfg.get_double("forcing.wind.v"));
  }
  CycloneParams p;
  const auto& c = cfg.get_double_list("forcing.wind.center");
  if (c.empty()) {
    p.x0 = 0.5 * (d.xmin + d.xmax);
    p.y0 = 0.5 * (d.ymin + d.ymax);
  } else if (c.size() == 2) {
    p.x0 = c[0];
    p.y0 = c[1];
  } else {
    cfg.fail("forcing.wind.center", "expects two numbers [x, y]");
  }
  if (kind == "cyclone") {
    const auto& cv = cfg.get_double_list("forcing.wind.center_velocity");
    if (cv.size() != 2) cfg.fail("forcing.wind.center_velocity", "expects two numbers [cx, cy]");
    p.cvx = cv[0];
    p.cvy = cv[1];
  }
  p.speed = cfg.get_double("forcing.wind.speed_scale");
  p.s0 = cfg.get_double("forcing.wind.s0");
  p.r0 = cfg.get_double("forcing.wind.decay_radius");
  p.angle_deg = cfg.get_double("forcing.wind.convergence_angle");
  return make_cyclone_field(p);
}

std::unique_ptr<VelocityField> make_current_field(const Config& cfg, const Domain& d) {
  const std::string& kind = cfg.get_string("forcing.ocean.kind");
  if (kind == "none") return make_zero_field();
  if (kind == "uniform") {
    return make_uniform_field(cfg.get_double("forcing.ocean.u"),
                              cfg.get_double("forcing.ocean.v"));
  }
  return make_gyre_field(d, cfg.get_double("forcing.ocean.gyre_speed"));
}

}  // namespace floes
