#pragma once
// Analytic wind and current fields, chosen by name in the config (STYLE rule 2):
//   none | uniform | vortex | cyclone (wind) and none | uniform | gyre (ocean current).
// Each field is sampled at points (element centres or grid-cell centres) at a time t (s).
#include <cstddef>
#include <memory>
#include <string>

namespace floes {

class Config;
class Schema;
struct Domain;

class VelocityField {
 public:
  virtual ~VelocityField() = default;
  virtual std::string name() const = 0;
  /// True when the field is identically zero (its consumers are then skipped).
  virtual bool is_zero() const { return false; }
  /// True when the field does not change with time (sampled once, not every coupling step).
  virtual bool is_steady() const { return true; }
  virtual void sample(double t, std::size_t n, const double* x, const double* y, double* u,
                      double* v) const = 0;
};

/// Uniform field (u, v).
std::unique_ptr<VelocityField> make_uniform_field(double u, double v);
/// Zero field.
std::unique_ptr<VelocityField> make_zero_field();

/// Cyclone wind of Mehlmann et al. (2021, JAMES, "box test"): with x' = x − c_x(t),
/// y' = y − c_y(t), r = |x'|, s = s0 exp(−r / r0),
///   u = −W s (cos α x' + sin α y'),  v = −W s (−sin α x' + cos α y')
/// (W in m s-1, s0 in m-1, so W s0 r0 / e is the peak speed, at r = r0). α = 90° is a pure
/// anticlockwise (cyclonic in the northern hemisphere) vortex; α < 90° adds convergence.
/// The centre moves: c(t) = c0 + t (cvx, cvy).
struct CycloneParams {
  double x0 = 256e3, y0 = 256e3;  // centre at t = 0, m
  double cvx = 0, cvy = 0;        // centre velocity, m s-1
  double speed = 30.0;            // W, m s-1
  double s0 = 1e-5;               // m-1
  double r0 = 100e3;              // decay radius, m
  double angle_deg = 72.0;        // α, degrees
};
std::unique_ptr<VelocityField> make_cyclone_field(const CycloneParams& p);

/// Gyre current of the box test: u = U (2 (y − y_min)/L_y − 1), v = U (1 − 2 (x − x_min)/L_x),
/// a clockwise circulation about the domain centre.
std::unique_ptr<VelocityField> make_gyre_field(const Domain& domain, double speed);

/// Declare forcing.wind.* and forcing.ocean.* keys.
void declare_velocity_field_config(Schema& schema);
/// The wind and ocean-current fields described by the config.
std::unique_ptr<VelocityField> make_wind_field(const Config& cfg, const Domain& domain);
std::unique_ptr<VelocityField> make_current_field(const Config& cfg, const Domain& domain);

}  // namespace floes
