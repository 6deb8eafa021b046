// The mid-window balance rule (parallel/decomposition.hpp, balance_verdict): who leads, and
// when a lead pays for closing and reopening the window; the span it measures
// (balance_span_start). Reopening costs 0.1 s throughout; the checks are those of a
// 300-sub-step coupling step (kBalanceCheck = 25).
#include <gtest/gtest.h>

#include <vector>

#include "core/error.hpp"
#include "parallel/decomposition.hpp"

namespace floes {
namespace {

constexpr double kReopen = 0.1;

BalanceVerdict at(const std::vector<double>& busy, int substeps, int leader_last) {
  return balance_verdict(busy, kReopen, substeps, 300 - substeps, leader_last);
}

TEST(BalanceVerdict, ALeadUnderThreePerCentIsNone) {
  const BalanceVerdict v = at({1.00, 1.02}, 50, 1);  // 1 % over the mean
  EXPECT_EQ(v.leader, -1);
  EXPECT_FALSE(v.rebalance);
  EXPECT_EQ(v.slowest, 1);  // still named, with its lead, for the trace
  EXPECT_NEAR(v.lead, 0.01 / 1.01, 1e-15);
  EXPECT_EQ(v.loss, 0.0);
}

TEST(BalanceVerdict, ATenPerCentLeadPaysAtTheSecondCheckItShowsAt) {
  // Check 25: mean 0.575, lead 0.025 s, loss 0.025 / 25 * 275 = 0.275 s: above twice a
  // reopening (0.2 s), below eight times (0.8 s), and no lead before.
  BalanceVerdict v = at({0.55, 0.60}, 25, -1);
  EXPECT_EQ(v.leader, 1);
  EXPECT_FALSE(v.rebalance);
  // Check 50, the same rank: loss 0.05 / 50 * 250 = 0.25 s > 0.2 s.
  v = at({1.10, 1.20}, 50, v.leader);
  EXPECT_EQ(v.leader, 1);
  EXPECT_TRUE(v.rebalance);
  // What the verdict reports (floes run --trace-balance): the busiest rank, its lead over
  // the mean (1.20 / 1.15 - 1) and the loss.
  EXPECT_EQ(v.slowest, 1);
  EXPECT_NEAR(v.lead, 0.05 / 1.15, 1e-15);
  EXPECT_NEAR(v.loss, 0.25, 1e-14);
  // The other rank led before: not the same lead.
  EXPECT_FALSE(at({1.10, 1.20}, 50, 0).rebalance);
}

TEST(BalanceVerdict, AFortyPerCentLeadPaysAtOnce) {
  // mean 0.66, lead 0.11 s, loss 0.11 / 25 * 275 = 1.21 s > 8 x 0.1 s.
  const BalanceVerdict v = at({0.77, 0.55}, 25, -1);
  EXPECT_EQ(v.leader, 0);
  EXPECT_TRUE(v.rebalance);
}

TEST(BalanceVerdict, AShortWindowRecordsTheLeaderButWaits) {
  // The fastest rank busy 0.3 s < kMinBusySeconds: no rebalance, however large the lead.
  const BalanceVerdict v = at({0.30, 0.45}, 25, 1);
  EXPECT_EQ(v.leader, 1);
  EXPECT_FALSE(v.rebalance);
  EXPECT_NEAR(v.lead, 0.2, 1e-15);  // 0.45 / 0.375 - 1
  EXPECT_EQ(v.loss, 0.0);           // not priced: too short to act on
}

TEST(BalanceVerdict, ALeadNearTheEndOfTheStepDoesNotPay) {
  // Check 275 of 300: mean 6.6, lead 0.6 s, loss 0.6 / 275 * 25 = 0.055 s < 0.2 s.
  const BalanceVerdict v = balance_verdict(std::vector<double>{6.0, 7.2}, kReopen, 275, 25, 1);
  EXPECT_EQ(v.leader, 1);
  EXPECT_FALSE(v.rebalance);
}

TEST(BalanceVerdict, FourRanks) {
  // Rank 2 leads: mean 1.075, lead 0.125 s, loss 0.125 / 50 * 250 = 0.625 s > 0.2 s.
  const BalanceVerdict v = at({1.0, 1.0, 1.2, 1.1}, 50, 2);
  EXPECT_EQ(v.leader, 2);
  EXPECT_TRUE(v.rebalance);
}

// The span of a check: the last two check intervals once the window has had three, unless a
// rank was busy under kMinBusySeconds in them; since the opening otherwise.
TEST(BalanceSpan, TheLastTwoIntervalsOnceEveryRankWasBusyLongEnough) {
  std::vector<std::vector<double>> h = {{0, 0}, {0.6, 0.6}};
  EXPECT_EQ(balance_span_start(h), 0u);  // the first check: since the opening
  h.push_back({1.2, 1.2});
  EXPECT_EQ(balance_span_start(h), 0u);  // two intervals: still since the opening
  h.push_back({1.8, 1.8});
  EXPECT_EQ(balance_span_start(h), 1u);  // checks 1 to 3
  h.push_back({2.4, 2.4});
  EXPECT_EQ(balance_span_start(h), 2u);
  // Short intervals (100k elements: ~0.04 s a rank per 25 sub-steps): the span reaches back
  // until every rank has been busy 0.5 s, here to check 1 (1.05 - 0.04 = 1.01 on rank 0,
  // 0.51 on rank 1), and to the opening when no earlier check gives that.
  std::vector<std::vector<double>> s = {
      {0, 0}, {0.04, 0.04}, {0.45, 0.3}, {0.9, 0.4}, {1.05, 0.55}};
  EXPECT_EQ(balance_span_start(s), 1u);
  s.back() = {1.05, 0.52};
  EXPECT_EQ(balance_span_start(s), 0u);
}

// The traced run of docs/results/mpi.md, "Room faulted in when it is made, and balance on
// the recent span" (P1 1M, 2 ranks, reopening 0.152 s): the ranks within 7 % until sub-step 100,
// then rank 1 40 % faster. Since the opening the lead paid only at sub-step 150 and the blocks
// learnt a 16 % lead; over the span it shows at 125 (one check: 0.59 s of loss, under eight
// reopenings) and pays at 150 on the present 41 % difference.
TEST(BalanceSpan, ALeadThatCameWithinTheWindowCountsAtItsSize) {
  const std::vector<std::vector<double>> h = {{0, 0},         {0.794, 0.744}, {1.623, 1.510},
                                              {2.379, 2.300}, {3.135, 2.945}, {3.914, 3.498},
                                              {4.704, 4.060}};
  const double reopen = 0.152;
  int leader = -1;
  std::vector<bool> paid;
  std::vector<double> last;
  for (std::size_t k = 1; k < h.size(); ++k) {
    const std::vector<std::vector<double>> upto(h.begin(), h.begin() + k + 1);
    const std::size_t c = balance_span_start(upto);
    std::vector<double> span = {h[k][0] - h[c][0], h[k][1] - h[c][1]};
    const int sub = static_cast<int>(25 * (k - c));
    const BalanceVerdict v =
        balance_verdict(span, reopen, sub, 300 - 25 * static_cast<int>(k), leader);
    leader = v.leader;
    paid.push_back(v.rebalance);
    last = span;
  }
  EXPECT_EQ(paid, (std::vector<bool>{false, false, false, false, false, true}));
  EXPECT_EQ(leader, 0);
  EXPECT_NEAR(last[0] / last[1], 1.407, 0.001);  // the speeds learnt: 1.569 / 1.115 s
}

// Blocks for ranks of measured speed (weighted_block_offsets with shares). Run 1 of the
// traces in docs/results/mpi.md: rank 0 took 1.56 times rank 1's time per element. Shares
// 1 / speed put ~39 % of equal elements on rank 0, where both take the same time; equal
// shares give the equal blocks of weighted_block_offsets(w, 2).
TEST(SpeedBlocks, ASlowerRankGetsTheShareThatEqualsTheTimes) {
  const std::vector<double> w(1000, 1.0);
  const double slow = 1.56;
  const std::vector<double> share = {1.0 / slow, 1.0};
  const std::vector<std::size_t> off = weighted_block_offsets(w, share);
  ASSERT_EQ(off.size(), 3u);
  EXPECT_EQ(off[0], 0u);
  EXPECT_EQ(off[2], 1000u);
  EXPECT_EQ(off[1], 391u);  // the first item at which 1 / 1.56 / (1 / 1.56 + 1) is reached
  const double t0 = slow * static_cast<double>(off[1]), t1 = static_cast<double>(1000 - off[1]);
  EXPECT_NEAR(t0 / t1, 1.0, 0.01);
  EXPECT_EQ(weighted_block_offsets(w, std::vector<double>{2.0, 2.0}), weighted_block_offsets(w, 2));
  // Uneven weights and three ranks: block r holds its share of the total weight.
  std::vector<double> u(900);
  for (std::size_t k = 0; k < u.size(); ++k) u[k] = 1.0 + static_cast<double>(k % 3);
  const std::vector<std::size_t> o3 = weighted_block_offsets(u, std::vector<double>{1, 2, 3});
  ASSERT_EQ(o3.size(), 4u);
  EXPECT_EQ(o3[1], 150u);  // 1/6 of the total 1800: 50 periods of (1, 2, 3)
  EXPECT_EQ(o3[2], 450u);  // 1/2
  EXPECT_EQ(o3[3], 900u);
  EXPECT_THROW(weighted_block_offsets(u, std::vector<double>{1.0, 0.0}), Error);
  EXPECT_THROW(weighted_block_offsets(u, std::vector<double>{}), Error);
}

}  // namespace
}  // namespace floes
