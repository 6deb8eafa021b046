#pragma once
// Initial elements from files: the floes element file (text / CSV, format in
// docs/user-guide-elements.md) and LAMMPS data files (atom_style sphere).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "elements/packing.hpp"

namespace floes {

/// Contents of an element file: discs plus the optional columns that were present.
struct ElementFileData {
  Packing discs;           // x, y (m), r (m)
  ElementColumns columns;  // thickness always filled; others empty when the column is absent
};

/// Read an element file: '#' starts a comment, blank lines are skipped, the first other line
/// is a header of column names, each later line one element; fields are separated by commas
/// and/or white space. Required columns: x, y, r, thickness; optional: snow_depth, vx, vy,
/// kind (mobile | fixed, or 0 | 1), area. Values in SI units (m, m s-1, m2).
/// Throws InputError naming the file and line for a missing file, missing or unknown or
/// repeated column, wrong field count, bad number, non-positive r or negative thickness.
ElementFileData read_element_file(const std::string& path);

/// The same from text; `source` names it in messages.
ElementFileData parse_element_file(std::string_view text, const std::string& source);

/// Write discs and columns as an element file that read_element_file reads back exactly
/// (17 significant digits). Columns that are empty are left out, except thickness, which
/// is written as `thickness` for every element when the column is empty. Throws InputError
/// when the file cannot be written.
void write_element_file(const std::string& path, const Packing& discs,
                        const ElementColumns& columns, double thickness = 1.0);

/// Atoms of a LAMMPS data file (as written by write_data for atom_style sphere).
struct LammpsData {
  Packing discs;                 // x, y, r = diameter / 2 (LAMMPS units)
  std::vector<std::int64_t> id;  // atom ids
  std::vector<int> type;         // atom types
  std::vector<double> density;   // as in the file
  std::vector<double> vx, vy;    // from the Velocities section (zeros if absent)
  std::vector<double> omega;     // z angular velocity from Velocities (zeros if absent)
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0, zlo = 0, zhi = 0;  // box
};

/// Read a LAMMPS data file: header counts and box, the Atoms section of atom_style sphere
/// ("id type diameter density x y z [ix iy iz]"), the Velocities section when present
/// ("id vx vy vz wx wy wz"); other sections are skipped. Atoms come out sorted by id.
/// Throws InputError naming the file and line (triclinic box, other atom style, bad line).
LammpsData read_lammps_data(const std::string& path);

}  // namespace floes
