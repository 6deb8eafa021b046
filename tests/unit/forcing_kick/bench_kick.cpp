// floes_bench_kick: nanoseconds per element-kick of the implicit drag + Coriolis half kick,
// the 2-D Newton solver against the quartic solver at every instruction-set level the CPU has,
// side by side (interleaved repetitions, medians), on arctic_basin-like inputs
// (docs/results/kick.md):
//   25 km elements (ice area 0.5–1 of π r²), 0.25–4 m ice, 10 % fixed coast elements,
//   wind 0–17 m/s, contact/bond forces up to 1 N per m² of ice, a 2 cm/s current, ice drifting
//   at up to 0.3 m/s, f at 80° N, θ_w = 0, τ = dt/2 = 7 s (the 13.9 s sub-step).
//
// Two starts: "cold", each element's velocity random (the kick changes it by up to 0.3 m/s),
// and "warm", the velocity of 200 earlier kicks under the same forces (near the steady drift)
// with the forces then changed by up to 1 % (a sub-step of a slowly changing pack).
//
//   floes_bench_kick [--n 10000] [--reps 301] [--tau 7] [--theta 0] [--seed 1]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "forcing/external_forces.hpp"
#include "forcing/ocean_kick.hpp"

using namespace floes;

namespace {

double arg(int argc, char** argv, const char* name, double def) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], name) == 0) return std::atof(argv[i + 1]);
  }
  return def;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = static_cast<std::size_t>(arg(argc, argv, "--n", 10000));
  const int reps = static_cast<int>(arg(argc, argv, "--reps", 301));
  const double tau = arg(argc, argv, "--tau", 7.0);
  const double theta = arg(argc, argv, "--theta", 0.0) * 3.14159265358979323846 / 180.0;
  std::mt19937_64 rng(static_cast<std::uint64_t>(arg(argc, argv, "--seed", 1)));
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double pi = 3.14159265358979323846, r = 25e3;

  std::vector<double> mass(n), inertia(n), area(n), fx(n), fy(n), fxe(n), fye(n), torque(n), uw(n),
      vw(n), cor(n, coriolis_parameter(80.0)), vx(n), vy(n), omega(n), sx(n), sy(n);
  std::vector<std::uint8_t> mobile(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool fixed = u01(rng) < 0.1;
    const double a = (fixed ? 0.25 : 0.5 + 0.5 * u01(rng)) * pi * r * r;
    const double h = 0.25 + 3.75 * u01(rng);
    area[i] = a;
    mass[i] = 917.0 * h * a;
    inertia[i] = 0.5 * mass[i] * r * r;
    const double wind = 17.0 * u01(rng), wa = 2 * pi * u01(rng);
    double tx, ty;
    air_stress(AirDragParams{}, wind * std::cos(wa), wind * std::sin(wa), tx, ty);
    fxe[i] = tx * a;
    fye[i] = ty * a;
    const double fc = u01(rng), fa = 2 * pi * u01(rng);
    fx[i] = fc * std::cos(fa) * a;
    fy[i] = fc * std::sin(fa) * a;
    torque[i] = 1e-3 * fc * a * r;
    const double ca = 2 * pi * u01(rng);
    uw[i] = 0.02 * std::cos(ca);
    vw[i] = 0.02 * std::sin(ca);
    mobile[i] = fixed ? 0 : 1;
    const double sp = 0.3 * u01(rng), va = 2 * pi * u01(rng);
    vx[i] = fixed ? 0.0 : sp * std::cos(va);
    vy[i] = fixed ? 0.0 : sp * std::sin(va);
    omega[i] = fixed ? 0.0 : 1e-7 * (u01(rng) - 0.5);
  }
  OceanDragParams ocean;
  ocean.turning_angle = theta;
  KickArrays k{n,           mass.data(), inertia.data(), area.data(),   fx.data(),
               fy.data(),   fxe.data(),  fye.data(),     torque.data(), uw.data(),
               vw.data(),   cor.data(),  mobile.data(),  vx.data(),     vy.data(),
               omega.data()};
  k.stress_x = sx.data();
  k.stress_y = sy.data();
  k.stress_weight = 0.5;
  std::printf("floes_bench_kick: %zu elements, tau %g s, theta %g deg, %d interleaved reps\n", n,
              tau, theta * 180.0 / pi, reps);
  auto run = [&](const char* label) {
    const std::vector<double> vx0 = vx, vy0 = vy, om0 = omega;
    struct Solver {
      std::string name;
      bool newton;
      Isa isa;
      std::vector<double> ns;
    };
    std::vector<Solver> solvers{{"newton", true, Isa::Baseline, {}},
                                {"quartic-baseline", false, Isa::Baseline, {}}};
    if (isa_supported(Isa::Avx2)) solvers.push_back({"quartic-avx2", false, Isa::Avx2, {}});
    if (isa_supported(Isa::Avx512)) solvers.push_back({"quartic-avx512", false, Isa::Avx512, {}});
    std::size_t fallbacks = 0;
    double max_diff = 0.0;
    std::vector<double> vx_newton;
    for (int rep = 0; rep < reps; ++rep) {
      for (Solver& s : solvers) {
        std::copy(vx0.begin(), vx0.end(), vx.begin());
        std::copy(vy0.begin(), vy0.end(), vy.begin());
        std::copy(om0.begin(), om0.end(), omega.begin());
        const auto t0 = std::chrono::steady_clock::now();
        if (s.newton) {
          half_kick_newton(KickKind::DragCoriolis, ocean, k, tau);
        } else {
          half_kick_quartic(KickKind::DragCoriolis, ocean, k, tau, s.isa, &fallbacks);
        }
        const auto t1 = std::chrono::steady_clock::now();
        s.ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() /
                       static_cast<double>(n));
        if (rep == 0 && s.newton) vx_newton = vx;
        if (rep == 0 && !s.newton) {
          for (std::size_t i = 0; i < n; ++i) {
            max_diff = std::max(max_diff, std::fabs(vx[i] - vx_newton[i]) /
                                              (std::fabs(vx_newton[i]) + std::fabs(uw[i]) + 1e-30));
          }
        }
      }
    }
    std::printf(" %s start:\n", label);
    const double base = median(solvers[0].ns);
    for (const Solver& s : solvers) {
      const double m = median(s.ns);
      std::printf("  %-18s %7.2f ns per element-kick  (%.2fx newton)\n", s.name.c_str(), m,
                  base / m);
    }
    std::printf(
        "  quartic fallbacks to newton: %zu of %zu; max |vx quartic - vx newton| / "
        "(|vx| + |u_w|): %.1e\n",
        fallbacks, n, max_diff);
    std::copy(vx0.begin(), vx0.end(), vx.begin());
    std::copy(vy0.begin(), vy0.end(), vy.begin());
    std::copy(om0.begin(), om0.end(), omega.begin());
  };
  run("cold");
  KickArrays settle = k;
  settle.stress_x = settle.stress_y = nullptr;
  for (int i = 0; i < 200; ++i) half_kick_newton(KickKind::DragCoriolis, ocean, settle, tau);
  for (std::size_t i = 0; i < n; ++i) {
    fx[i] *= 1.0 + 0.01 * (2.0 * u01(rng) - 1.0);
    fy[i] *= 1.0 + 0.01 * (2.0 * u01(rng) - 1.0);
  }
  run("warm");
  return 0;
}
