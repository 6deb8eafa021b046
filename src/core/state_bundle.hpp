#pragma once
// A named bundle of state arrays and scalars: what a restart file holds. Components write
// their state into a bundle and read it back; src/io writes a bundle to netCDF. Keeping the
// bundle in core lets the model save and restore itself without including io.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace floes {

struct StateBundle {
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<std::int64_t>> integers;
  std::map<std::string, std::string> texts;  // e.g. version, config echo
};

}  // namespace floes
