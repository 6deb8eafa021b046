// No fused multiply-add contraction anywhere in this file: the AVX2 and AVX-512 instances of
// the pair loop (neighbors/isa.hpp) then give bit-for-bit the results of the baseline one,
// whatever the CPU. (Placed before the includes so that inlined helpers see the same option.)
#pragma GCC optimize("fp-contract=off")
#include "contact/hooke.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>

#include "contact/window_pack.hpp"
#include "core/error.hpp"

namespace floes {

HookeParams HookeParams::lammps(double kn, double gamma_n, double mu, bool tangential_damping) {
  HookeParams p;
  p.kn = kn;
  p.kt = 2.0 / 7.0 * kn;
  p.gamma_n = gamma_n;
  p.gamma_t = tangential_damping ? 0.5 * gamma_n : 0.0;
  p.mu = mu;
  p.tangential_damping = tangential_damping;
  return p;
}

HookeParams HookeParams::from_damping_ratio(double kn, double zeta, double m_eff, double mu) {
  if (!(zeta >= 0 && zeta < 1)) {
    std::ostringstream msg;
    msg << "hooke damping ratio zeta must be in [0, 1) (got " << zeta << ")";
    throw ConfigError(msg.str());
  }
  if (!(m_eff > 0) || !(kn > 0)) {
    throw ConfigError("hooke: kn and the reduced mass must be > 0 to set gamma_n from zeta");
  }
  return lammps(kn, 2.0 * zeta * std::sqrt(kn / m_eff), mu, true);
}

void HookeParams::validate() const {
  auto check = [](double v, const char* name, const char* units) {
    if (!(v >= 0) || !std::isfinite(v)) {
      std::ostringstream msg;
      msg << "hooke contact parameter " << name << " must be finite and >= 0 " << units
          << " (got " << v << ")";
      throw ConfigError(msg.str());
    }
  };
  check(kn, "kn", "N m-1");
  check(kt, "kt", "N m-1");
  check(gamma_n, "gamma_n", "s-1");
  check(gamma_t, "gamma_t", "s-1");
  check(mu, "mu", "");
}

HookeContact::HookeContact(const HookeParams& params) : params_(params), isa_(cpu_isa()) {
  params_.validate();
  if (!params_.tangential_damping) params_.gamma_t = 0.0;
}

void HookeContact::update_masses(const ElementStore& e, const PairList& pairs) {
  const std::size_t np = pairs.size();
  m_eff_.resize(np);
  const std::uint8_t fixed = static_cast<std::uint8_t>(ElementKind::Fixed);
  for (std::size_t k = 0; k < np; ++k) {
    const std::uint32_t i = pairs.i[k], j = pairs.j[k];
    // 1 / m_eff = 1/m_i + 1/m_j, a fixed element contributing 0.
    const double ii = e.kind[i] == fixed ? 0.0 : 1.0 / e.mass[i];
    const double ij = e.kind[j] == fixed ? 0.0 : 1.0 / e.mass[j];
    m_eff_[k] = 1.0 / (ii + ij);
  }
}

void HookeContact::on_rebuild(const ElementStore& e, const PairList& pairs) {
  if (!tracking_) {
    history_.reset(e, pairs);
    xi_x_.assign(pairs.size(), 0.0);
    xi_y_.assign(pairs.size(), 0.0);
    tracking_ = true;
  } else {
    history_.remap(e, pairs, {}, {&xi_x_, &xi_y_});
  }
  update_masses(e, pairs);
}

namespace {

// Pairs are processed in blocks of kBlock: pass 1 runs the kernel over the block's pairs into
// a small scratch that stays in L1 (no scatter, so the compiler vectorises it), pass 2 adds
// the block's forces to both elements. kShift: the block carries periodic image shifts.
constexpr std::size_t kBlock = 256;

struct Scratch {
  alignas(64) double fx[kBlock], fy[kBlock], ti[kBlock], tj[kBlock];
};

// What pass 2 does with a block's results: kAll adds them to both elements (one pass over the
// whole list); kOwned (the owned pass of a ForceSplit) adds them to the elements that are not
// late and keeps the results of the pairs with a late element; kKeep (the ghost pass) only
// keeps them (add_forces_ghost then adds every late element's pairs in list order).
enum class Pass { kAll, kOwned, kKeep };

struct Kept {
  const std::uint8_t* late = nullptr;
  HookeContact::PairForce* out = nullptr;  // the next result goes to out[next]
  std::size_t next = 0;
};

template <bool kShift, Pass kPass>
[[gnu::always_inline]] inline void hooke_range(const HookeParams& p, ElementStore& e,
                                               const PairList& pairs, std::size_t begin,
                                               std::size_t end, const double* __restrict m_eff,
                                               double* __restrict xi_x, double* __restrict xi_y,
                                               double dt, Kept& kept) {
  const double* __restrict x = e.x.data();
  const double* __restrict y = e.y.data();
  const double* __restrict vx = e.vx.data();
  const double* __restrict vy = e.vy.data();
  const double* __restrict om = e.omega.data();
  const double* __restrict rad = e.radius.data();
  double* __restrict fx = e.fx.data();
  double* __restrict fy = e.fy.data();
  double* __restrict tq = e.torque.data();
  const std::uint32_t* __restrict pi = pairs.i.data();
  const std::uint32_t* __restrict pj = pairs.j.data();
  const double* __restrict sx = kShift ? pairs.shift_x.data() : nullptr;
  const double* __restrict sy = kShift ? pairs.shift_y.data() : nullptr;
  const std::uint8_t* __restrict late = kept.late;
  Scratch sc;
  for (std::size_t b0 = begin; b0 < end; b0 += kBlock) {
    const std::size_t nb = std::min(kBlock, end - b0);
    const std::uint32_t* __restrict bi = pi + b0;
    const std::uint32_t* __restrict bj = pj + b0;
    const double* __restrict bm = m_eff + b0;
    double* __restrict bxx = xi_x + b0;
    double* __restrict bxy = xi_y + b0;
#pragma GCC ivdep
    for (std::size_t q = 0; q < nb; ++q) {
      const std::uint32_t i = bi[q], j = bj[q];
      HookePairState s;
      s.dx = x[i] - x[j];
      s.dy = y[i] - y[j];
      if constexpr (kShift) {
        s.dx -= sx[b0 + q];
        s.dy -= sy[b0 + q];
      }
      s.dvx = vx[i] - vx[j];
      s.dvy = vy[i] - vy[j];
      s.r_i = rad[i];
      s.r_j = rad[j];
      s.omega_i = om[i];
      s.omega_j = om[j];
      s.m_eff = bm[q];
      s.xi_x = bxx[q];
      s.xi_y = bxy[q];
      const HookePairResult r = hooke_pair(p, s, dt);
      bxx[q] = r.xi_x;
      bxy[q] = r.xi_y;
      sc.fx[q] = r.fx;
      sc.fy[q] = r.fy;
      sc.ti[q] = r.torque_i;
      sc.tj[q] = r.torque_j;
    }
    for (std::size_t q = 0; q < nb; ++q) {
      const std::uint32_t i = bi[q], j = bj[q];
      if constexpr (kPass == Pass::kKeep) {
        kept.out[kept.next++] = {sc.fx[q], sc.fy[q], sc.ti[q], sc.tj[q]};
        continue;
      }
      const bool li = kPass == Pass::kOwned && late[i];
      const bool lj = kPass == Pass::kOwned && late[j];
      if (!li) {
        fx[i] += sc.fx[q];
        fy[i] += sc.fy[q];
        tq[i] += sc.ti[q];
      }
      if (!lj) {
        fx[j] -= sc.fx[q];
        fy[j] -= sc.fy[q];
        tq[j] += sc.tj[q];
      }
      if (kPass == Pass::kOwned && (li || lj))
        kept.out[kept.next++] = {sc.fx[q], sc.fy[q], sc.ti[q], sc.tj[q]};
    }
  }
}

// The loop body instantiated at each instruction-set level (neighbors/isa.hpp): the same
// operations in the same order at every level, so the results are identical bit for bit.
using RangeFn = void (*)(const HookeParams&, ElementStore&, const PairList&, std::size_t,
                         std::size_t, const double*, double*, double*, double, Kept&);

template <bool kShift, Pass kPass>
void range_baseline(const HookeParams& p, ElementStore& e, const PairList& pairs, std::size_t begin,
                    std::size_t end, const double* m_eff, double* xi_x, double* xi_y, double dt,
                    Kept& kept) {
  hooke_range<kShift, kPass>(p, e, pairs, begin, end, m_eff, xi_x, xi_y, dt, kept);
}
template <bool kShift, Pass kPass>
FLOES_TARGET_AVX2 void range_avx2(const HookeParams& p, ElementStore& e, const PairList& pairs,
                                  std::size_t begin, std::size_t end, const double* m_eff,
                                  double* xi_x, double* xi_y, double dt, Kept& kept) {
  hooke_range<kShift, kPass>(p, e, pairs, begin, end, m_eff, xi_x, xi_y, dt, kept);
}
template <bool kShift, Pass kPass>
FLOES_TARGET_AVX512 void range_avx512(const HookeParams& p, ElementStore& e, const PairList& pairs,
                                      std::size_t begin, std::size_t end, const double* m_eff,
                                      double* xi_x, double* xi_y, double dt, Kept& kept) {
  hooke_range<kShift, kPass>(p, e, pairs, begin, end, m_eff, xi_x, xi_y, dt, kept);
}

template <Pass kPass>
RangeFn range_fn(Isa isa, bool shift) {
  switch (isa) {
    case Isa::Avx512:
      return shift ? &range_avx512<true, kPass> : &range_avx512<false, kPass>;
    case Isa::Avx2:
      return shift ? &range_avx2<true, kPass> : &range_avx2<false, kPass>;
    default:
      return shift ? &range_baseline<true, kPass> : &range_baseline<false, kPass>;
  }
}

}  // namespace

void HookeContact::check_aligned(const PairList& pairs) const {
  check_aligned_size(pairs.size());
}

void HookeContact::add_forces(ElementStore& e, const PairList& pairs, const Domain& domain,
                              double dt) {
  check_aligned(pairs);
  const std::size_t split = pairs.has_shifts() ? pairs.shifted_begin : pairs.size();
  Kept none;
  range_fn<Pass::kAll>(isa_, false)(params_, e, pairs, 0, split, m_eff_.data(), xi_x_.data(),
                                    xi_y_.data(), dt, none);
  if (pairs.has_shifts()) {
    range_fn<Pass::kAll>(isa_, true)(params_, e, pairs, split, pairs.size(), m_eff_.data(),
                                     xi_x_.data(), xi_y_.data(), dt, none);
  }
}

void HookeContact::add_forces_owned(ElementStore& e, const PairList& pairs, const ForceSplit& split,
                                    const Domain&, double dt) {
  check_aligned(pairs);
  window_pack::resize_growing(kept_, split.kept);
  Kept k{split.late.data(), kept_.data(), 0};
  range_fn<Pass::kOwned>(isa_, false)(params_, e, pairs, 0, split.owned_end, m_eff_.data(),
                                      xi_x_.data(), xi_y_.data(), dt, k);
  if (pairs.has_shifts()) {
    range_fn<Pass::kOwned>(isa_, true)(params_, e, pairs, pairs.shifted_begin,
                                       split.shifted_owned_end, m_eff_.data(), xi_x_.data(),
                                       xi_y_.data(), dt, k);
  }
  if (k.next != split.kept) throw std::logic_error("HookeContact: the force split is stale");
}

void HookeContact::add_forces_ghost(ElementStore& e, const PairList& pairs, const ForceSplit& split,
                                    const Domain&, double dt) {
  check_aligned(pairs);
  window_pack::resize_growing(ghost_, split.ghost_pairs);
  Kept k{split.late.data(), ghost_.data(), 0};
  const std::size_t sb = pairs.has_shifts() ? pairs.shifted_begin : pairs.size();
  range_fn<Pass::kKeep>(isa_, false)(params_, e, pairs, split.owned_end, sb, m_eff_.data(),
                                     xi_x_.data(), xi_y_.data(), dt, k);
  if (pairs.has_shifts()) {
    range_fn<Pass::kKeep>(isa_, true)(params_, e, pairs, split.shifted_owned_end, pairs.size(),
                                      m_eff_.data(), xi_x_.data(), xi_y_.data(), dt, k);
  }
  if (k.next != split.ghost_pairs) throw std::logic_error("HookeContact: the force split is stale");
  // The late elements' sums, in list order.
  double* __restrict fx = e.fx.data();
  double* __restrict fy = e.fy.data();
  double* __restrict tq = e.torque.data();
  for (const ForceSplit::LateTerm& t : split.late_terms) {
    const PairForce& r = t.source >= 0 ? kept_[static_cast<std::size_t>(t.source)]
                                       : ghost_[static_cast<std::size_t>(-1 - t.source)];
    if (t.ends & 1u) {
      fx[t.i] += r.fx;
      fy[t.i] += r.fy;
      tq[t.i] += r.ti;
    }
    if (t.ends & 2u) {
      fx[t.j] -= r.fx;
      fy[t.j] -= r.fy;
      tq[t.j] += r.tj;
    }
  }
}

void HookeContact::set_isa(Isa isa) {
  if (!isa_supported(isa)) {
    std::ostringstream msg;
    msg << "hooke: instruction set '" << isa_name(isa) << "' is not supported by this CPU (best: '"
        << isa_name(cpu_isa()) << "'); choose a lower level or 'auto'";
    throw ConfigError(msg.str());
  }
  isa_ = isa;
}

std::unique_ptr<ContactModel> HookeContact::localize(const ElementStore&, const PairList&,
                                                     const ElementStore& local_elements,
                                                     const PairList& local_pairs,
                                                     const LocalView& view,
                                                     ContactModel* spare) const {
  check_aligned_size(xi_x_.size());
  auto c = std::make_unique<HookeContact>(params_);
  c->isa_ = isa_;
  c->tracking_ = true;
  if (auto* s = dynamic_cast<HookeContact*>(spare)) {
    window_pack::recycle(c->xi_x_, s->xi_x_);
    window_pack::recycle(c->xi_y_, s->xi_y_);
    window_pack::recycle(c->m_eff_, s->m_eff_);
  }
  const std::vector<std::uint32_t>& pf = *view.pair_full;
  window_pack::gather(xi_x_, pf, c->xi_x_);
  window_pack::gather(xi_y_, pf, c->xi_y_);
  window_pack::gather(m_eff_, pf, c->m_eff_);
  // The local copy is never rebuilt (a window ends at every neighbor rebuild), so it needs no
  // id keys of its pairs.
  (void)local_elements;
  (void)local_pairs;
  return c;
}

void HookeContact::check_aligned_size(std::size_t n) const {
  if (!tracking_ || xi_x_.size() != n || xi_y_.size() != n || m_eff_.size() != n) {
    throw std::logic_error("HookeContact: on_rebuild was not called for this pair list");
  }
}

void HookeContact::pack_window(const ElementStore&, const PairList& local_pairs,
                               const LocalView& view, std::vector<char>& out) const {
  // (full pair index, xi_x, xi_y) of every canonical pair with a non-zero spring
  window_pack::put_selected(
      out, local_pairs.size(),
      [&](std::size_t k) {
        if (!view.canonical(local_pairs.i[k], local_pairs.j[k])) return false;
        // a -0.0 spring is sent too: the full model must get the same bits
        return !(xi_x_[k] == 0.0 && xi_y_[k] == 0.0 && !std::signbit(xi_x_[k]) &&
                 !std::signbit(xi_y_[k]));
      },
      [&](std::size_t k) { return (*view.pair_full)[k]; }, [&](std::size_t k) { return xi_x_[k]; },
      [&](std::size_t k) { return xi_y_[k]; });
}

void HookeContact::unpack_window(const ElementStore&, const PairList& full_pairs,
                                 const std::vector<std::span<const char>>& packed) {
  check_aligned(full_pairs);
  std::fill(xi_x_.begin(), xi_x_.end(), 0.0);
  std::fill(xi_y_.begin(), xi_y_.end(), 0.0);
  for (const std::span<const char> b : packed) {
    window_pack::Reader r(b);
    const auto idx = r.get_array<std::uint32_t>();
    const auto xs = r.get_array<double>();
    const auto ys = r.get_array<double>();
    for (std::size_t n = 0; n < idx.size(); ++n) {
      xi_x_[idx[n]] = xs[n];
      xi_y_[idx[n]] = ys[n];
    }
  }
}

double HookeContact::max_stiffness(const ElementStore&) const {
  return std::max(params_.kn, params_.kt);
}

std::size_t HookeContact::count_contacts(const ElementStore& e, const PairList& pairs) {
  std::size_t c = 0;
  const bool shift = pairs.has_shifts();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t i = pairs.i[k], j = pairs.j[k];
    const double dx = e.x[i] - e.x[j] - (shift ? pairs.shift_x[k] : 0.0);
    const double dy = e.y[i] - e.y[j] - (shift ? pairs.shift_y[k] : 0.0);
    const double rs = e.radius[i] + e.radius[j];
    c += dx * dx + dy * dy < rs * rs;
  }
  return c;
}

}  // namespace floes
