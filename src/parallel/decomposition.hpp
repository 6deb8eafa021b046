#pragma once
// Decomposition of the elements over ranks.
//
// The elements are kept in the order of the neighbor list's space-filling (Morton) curve, the
// same order on every rank (model.cpp: the state is replicated). Each rank owns one contiguous
// block of that order — a compact piece of space, since the curve is local — and does the
// per-element work of its block (the implicit half kicks, the column thermodynamics); the
// blocks are then gathered (Comm::allgather_blocks). Because each element's result depends
// only on that element's inputs, the answer does not depend on the number of ranks.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace floes {

/// Offsets of `parts` contiguous blocks of n items with sizes differing by at most one:
/// block r = [off[r], off[r + 1]), off[0] = 0, off[parts] = n.
std::vector<std::size_t> block_offsets(std::size_t n, int parts);

/// The block that holds item k (0 <= k < off.back()): the r with off[r] <= k < off[r + 1].
int block_of(const std::vector<std::size_t>& off, std::size_t k);

/// Contiguous blocks of equal total weight (w[k] ≥ 0, the cost of item k): block r ends at the
/// first item whose cumulative weight reaches (r + 1) / parts of the total. Deterministic.
std::vector<std::size_t> weighted_block_offsets(const std::vector<double>& w, int parts);

/// Contiguous blocks whose weights are in the proportions share[r] (> 0): block r ends at the
/// first item whose cumulative weight reaches (share[0] + ... + share[r]) / (sum of shares) of
/// the total. A rank that runs `speed` times the mean time per unit of weight gets the share
/// 1 / speed, so that every rank's time is the same. Deterministic.
std::vector<std::size_t> weighted_block_offsets(const std::vector<double>& w,
                                                std::span<const double> share);

/// max over blocks of the block weight, divided by the mean block weight (1 = balanced).
double block_imbalance(const std::vector<double>& w, const std::vector<std::size_t>& offsets);

/// The mid-window balance rule, checked every kBalanceCheck sub-steps of a window. A rank
/// "leads" when its busy time over the span measured (balance_span_start) exceeds the ranks'
/// mean by more than kLeadFraction; its lead, kept for the rest of the coupling step, is the loss.
/// A rebalance (closing and reopening the window with corrected blocks) pays when the loss exceeds
/// kRebalanceGain times the cost of a reopening and the same rank also led at the check
/// before, or kRebalanceAtOnce times that cost at one check; not before every rank has been
/// busy kMinBusySeconds (over shorter spans the host's jitter drowns a 3 % imbalance). A
/// check too short to act on still records who led. P1 1M on 2 ranks, where one core often
/// runs 10-40 % slower for a whole run: with checks every 50 sub-steps and four times, most
/// such runs never rebalanced (docs/results/mpi.md, "An earlier rebalance").
inline constexpr int kBalanceCheck = 25;
inline constexpr double kLeadFraction = 0.03;
inline constexpr double kRebalanceGain = 2.0;
inline constexpr double kRebalanceAtOnce = 8.0;
inline constexpr double kMinBusySeconds = 0.5;

struct BalanceVerdict {
  bool rebalance = false;
  int leader = -1;  // the rank that led at this check, -1: none (the next check's leader_last)
  int slowest = -1;  // the rank busiest over the span (-1: no span to measure)
  double lead = 0;   // its busy time over the ranks' mean, less 1
  // s: its lead kept for the sub-steps left (0 below kLeadFraction or kMinBusySeconds)
  double loss = 0;
};

/// The span a balance check measures: the busy seconds of the last kSpanChecks check
/// intervals, reaching back one check at a time until every rank was busy kMinBusySeconds in
/// it, and since the opening when no later check gives that (or the window is younger).
/// `history[c]` holds every rank's busy seconds since the opening at check c, history[0] the
/// opening (zeros) and history.back() the check being made. Returns the c the span starts at. A
/// lead that came within the window then counts at its size, not diluted by the balanced sub-steps
/// before it, and the speeds a rebalance learns from the span are the ranks' present ones
/// (docs/results/mpi.md, "Room faulted in when it is made, and balance on the recent span").
inline constexpr int kSpanChecks = 2;
std::size_t balance_span_start(std::span<const std::vector<double>> history);

/// The rule above from every rank's busy seconds over the span (busy[r]), the cost of a
/// reopening (seconds), the sub-steps in the span and left in the coupling step, and the rank
/// that led at the last check (-1: none).
BalanceVerdict balance_verdict(std::span<const double> busy, double reopen, std::int64_t substeps,
                               int substeps_left, int leader_last);

}  // namespace floes
