#pragma once
// Unit conversion with UDUNITS-2: "25 km" -> 25000 m, "degC" -> "K", "mm/day" -> "kg m-2 s-1"
// (the last needs a density; callers handle water-equivalent rates themselves).
#include <string>

namespace floes {

/// Factor and offset that convert a value in unit `from` to unit `to`: to = scale * from + offset.
struct UnitConversion {
  double scale = 1.0;
  double offset = 0.0;
  double operator()(double v) const { return scale * v + offset; }
};

/// True when both strings parse and the units are convertible.
bool units_convertible(const std::string& from, const std::string& to);

/// Conversion from `from` to `to`; throws floes::Error naming `context` when a unit does not
/// parse or the two are not convertible (e.g. "m" to "s").
UnitConversion unit_conversion(const std::string& from, const std::string& to,
                               const std::string& context);

}  // namespace floes
