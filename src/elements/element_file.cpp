#include "elements/element_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <string_view>

#include "core/aligned_vector.hpp"
#include "core/error.hpp"

namespace floes {

namespace {

// The whole file in one buffer, sized once and (when large) in huge pages: a 1M-element file
// is ~140 MB, and growing a string stream's buffer, then copying it out, faulted in three
// times that in 4 KiB pages.
AlignedVector<char> read_text(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) {
    throw InputError(path + ": cannot open " + what + " (check packing.file or the path given)");
  }
  const std::streamoff size = in.tellg();
  AlignedVector<char> text(size > 0 ? static_cast<std::size_t>(size) : 0);
  in.seekg(0);
  if (size > 0 && !in.read(text.data(), size)) throw InputError(path + ": cannot read " + what);
  return text;
}

std::string_view view(const AlignedVector<char>& text) {
  return {text.data(), text.size()};
}

/// The lines of `text` (views into it, without the '\r' of a CRLF ending).
std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  lines.reserve(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
  std::size_t p = 0;
  while (p <= text.size()) {
    std::size_t e = text.find('\n', p);
    if (e == std::string_view::npos) e = text.size();
    std::string_view l = text.substr(p, e - p);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    lines.push_back(l);
    p = e + 1;
  }
  return lines;
}

/// Fields separated by commas and/or white space, into `out` (views into `line`).
void split_fields(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0, len = 0;  // the field being read: line[start, start + len)
  bool pending_comma = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char ch = line[k];
    if (ch == ',' || ch == ' ' || ch == '\t') {
      if (len > 0) {
        out.push_back(line.substr(start, len));
        len = 0;
        pending_comma = false;
      }
      if (ch == ',') {
        if (pending_comma) out.emplace_back();  // an empty field between two commas
        pending_comma = true;
      }
    } else {
      if (len == 0) start = k;
      ++len;
      pending_comma = false;
    }
  }
  if (len > 0) out.push_back(line.substr(start, len));
}

std::string_view strip_comment(std::string_view line) {
  const std::size_t h = line.find('#');
  return h == std::string_view::npos ? line : line.substr(0, h);
}

bool blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\t'; });
}

bool parse_double(std::string_view s, double& v) {
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  const auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e && std::isfinite(v);
}

bool parse_int(std::string_view s, std::int64_t& v) {
  const char* b = s.data();
  const char* e = b + s.size();
  const auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e;
}

std::string lower(std::string_view v) {
  std::string s(v);
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

enum Column { kX, kY, kR, kThickness, kSnowDepth, kVx, kVy, kKind, kArea, kColumnCount };
constexpr const char* kColumnNames[kColumnCount] = {"x",  "y",  "r",    "thickness", "snow_depth",
                                                    "vx", "vy", "kind", "area"};

}  // namespace

ElementFileData parse_element_file(std::string_view text, const std::string& source) {
  const std::vector<std::string_view> lines = split_lines(text);
  std::vector<std::string_view> f;  // the fields of a line, reused
  std::vector<int> col_of(kColumnCount, -1);
  std::size_t ncols = 0;
  std::size_t header_line = 0;
  ElementFileData data;
  ElementColumns& c = data.columns;
  for (std::size_t ln = 0; ln < lines.size(); ++ln) {
    const std::string_view body = strip_comment(lines[ln]);
    if (blank(body)) continue;
    split_fields(body, f);
    const auto where = [&] { return source + ":" + std::to_string(ln + 1) + ": "; };
    if (header_line == 0) {
      header_line = ln + 1;
      ncols = f.size();
      for (std::size_t k = 0; k < f.size(); ++k) {
        const std::string name = lower(f[k]);
        const auto* it = std::find_if(std::begin(kColumnNames), std::end(kColumnNames),
                                      [&](const char* n) { return name == n; });
        if (it == std::end(kColumnNames)) {
          throw InputError(where() + "unknown column '" + std::string(f[k]) +
                           "' in the header (columns: x, y, r, thickness [required], "
                           "snow_depth, vx, vy, kind, area)");
        }
        const int id = static_cast<int>(it - std::begin(kColumnNames));
        if (col_of[id] >= 0) {
          throw InputError(where() + "column '" + std::string(f[k]) + "' appears twice");
        }
        col_of[id] = static_cast<int>(k);
      }
      for (int id : {kX, kY, kR, kThickness}) {
        if (col_of[id] < 0) {
          throw InputError(where() + "the header lacks the required column '" +
                           std::string(kColumnNames[id]) +
                           "' (required: x, y, r, thickness; first non-comment line)");
        }
      }
      continue;
    }
    if (f.size() != ncols) {
      throw InputError(where() + "expected " + std::to_string(ncols) +
                       " fields (as in the header "
                       "on line " +
                       std::to_string(header_line) + "), found " + std::to_string(f.size()));
    }
    double v[kColumnCount] = {};
    ElementKind kind = ElementKind::Mobile;
    for (int id = 0; id < kColumnCount; ++id) {
      if (col_of[id] < 0) continue;
      const std::string_view s = f[static_cast<std::size_t>(col_of[id])];
      if (id == kKind) {
        const std::string k = lower(s);
        if (k == "mobile" || k == "0") {
          kind = ElementKind::Mobile;
        } else if (k == "fixed" || k == "1") {
          kind = ElementKind::Fixed;
        } else {
          throw InputError(where() + "column 'kind': '" + std::string(s) +
                           "' is not mobile, fixed, 0 or 1");
        }
        continue;
      }
      if (!parse_double(s, v[id])) {
        throw InputError(where() + "column '" + kColumnNames[id] + "': cannot read '" +
                         std::string(s) + "' as a number");
      }
    }
    if (!(v[kR] > 0)) throw InputError(where() + "column 'r': radius must be positive");
    if (v[kThickness] < 0) throw InputError(where() + "column 'thickness': must not be negative");
    if (col_of[kSnowDepth] >= 0 && v[kSnowDepth] < 0) {
      throw InputError(where() + "column 'snow_depth': must not be negative");
    }
    if (col_of[kArea] >= 0 && !(v[kArea] > 0)) {
      throw InputError(where() + "column 'area': must be positive");
    }
    data.discs.push(v[kX], v[kY], v[kR]);
    c.thickness.push_back(v[kThickness]);
    if (col_of[kSnowDepth] >= 0) c.snow_depth.push_back(v[kSnowDepth]);
    if (col_of[kVx] >= 0) c.vx.push_back(v[kVx]);
    if (col_of[kVy] >= 0) c.vy.push_back(v[kVy]);
    if (col_of[kArea] >= 0) c.area.push_back(v[kArea]);
    if (col_of[kKind] >= 0) c.kind.push_back(kind);
  }
  if (header_line == 0) {
    throw InputError(source + ": no header line (expected column names x, y, r, thickness, ...)");
  }
  return data;
}

ElementFileData read_element_file(const std::string& path) {
  return parse_element_file(view(read_text(path, "element file")), path);
}

void write_element_file(const std::string& path, const Packing& discs, const ElementColumns& c,
                        double thickness) {
  const std::size_t n = discs.size();
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write the element file");
  out.precision(17);
  out << "# floes element file: x (m), y (m), r (m), thickness (m)";
  const auto use = [n](const auto& v) { return v.size() == n && n > 0; };
  if (use(c.snow_depth)) out << ", snow_depth (m)";
  if (use(c.vx)) out << ", vx (m s-1)";
  if (use(c.vy)) out << ", vy (m s-1)";
  if (use(c.kind)) out << ", kind";
  if (use(c.area)) out << ", area (m2)";
  out << "\nx,y,r,thickness";
  if (use(c.snow_depth)) out << ",snow_depth";
  if (use(c.vx)) out << ",vx";
  if (use(c.vy)) out << ",vy";
  if (use(c.kind)) out << ",kind";
  if (use(c.area)) out << ",area";
  out << "\n";
  for (std::size_t k = 0; k < n; ++k) {
    out << discs.x[k] << ',' << discs.y[k] << ',' << discs.r[k] << ','
        << (use(c.thickness) ? c.thickness[k] : thickness);
    if (use(c.snow_depth)) out << ',' << c.snow_depth[k];
    if (use(c.vx)) out << ',' << c.vx[k];
    if (use(c.vy)) out << ',' << c.vy[k];
    if (use(c.kind)) out << ',' << (c.kind[k] == ElementKind::Fixed ? "fixed" : "mobile");
    if (use(c.area)) out << ',' << c.area[k];
    out << '\n';
  }
  if (!out) throw InputError(path + ": writing the element file failed");
}

LammpsData read_lammps_data(const std::string& path) {
  const AlignedVector<char> text = read_text(path, "LAMMPS data file");
  const std::vector<std::string_view> lines = split_lines(view(text));
  std::vector<std::string_view> f;  // the fields of a line, reused
  LammpsData d;
  std::int64_t natoms = -1;
  bool have_x = false, have_y = false;
  std::size_t ln = 1;  // line 1 is the title
  auto where = [&](std::size_t l) { return path + ":" + std::to_string(l + 1) + ": "; };
  // Header: counts and box, up to the first section title (a line starting with a letter).
  for (; ln < lines.size(); ++ln) {
    const std::string_view body = strip_comment(lines[ln]);
    if (blank(body)) continue;
    split_fields(body, f);
    if (std::isalpha(static_cast<unsigned char>(f[0][0]))) break;
    const auto num = [&](std::size_t k) {
      double v;
      if (k >= f.size() || !parse_double(f[k], v)) {
        throw InputError(where(ln) + "cannot read the header line '" + std::string(lines[ln]) +
                         "'");
      }
      return v;
    };
    if (f.size() == 2 && f[1] == "atoms") {
      if (!parse_int(f[0], natoms) || natoms < 0) {
        throw InputError(where(ln) + "bad atom count '" + std::string(f[0]) + "'");
      }
    } else if (f.size() == 4 && f[2] == "xlo" && f[3] == "xhi") {
      d.xlo = num(0);
      d.xhi = num(1);
      have_x = true;
    } else if (f.size() == 4 && f[2] == "ylo" && f[3] == "yhi") {
      d.ylo = num(0);
      d.yhi = num(1);
      have_y = true;
    } else if (f.size() == 4 && f[2] == "zlo" && f[3] == "zhi") {
      d.zlo = num(0);
      d.zhi = num(1);
    } else if (f.size() == 6 && f[3] == "xy") {
      if (num(0) != 0 || num(1) != 0 || num(2) != 0) {
        throw InputError(where(ln) + "triclinic boxes are not supported (xy xz yz must be 0)");
      }
    }
  }
  if (natoms < 0) throw InputError(path + ": the header has no 'N atoms' line");
  if (!have_x || !have_y) throw InputError(path + ": the header lacks 'xlo xhi' or 'ylo yhi'");

  struct Atom {
    std::int64_t id;
    int type;
    double diameter, density, x, y;
  };
  std::vector<Atom> atoms;
  std::map<std::int64_t, std::array<double, 3>> vel;  // vx, vy, wz
  std::string section;
  std::size_t atoms_line = 0;
  for (; ln < lines.size(); ++ln) {
    const std::string_view raw = lines[ln];
    const std::string_view body = strip_comment(raw);
    if (blank(body)) continue;
    split_fields(body, f);
    if (std::isalpha(static_cast<unsigned char>(f[0][0]))) {
      section = body.substr(0, body.find_last_not_of(" \t") + 1);
      section = section.substr(section.find_first_not_of(" \t"));
      if (section == "Atoms") {
        atoms_line = ln;
        const std::size_t h = raw.find('#');
        if (h != std::string::npos) {
          std::string style(raw.substr(h + 1));
          style.erase(0, style.find_first_not_of(" \t"));
          style.erase(style.find_last_not_of(" \t") + 1);
          if (style != "sphere") {
            throw InputError(where(ln) + "Atoms section of atom_style '" + style +
                             "'; only atom_style sphere (id type diameter density x y z) is read");
          }
        }
      }
      continue;
    }
    if (section == "Atoms") {
      if (f.size() != 7 && f.size() != 10) {
        throw InputError(where(ln) +
                         "an atom_style sphere line has 7 fields (id type diameter "
                         "density x y z) or 10 (with image flags), found " +
                         std::to_string(f.size()));
      }
      Atom a{};
      std::int64_t type = 0;
      double z = 0;
      if (!parse_int(f[0], a.id) || !parse_int(f[1], type) || !parse_double(f[2], a.diameter) ||
          !parse_double(f[3], a.density) || !parse_double(f[4], a.x) || !parse_double(f[5], a.y) ||
          !parse_double(f[6], z)) {
        throw InputError(where(ln) + "cannot read the atom line '" + std::string(raw) + "'");
      }
      if (!(a.diameter > 0)) {
        throw InputError(where(ln) + "atom " + std::string(f[0]) + " has diameter " +
                         std::string(f[2]) + "; discs need a positive diameter");
      }
      a.type = static_cast<int>(type);
      atoms.push_back(a);
    } else if (section == "Velocities") {
      if (f.size() != 7) {
        throw InputError(where(ln) +
                         "a sphere Velocities line has 7 fields (id vx vy vz wx wy "
                         "wz), found " +
                         std::to_string(f.size()));
      }
      std::int64_t id;
      double v[6];
      bool ok = parse_int(f[0], id);
      for (int k = 0; k < 6 && ok; ++k) ok = parse_double(f[static_cast<std::size_t>(k) + 1], v[k]);
      if (!ok) {
        throw InputError(where(ln) + "cannot read the velocity line '" + std::string(raw) + "'");
      }
      vel[id] = {v[0], v[1], v[5]};
    }
  }
  if (atoms_line == 0) throw InputError(path + ": no Atoms section");
  if (static_cast<std::int64_t>(atoms.size()) != natoms) {
    throw InputError(where(atoms_line) + "the Atoms section has " + std::to_string(atoms.size()) +
                     " lines but the header says " + std::to_string(natoms) + " atoms");
  }
  std::sort(atoms.begin(), atoms.end(), [](const Atom& p, const Atom& q) { return p.id < q.id; });
  for (std::size_t k = 1; k < atoms.size(); ++k) {
    if (atoms[k].id == atoms[k - 1].id) {
      throw InputError(path + ": atom id " + std::to_string(atoms[k].id) + " appears twice");
    }
  }
  for (const Atom& a : atoms) {
    d.discs.push(a.x, a.y, 0.5 * a.diameter);
    d.id.push_back(a.id);
    d.type.push_back(a.type);
    d.density.push_back(a.density);
    const auto it = vel.find(a.id);
    d.vx.push_back(it == vel.end() ? 0.0 : it->second[0]);
    d.vy.push_back(it == vel.end() ? 0.0 : it->second[1]);
    d.omega.push_back(it == vel.end() ? 0.0 : it->second[2]);
  }
  return d;
}

}  // namespace floes
