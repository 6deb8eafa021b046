// The parallel module on any number of ranks (1 without mpirun; 3 and 4 under mpirun): the
// collectives give what each rank can compute alone, and reproducible_sum gives the same bits
// as one exact serial accumulation for any split of the values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "parallel/comm.hpp"
#include "parallel/decomposition.hpp"
#include "parallel/exact_sum.hpp"
#include "parallel/slot_sums.hpp"

using namespace floes;

namespace {
std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
// Values of mixed sign over 40 decades (by default): a naive sum depends strongly on the order.
std::vector<double> awkward_values(std::size_t n, unsigned seed, int min_exp10 = -20,
                                   int max_exp10 = 20) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> e(min_exp10, max_exp10);
  std::vector<double> v(n);
  for (auto& x : v) x = u(g) * std::pow(10.0, e(g));
  return v;
}
}  // namespace

TEST(Comm, RankSizeAndReductions) {
  const Comm c = Comm::world();
  ASSERT_GE(c.size(), 1);
  ASSERT_GE(c.rank(), 0);
  ASSERT_LT(c.rank(), c.size());
  EXPECT_EQ(c.max(static_cast<double>(c.rank())), c.size() - 1.0);
  double m[3] = {static_cast<double>(c.rank()), -static_cast<double>(c.rank()), 7.0};
  c.max(m, 3);  // element-wise
  EXPECT_EQ(m[0], c.size() - 1.0);
  EXPECT_EQ(m[1], 0.0);
  EXPECT_EQ(m[2], 7.0);
  EXPECT_EQ(c.min(static_cast<double>(c.rank()) + 1.5), 1.5);
  EXPECT_EQ(c.any(c.rank() == c.size() - 1), true);
  EXPECT_EQ(c.any(false), false);
  EXPECT_EQ(c.sum(static_cast<std::int64_t>(c.rank() + 1)),
            static_cast<std::int64_t>(c.size()) * (c.size() + 1) / 2);
  EXPECT_EQ(Comm().size(), 1);  // the serial communicator
}

TEST(Comm, AllgathervConcatenatesInRankOrder) {
  const Comm c = Comm::world();
  std::vector<int> mine(static_cast<std::size_t>(c.rank() + 1), c.rank());
  std::vector<std::size_t> counts;
  const std::vector<int> all = c.allgatherv(mine, &counts);
  std::vector<int> want;
  for (int r = 0; r < c.size(); ++r) want.insert(want.end(), static_cast<std::size_t>(r + 1), r);
  EXPECT_EQ(all, want);
  ASSERT_EQ(counts.size(), static_cast<std::size_t>(c.size()));
  for (int r = 0; r < c.size(); ++r) EXPECT_EQ(counts[r], static_cast<std::size_t>(r + 1));
}

// The byte gather into a buffer kept between calls: both buffer kinds get every rank's bytes
// in rank order; the buffer grows and never shrinks; a large AlignedVector buffer (the window
// close's, the shared pair search's) starts on a 2 MiB page, where the kernel can back it with
// huge pages for the single-copy transfer (comm.hpp).
TEST(Comm, AllgathervIntoKeepsItsBufferInBothKinds) {
  const Comm c = Comm::world();
  const std::size_t big = (std::size_t{5} << 20) / static_cast<std::size_t>(c.size()) + 3;
  std::vector<char> mine(big + static_cast<std::size_t>(c.rank()));
  for (std::size_t k = 0; k < mine.size(); ++k)
    mine[k] = static_cast<char>((k * 31 + static_cast<std::size_t>(c.rank()) * 7) % 251);
  std::vector<char> want;
  for (int r = 0; r < c.size(); ++r)
    for (std::size_t k = 0; k < big + static_cast<std::size_t>(r); ++k)
      want.push_back(static_cast<char>((k * 31 + static_cast<std::size_t>(r) * 7) % 251));
  std::vector<std::size_t> counts_plain, counts_aligned;
  std::vector<char> plain;
  AlignedVector<char> aligned;
  c.allgatherv_into(mine.data(), mine.size(), plain, counts_plain);
  c.allgatherv_into(mine.data(), mine.size(), aligned, counts_aligned);
  ASSERT_EQ(plain.size(), want.size());
  ASSERT_EQ(aligned.size(), want.size());
  EXPECT_TRUE(std::equal(want.begin(), want.end(), plain.begin()));
  EXPECT_TRUE(std::equal(want.begin(), want.end(), aligned.begin()));
  EXPECT_EQ(counts_plain, counts_aligned);
  for (int r = 0; r < c.size(); ++r)
    EXPECT_EQ(counts_aligned[r], big + static_cast<std::size_t>(r));
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(aligned.data()) % kHugePage, 0u);
  // A smaller gather: its bytes at the front, the buffer (and its storage) kept.
  const char* storage = aligned.data();
  const char one = static_cast<char>('a' + c.rank());
  c.allgatherv_into(&one, 1, aligned, counts_aligned);
  EXPECT_EQ(aligned.size(), want.size());
  EXPECT_EQ(aligned.data(), storage);
  for (int r = 0; r < c.size(); ++r) {
    EXPECT_EQ(counts_aligned[r], 1u);
    EXPECT_EQ(aligned[static_cast<std::size_t>(r)], static_cast<char>('a' + r));
  }
}

TEST(Comm, AlltoallvDeliversEachBuffer) {
  const Comm c = Comm::world();
  std::vector<std::vector<double>> send(c.size());
  for (int r = 0; r < c.size(); ++r)
    send[r].assign(static_cast<std::size_t>(r + 1), 100.0 * c.rank() + r);
  const auto recv = c.alltoallv(send);
  ASSERT_EQ(recv.size(), static_cast<std::size_t>(c.size()));
  for (int r = 0; r < c.size(); ++r) {
    EXPECT_EQ(recv[r],
              std::vector<double>(static_cast<std::size_t>(c.rank() + 1), 100.0 * r + c.rank()));
  }
}

// A halo as the decomposed dynamics runs it: exchange k fills send set k % 2, and its sends
// may still be pending while exchange k + 1 is posted and received. Each exchange must deliver
// its own values (a set reused before its sends completed, or messages matched out of order,
// would show as another exchange's values).
TEST(Comm, ExchangesWithSendsPendingOverOneMore) {
  const Comm c = Comm::world();
  const int n = c.size();
  std::vector<std::vector<double>> send[2];
  for (auto& s : send) s.assign(static_cast<std::size_t>(n), {});
  std::vector<std::vector<double>> recv(static_cast<std::size_t>(n));
  auto value = [](int k, int from, int to, std::size_t q) {
    return 1e6 * k + 1e3 * from + 10.0 * to + static_cast<double>(q);
  };
  for (int k = 0; k < 7; ++k) {
    std::vector<std::vector<double>>& s = send[k % 2];
    if (k >= 2) c.exchange_wait_send_older();  // exchange k - 2 used this set
    for (int r = 0; r < n; ++r) {
      const std::size_t len = r == c.rank() ? 0 : static_cast<std::size_t>(3 + r + k % 3);
      const std::size_t back = r == c.rank() ? 0 : static_cast<std::size_t>(3 + c.rank() + k % 3);
      s[r].resize(len);
      for (std::size_t q = 0; q < len; ++q) s[r][q] = value(k, c.rank(), r, q);
      recv[r].assign(back, -1.0);
    }
    c.exchange_begin(s, recv);
    c.exchange_wait_recv();
    for (int r = 0; r < n; ++r)
      for (std::size_t q = 0; q < recv[r].size(); ++q)
        ASSERT_EQ(recv[r][q], value(k, r, c.rank(), q)) << "exchange " << k << " from rank " << r;
  }
  c.exchange_wait_send();
}
TEST(Comm, BroadcastFromRoot) {
  const Comm c = Comm::world();
  std::vector<double> v = c.root() ? std::vector<double>{1.5, -2.0, 3e300} : std::vector<double>{};
  c.broadcast(v);
  EXPECT_EQ(v, (std::vector<double>{1.5, -2.0, 3e300}));
  std::string s = c.root() ? "restart file" : "";
  c.broadcast(s);
  EXPECT_EQ(s, "restart file");
}

TEST(Comm, AllgatherBlocksFillsEveryBlock) {
  const Comm c = Comm::world();
  const std::size_t n = 1001;
  const auto off = block_offsets(n, c.size());
  std::vector<double> a(n, -1.0), b(n, -1.0);
  for (std::size_t k = off[c.rank()]; k < off[c.rank() + 1]; ++k) {
    a[k] = 0.5 * static_cast<double>(k);
    b[k] = -static_cast<double>(k);
  }
  std::vector<double> single = a;
  c.allgather_blocks(single.data(), off);
  c.allgather_blocks({a.data(), b.data()}, off);
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_EQ(single[k], 0.5 * static_cast<double>(k)) << k;
    ASSERT_EQ(a[k], 0.5 * static_cast<double>(k)) << k;
    ASSERT_EQ(b[k], -static_cast<double>(k)) << k;
  }
}

TEST(Comm, AllgatherBlocksLargeUnevenBlocks) {
  // Blocks large enough for the in-place path, of very different sizes (rank 0 holds one
  // element, the last rank the most): every rank must take the same path.
  const Comm c = Comm::world();
  const std::size_t n = 70000 * static_cast<std::size_t>(c.size());
  std::vector<std::size_t> off(c.size() + 1, 0);
  for (int r = 1; r < c.size(); ++r) off[r] = 1 + (n / c.size()) * (r - 1) / 2;
  off[c.size()] = n;
  std::vector<double> a(n, -1.0), b(n, -1.0);
  for (std::size_t k = off[c.rank()]; k < off[c.rank() + 1]; ++k) {
    a[k] = 0.25 * static_cast<double>(k);
    b[k] = 3.0 - static_cast<double>(k);
  }
  c.allgather_blocks({a.data(), b.data()}, off);
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_EQ(a[k], 0.25 * static_cast<double>(k)) << k;
    ASSERT_EQ(b[k], 3.0 - static_cast<double>(k)) << k;
  }
}

TEST(ExactSum, ExactCases) {
  auto sum = [](std::initializer_list<double> v) {
    ExactSum s;
    for (double x : v) s.add(x);
    return s.value();
  };
  EXPECT_EQ(sum({1e100, 1.0, -1e100}), 1.0);  // naive: 0
  EXPECT_EQ(sum({-3.5, 1.25}), -2.25);
  EXPECT_EQ(sum({}), 0.0);
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(sum({tiny, tiny, tiny}), 3 * tiny);
  EXPECT_EQ(sum({std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), 2.0}),
            2.0);
  // Ten times the double nearest 0.1 is 1 + 5.55e-17 exactly, which rounds to 1.
  EXPECT_EQ(sum({0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1}), 1.0);
  EXPECT_TRUE(std::isnan(sum({1.0, std::nan("")})));
  EXPECT_EQ(sum({1.0, std::numeric_limits<double>::infinity()}),
            std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(
      sum({std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()})));
}

TEST(ExactSum, OrderIndependentAndAccurate) {
  std::vector<double> v = awkward_values(20000, 7);
  ExactSum a;
  a.add(v.data(), v.size());
  std::mt19937 g(3);
  for (int t = 0; t < 5; ++t) {
    std::shuffle(v.begin(), v.end(), g);
    ExactSum b;
    b.add(v.data(), v.size());
    EXPECT_EQ(bits(b.value()), bits(a.value()));
    // Two halves merged: the same bits.
    ExactSum h1, h2;
    h1.add(v.data(), v.size() / 2);
    h2.add(v.data() + v.size() / 2, v.size() - v.size() / 2);
    h1.merge(h2);
    EXPECT_EQ(bits(h1.value()), bits(a.value()));
  }
  // Against a long double pairwise-free reference: within a few ulp of the exact sum.
  std::sort(v.begin(), v.end(), [](double x, double y) { return std::fabs(x) < std::fabs(y); });
  long double ref = 0;
  for (double x : v) ref += x;
  EXPECT_NEAR(a.value(), static_cast<double>(ref), 1e-12 * std::fabs(static_cast<double>(ref)));
}

TEST(ExactSum, IntegersRoundTripAndContinue) {
  // A sum saved to integers (a restart) and continued gives the bits of the uninterrupted one.
  const std::vector<double> v = awkward_values(5000, 5);
  ExactSum all, first;
  all.add(v.data(), v.size());
  first.add(v.data(), v.size() / 3);
  const std::vector<std::int64_t> saved = first.to_integers();
  ASSERT_EQ(saved.size(), ExactSum::kIntegers);
  ExactSum resumed = ExactSum::from_integers(saved);
  EXPECT_EQ(bits(resumed.value()), bits(first.value()));
  resumed.add(v.data() + v.size() / 3, v.size() - v.size() / 3);
  EXPECT_EQ(bits(resumed.value()), bits(all.value()));
  EXPECT_THROW(ExactSum::from_integers({1, 2, 3}), Error);
}

TEST(ExactSum, ReproducibleOverRanks) {
  const Comm c = Comm::world();
  const std::vector<double> v = awkward_values(30001, 11);
  ExactSum all;
  all.add(v.data(), v.size());
  // Round-robin split (the worst interleaving) and contiguous blocks: the same bits.
  std::vector<double> mine;
  for (std::size_t k = static_cast<std::size_t>(c.rank()); k < v.size(); k += c.size())
    mine.push_back(v[k]);
  EXPECT_EQ(bits(reproducible_sum(c, mine.data(), mine.size())), bits(all.value()));
  const auto off = block_offsets(v.size(), c.size());
  EXPECT_EQ(bits(reproducible_sum(c, v.data() + off[c.rank()], off[c.rank() + 1] - off[c.rank()])),
            bits(all.value()));
}

// Per-slot values for SlotSums: mixed signs over 12 decades below the bound 1e6.
std::vector<double> slot_values(std::size_t n, unsigned seed) {
  return awkward_values(n, seed, -6, 6);
}

TEST(SlotSums, ExactInTheWindowAndOrderIndependent) {
  const std::size_t slots = 7, n = 7000;
  const std::vector<double> v = slot_values(n, 21);
  SlotSums a(slots, {1e6});
  std::vector<long double> ref(slots, 0.0L);
  std::vector<std::vector<double>> per(slots);
  for (std::size_t k = 0; k < n; ++k) {
    a.add(0, k % slots, v[k]);
    per[k % slots].push_back(v[k]);
  }
  for (std::size_t c = 0; c < slots; ++c) {
    ExactSum x;  // every value is in the window: the slot holds the exact sum
    x.add(per[c].data(), per[c].size());
    EXPECT_NEAR(a.value(0, c), x.value(), 2e-16 * std::fabs(x.value())) << c;
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(5));
  SlotSums b(slots, {1e6});
  for (std::size_t k : order) b.add(0, k % slots, v[k]);
  for (std::size_t c = 0; c < slots; ++c) EXPECT_EQ(bits(b.value(0, c)), bits(a.value(0, c)));
}

TEST(SlotSums, CancellationTinyValuesAndNonFinite) {
  SlotSums s(4, {0.75, 0.0});  // bound < 2^0: the window's last bit is 2^-96
  s.add(0, 0, 0.75);
  s.add(0, 0, -(0.75 - std::ldexp(1.0, -50)));
  s.add(0, 0, std::ldexp(1.0, -90));
  EXPECT_EQ(s.value(0, 0), std::ldexp(1.0, -50) + std::ldexp(1.0, -90));  // exact
  for (int k = 0; k < 1000; ++k) s.add(0, 1, std::ldexp(1.0, -98));       // below half the last bit
  EXPECT_EQ(s.value(0, 1), 0.0);
  for (int k = 0; k < 3; ++k) s.add(0, 2, std::ldexp(1.5, -97));  // rounds to 2^-96 each
  EXPECT_EQ(s.value(0, 2), 3 * std::ldexp(1.0, -96));
  s.add(0, 3, std::nan(""));
  EXPECT_TRUE(std::isnan(s.value(0, 3)));
  EXPECT_EQ(s.value(1, 0), 0.0);  // bound 0: an empty group
  EXPECT_THROW(SlotSums(1, {-1.0}), Error);
}

TEST(SlotSums, ReproducibleOverRanks) {
  // Every rank adds a round-robin share of each slot's values; after the reduction every rank
  // holds the bits of the one-rank accumulation of all of them.
  const Comm c = Comm::world();
  const std::size_t slots = 50, n = 20000;
  const std::vector<double> v = slot_values(n, 9);
  SlotSums all(slots, {1e6, 1e6}), mine(slots, {1e6, 1e6});
  for (std::size_t k = 0; k < n; ++k) {
    all.add(k % 2, k % slots, v[k]);
    if (static_cast<int>((k / slots) % c.size()) == c.rank()) mine.add(k % 2, k % slots, v[k]);
  }
  mine.allreduce(c);
  for (std::size_t g = 0; g < 2; ++g)
    for (std::size_t s = 0; s < slots; ++s)
      EXPECT_EQ(bits(mine.value(g, s)), bits(all.value(g, s))) << g << " " << s;
}

TEST(Decomposition, Blocks) {
  EXPECT_EQ(block_offsets(10, 3), (std::vector<std::size_t>{0, 4, 7, 10}));
  EXPECT_EQ(block_offsets(2, 4), (std::vector<std::size_t>{0, 1, 2, 2, 2}));
  std::vector<double> w(100, 1.0);
  for (std::size_t k = 0; k < 10; ++k) w[k] = 10.0;  // expensive first tenth
  const auto off = weighted_block_offsets(w, 2);
  EXPECT_EQ(off.front(), 0u);
  EXPECT_EQ(off.back(), 100u);
  EXPECT_EQ(off[1], 10u);  // 10 × 10 = 100 ≥ 190 / 2 = 95 first after item 9
  EXPECT_DOUBLE_EQ(block_imbalance(w, off), 100.0 / 95.0);
  EXPECT_DOUBLE_EQ(block_imbalance(w, block_offsets(100, 2)), 140.0 / 95.0);
}

int main(int argc, char** argv) {
  MpiSession mpi(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (!Comm::world().root()) {
    ::testing::TestEventListeners& l = ::testing::UnitTest::GetInstance()->listeners();
    delete l.Release(l.default_result_printer());  // one rank prints; every rank checks
  }
  return RUN_ALL_TESTS();
}
