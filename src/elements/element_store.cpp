#include "elements/element_store.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/constants.hpp"

namespace floes {

namespace {
constexpr std::array<std::string_view, kFieldCount> kFieldNames = {
    "x", "y", "vx", "vy", "theta", "omega", "radius", "ice_area", "ice_volume", "snow_volume",
    "surface_temperature", "mass", "inertia", "fx", "fy", "torque", "eta"};
}

std::string_view field_name(Field f) { return kFieldNames[static_cast<int>(f)]; }

AlignedVector<double>& ElementStore::field(Field f) {
  switch (f) {
    case Field::X: return x;
    case Field::Y: return y;
    case Field::Vx: return vx;
    case Field::Vy: return vy;
    case Field::Theta: return theta;
    case Field::Omega: return omega;
    case Field::Radius: return radius;
    case Field::IceArea: return ice_area;
    case Field::IceVolume: return ice_volume;
    case Field::SnowVolume: return snow_volume;
    case Field::SurfaceTemperature: return surface_temperature;
    case Field::Mass: return mass;
    case Field::Inertia: return inertia;
    case Field::Fx: return fx;
    case Field::Fy: return fy;
    case Field::Torque: return torque;
    case Field::Eta: return eta;
    case Field::Count: break;
  }
  throw std::logic_error("ElementStore::field: no such field");
}

const AlignedVector<double>& ElementStore::field(Field f) const {
  return const_cast<ElementStore*>(this)->field(f);
}

void ElementStore::derive_mass(std::size_t i) {
  const double area = ice_area[i];
  const double h = area > 0 ? std::max(ice_volume[i] / area, mass_params_.h_min)
                            : mass_params_.h_min;
  mass[i] = mass_params_.rho_ice * h * area + mass_params_.rho_snow * snow_volume[i];
  inertia[i] = 0.5 * mass[i] * radius[i] * radius[i];
}

std::size_t ElementStore::add(const ElementInit& e) {
  if (!(e.radius > 0) || !(e.ice_area > 0)) {
    throw std::invalid_argument("ElementStore::add: radius and ice area must be positive");
  }
  const std::int64_t gid = e.id >= 0 ? e.id : next_id_;
  next_id_ = std::max(next_id_, gid + 1);
  x.push_back(e.x);
  y.push_back(e.y);
  vx.push_back(e.vx);
  vy.push_back(e.vy);
  theta.push_back(e.theta);
  omega.push_back(e.omega);
  radius.push_back(e.radius);
  ice_area.push_back(e.ice_area);
  ice_volume.push_back(e.ice_volume);
  snow_volume.push_back(e.snow_volume);
  surface_temperature.push_back(e.surface_temperature);
  mass.push_back(0.0);
  inertia.push_back(0.0);
  fx.push_back(0.0);
  fy.push_back(0.0);
  torque.push_back(0.0);
  eta.push_back(constants::kPi * e.radius * e.radius / e.ice_area);
  kind.push_back(static_cast<std::uint8_t>(e.kind));
  id.push_back(gid);
  derive_mass(size() - 1);
  return size() - 1;
}

namespace {
template <class V>
void keep_where(V& v, const std::vector<char>& keep) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (keep[i]) v[k++] = v[i];
  }
  v.resize(k);
}
template <class V>
void permute(V& v, const std::vector<std::size_t>& perm, V& scratch) {
  scratch.resize(v.size());
  for (std::size_t k = 0; k < perm.size(); ++k) scratch[k] = v[perm[k]];
  v.swap(scratch);
}
}  // namespace

std::size_t ElementStore::compact(const std::vector<char>& keep) {
  if (keep.size() != size()) throw std::invalid_argument("ElementStore::compact: size mismatch");
  const std::size_t before = size();
  for (int f = 0; f < kFieldCount; ++f) keep_where(field(static_cast<Field>(f)), keep);
  keep_where(kind, keep);
  keep_where(id, keep);
  return before - size();
}

void ElementStore::reorder(const std::vector<std::size_t>& perm) {
  if (perm.size() != size()) throw std::invalid_argument("ElementStore::reorder: size mismatch");
  AlignedVector<double> scratch;
  for (int f = 0; f < kFieldCount; ++f) permute(field(static_cast<Field>(f)), perm, scratch);
  std::vector<std::uint8_t> sk;
  permute(kind, perm, sk);
  std::vector<std::int64_t> si;
  permute(id, perm, si);
}

void ElementStore::reserve(std::size_t n) {
  for (int f = 0; f < kFieldCount; ++f) field(static_cast<Field>(f)).reserve(n);
  kind.reserve(n);
  id.reserve(n);
}

void ElementStore::clear() {
  for (int f = 0; f < kFieldCount; ++f) field(static_cast<Field>(f)).clear();
  kind.clear();
  id.clear();
}

void ElementStore::update_mass() {
  for (std::size_t i = 0; i < size(); ++i) derive_mass(i);
}

void ElementStore::update_radius_from_area() {
  for (std::size_t i = 0; i < size(); ++i) {
    radius[i] = std::sqrt(eta[i] * ice_area[i] / constants::kPi);
  }
}

void ElementStore::clear_forces() {
  clear_forces(0, size());
}

void ElementStore::clear_forces(std::size_t begin, std::size_t end) {
  for (auto* f : {&fx, &fy, &torque}) std::fill(f->begin() + begin, f->begin() + end, 0.0);
}

}  // namespace floes
