#pragma once
// Sea-ice deformation diagnostics on a regular grid (VERIFICATION.md D10; the box test of
// Mehlmann et al. 2021, JAMES, and the deformation statistics of Bouchat & Tremblay 2017,
// JGR Oceans, and Hutter et al. 2019, The Cryosphere), from cell-centred ice velocities
// (the history fields siu, siv; or GridIceState::u, v).
//
// Strain rates at the centre of cell (i, j), by centred differences over the two neighbours
// (one-sided over the one that has a velocity when the other has none; a cell without a
// neighbour with a velocity along x or along y has no strain rate):
//   e11 = du/dx,  e22 = dv/dy,  e12 = (du/dy + dv/dx) / 2                          [s-1]
// and their invariants
//   divergence  D   = e11 + e22                         (positive: opening)
//   shear       S   = sqrt((e11 - e22)^2 + 4 e12^2)     (maximum shear strain rate)
//   total       eps = sqrt(D^2 + S^2)
// A rigid translation or rotation has D = S = 0; the differences are exact for a velocity
// linear in x and y.
//
// Statistics over the cells that have a strain rate (equal cells: plain means):
//   mean total deformation       <eps>
//   LKF area fraction            share of cells with eps > eps_lkf
//   PDF tail exponent            alpha of p(eps) ~ eps^-alpha for eps >= eps_min, by maximum
//                                likelihood (Clauset, Shalizi & Newman 2009, SIAM Review, eq. 3.1):
//                                alpha = 1 + n / sum_k ln(eps_k / eps_min) over the n tail cells.
#include <cstddef>
#include <vector>

namespace floes {

struct DeformationGrid {
  int nx = 0, ny = 0;     // cells; cell (i, j) is index j * nx + i
  double dx = 0, dy = 0;  // cell size, m
};

struct StrainRateFields {
  std::vector<double> divergence;  // D, s-1; NaN where undefined
  std::vector<double> shear;       // S, s-1
  std::vector<double> total;       // eps = sqrt(D^2 + S^2), s-1
};

/// Invariants of the strain rate of the cell-centred velocity (u, v) (m s-1; NaN: no ice or
/// land, the cell takes no part). Throws floes::Error when the sizes do not match the grid.
StrainRateFields strain_rate_invariants(const DeformationGrid& grid, const std::vector<double>& u,
                                        const std::vector<double>& v);

struct DeformationStatsParams {
  double lkf_threshold = 0.1 / 86400.0;  // eps_lkf, s-1 (0.1 day-1)
  double tail_min = 0.02 / 86400.0;      // eps_min of the power-law tail, s-1 (0.02 day-1)
};

struct DeformationStats {
  std::size_t cells = 0;       // cells with a strain rate
  double mean_total = 0;       // <eps>, s-1
  double mean_divergence = 0;  // <D>, s-1
  double mean_shear = 0;       // <S>, s-1
  double lkf_fraction = 0;     // share of cells with eps > eps_lkf, 1
  std::size_t tail_cells = 0;  // cells with eps >= eps_min
  double tail_exponent = 0;    // alpha (NaN with fewer than 2 tail cells), 1
};

DeformationStats deformation_statistics(const StrainRateFields& f, const DeformationStatsParams& p);

}  // namespace floes
