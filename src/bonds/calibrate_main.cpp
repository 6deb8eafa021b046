// floes_calibrate: bond stiffnesses for a continuum (E, nu) by the hexagonal-lattice
// calibration, and the effective modulus and Poisson ratio of a bonded packing measured by a
// uniaxial-strain test (docs/science-bonds.md §3-4).
//
//   floes_calibrate --E 1e9 --nu 0.3 --h 1 --spacing 1000          (hexagonal lattice)
//   floes_calibrate --E 1e9 --nu 0.3 --packing discs.csv --box 0 0 1e5 1e5 [--gap 0.01]
// A packing file has one disc per line: x y r (m), comma or blank separated; the box is
// doubly periodic.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "bonds/calibrate.hpp"
#include "bonds/lattice.hpp"
#include "contact/calibration.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
  using namespace floes;
  CLI::App app{"Hopkins bond calibration: bond stiffnesses and effective elastic constants"};
  double E = 1e9, nu = 0.3, h = 1.0, spacing = 1000.0, gap = 0.01, strain = 1e-6;
  std::size_t n = 12;
  std::string packing, calib = "hexagonal";
  std::vector<double> box;
  app.add_option("--E", E, "continuum Young's modulus, Pa");
  app.add_option("--nu", nu, "continuum Poisson ratio (hexagonal calibration: <= 1/3)");
  app.add_option("--h", h, "ice thickness, m");
  app.add_option("--spacing", spacing, "hexagonal lattice spacing d, m");
  app.add_option("--n", n, "hexagonal lattice size n x n (n even)");
  app.add_option("--calibration", calib, "hexagonal or direct")
      ->check(CLI::IsMember({"hexagonal", "direct"}));
  app.add_option("--packing", packing, "packing file: x y r per line (m)");
  app.add_option("--box", box, "periodic box of the packing: xmin ymin xmax ymax (m)")->expected(4);
  app.add_option("--gap", gap, "bond discs closer than gap * min(r_i, r_j)");
  app.add_option("--strain", strain, "applied uniaxial strain");
  CLI11_PARSE(app, argc, argv);
  try {
    HopkinsParams p;
    p.E = E;
    p.nu = nu;
    p.calibration = calib == "direct" ? BondCalibration::Direct : BondCalibration::Hexagonal;
    ElementStore e;
    Domain dom;
    HopkinsContact c(p);
    if (packing.empty()) {
      HexLatticeSpec s;
      s.nx = s.ny = n + (n % 2);
      s.spacing = spacing;
      s.thickness = h;
      s.periodic_x = s.periodic_y = true;
      HexLattice lat = make_hex_lattice(e, s);
      dom = lat.domain;
      c.bonds().create_from_edges(e, dom, lat.edges);
      if (p.calibration == BondCalibration::Hexagonal) {
        const HexCalibrated k = hexagonal_bond_stiffness(E, nu, h, spacing / std::sqrt(3.0));
        std::printf(
            "hexagonal calibration: k_n = %.6g N m-2, k_s = %.6g N m-2 "
            "(E_b = %.6g Pa, G_b = %.6g Pa at l0 = %g m, L = l0/sqrt3)\n",
            k.k_n, k.k_s, k.k_n * spacing / h, k.k_s * spacing / h, spacing);
      }
    } else {
      if (box.size() != 4) throw Error("--packing needs --box xmin ymin xmax ymax");
      std::ifstream in(packing);
      if (!in) throw InputError(packing + ": cannot open the packing file");
      dom = Domain{box[0], box[2], box[1], box[3], true, true};
      std::string line;
      int ln = 0;
      while (std::getline(in, line)) {
        ++ln;
        for (char& ch : line)
          if (ch == ',') ch = ' ';
        std::istringstream ss(line);
        double x, y, r;
        if (!(ss >> x >> y >> r)) {
          if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
          throw InputError(packing + ":" + std::to_string(ln) + ": expected 'x y r'");
        }
        ElementInit ei;
        ei.x = x;
        ei.y = y;
        ei.radius = r;
        ei.ice_area = 3.14159265358979 * r * r;
        ei.ice_volume = ei.ice_area * h;
        e.add(ei);
      }
      double rmin = 1e300;
      for (double r : e.radius) rmin = std::min(rmin, r);
      c.bonds().create_by_gap(e, dom, gap * rmin);
    }
    const ElasticResponse r = measure_elastic_response(e, c.bonds(), dom, p, {strain});
    std::printf("elements %zu, bonds %zu, relaxation steps %zu (residual %.2e)\n", e.size(),
                c.bonds().size(), r.relax_steps, r.residual);
    std::printf("C11 = %.6g N m-1, C12 = %.6g N m-1\n", r.C11, r.C12);
    std::printf("effective E h = %.6g N m-1, E = %.6g Pa (target %.6g), nu = %.6f (target %.6f)\n",
                r.E_2d, r.E, E, r.nu, nu);
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "floes_calibrate: %s\n", ex.what());
    return 1;
  }
  return 0;
}
