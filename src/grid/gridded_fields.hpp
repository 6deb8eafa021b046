#pragma once
// What a model hands the history writer each coupling step: named fields on the grid in the
// units they are written in (SIMIP units: siconc in %, the rest SI), plus scalar diagnostics.
// Plain data, so that any model (or a test) can fill it.
#include <map>
#include <string>
#include <vector>

namespace floes {

struct GriddedFields {
  double time = 0.0;  // end of the step, s since the output reference date
  double dt = 0.0;    // step length, s (the fields are the step's values over (time - dt, time])
  /// name -> values on the grid (index j * nx + i); NaN where undefined (land, or no ice for
  /// fields defined over ice only).
  std::map<std::string, std::vector<double>> fields;
  /// name -> value, e.g. "floes_element_area" (m2).
  std::map<std::string, double> scalars;
};

}  // namespace floes
