#pragma once
// ElementStore: the element population as a structure of arrays (ARCHITECTURE "Data").
// Extensive ice area, ice volume and snow volume are prognostic; thickness is derived.
// Every element has a 64-bit global id that is never reused.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/aligned_vector.hpp"

namespace floes {

enum class ElementKind : std::uint8_t { Mobile = 0, Fixed = 1 };

/// Named double fields of the store (STYLE rule 4: fields reached by name, never by index).
enum class Field : int {
  X, Y, Vx, Vy, Theta, Omega, Radius, IceArea, IceVolume, SnowVolume, SurfaceTemperature,
  Mass, Inertia, Fx, Fy, Torque, Eta, Count
};
inline constexpr int kFieldCount = static_cast<int>(Field::Count);
/// CF-style short name of a field ("x", "vx", "ice_area", ...).
std::string_view field_name(Field f);

/// Values for one new element; the store derives mass, inertia and eta.
struct ElementInit {
  double x = 0, y = 0;         // position, m
  double vx = 0, vy = 0;       // velocity, m s-1
  double theta = 0, omega = 0; // angle (rad, anticlockwise), angular velocity (rad s-1)
  double radius = 0;           // footprint radius r, m
  double ice_area = 0;         // A, m2 (the element's power-diagram cell area at start)
  double ice_volume = 0;       // V, m3
  double snow_volume = 0;      // V_s, m3
  double surface_temperature = 271.35;  // T_s, K
  ElementKind kind = ElementKind::Mobile;
  std::int64_t id = -1;        // global id; -1 = assign the next free one
};

/// Material densities used to derive mass (PHYSICS §1): m = rho_i V + rho_s V_s, with the
/// thickness floored at h_min for the mass only.
struct MassParams {
  double rho_ice = 917.0;   // kg m-3
  double rho_snow = 330.0;  // kg m-3
  double h_min = 0.05;      // m
};

class ElementStore {
 public:
  AlignedVector<double> x, y, vx, vy, theta, omega, radius, ice_area, ice_volume, snow_volume,
      surface_temperature, mass, inertia, fx, fy, torque, eta;
  std::vector<std::uint8_t> kind;  // ElementKind
  std::vector<std::int64_t> id;

  std::size_t size() const { return id.size(); }
  bool empty() const { return id.empty(); }

  /// Append an element; returns its index. eta = pi r^2 / A; mass and inertia from MassParams.
  std::size_t add(const ElementInit& e);
  /// Keep elements whose keep[i] is true, in order. Returns the number removed.
  std::size_t compact(const std::vector<char>& keep);
  /// Reorder: new element k is old element perm[k] (perm is a permutation).
  void reorder(const std::vector<std::size_t>& perm);
  void reserve(std::size_t n);
  void clear();

  /// Recompute mass and inertia of every element from V, V_s, A, r (after thermo/ridging).
  void update_mass();
  /// The same for element i alone (update_mass() is this for every element).
  void derive_mass(std::size_t i);
  /// Recompute radius from ice area: r = sqrt(eta A / pi) (PHYSICS §1).
  void update_radius_from_area();
  void set_mass_params(const MassParams& p) { mass_params_ = p; }
  const MassParams& mass_params() const { return mass_params_; }

  double thickness(std::size_t i) const { return ice_volume[i] / ice_area[i]; }
  bool is_fixed(std::size_t i) const { return kind[i] == static_cast<std::uint8_t>(ElementKind::Fixed); }

  /// The next global id that add() will hand out (ids are never reused).
  std::int64_t next_id() const { return next_id_; }
  void set_next_id(std::int64_t n) { next_id_ = n; }

  /// A field by name.
  AlignedVector<double>& field(Field f);
  const AlignedVector<double>& field(Field f) const;

  /// Set the accumulated forces and torques to zero.
  void clear_forces();
  /// The same for elements [begin, end) only.
  void clear_forces(std::size_t begin, std::size_t end);

 private:
  MassParams mass_params_;
  std::int64_t next_id_ = 0;
};

}  // namespace floes
