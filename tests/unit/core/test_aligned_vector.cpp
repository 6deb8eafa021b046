// AlignedVector (core/aligned_vector.hpp): small blocks start on a cache line; blocks of
// kHugeBlockBytes or more start on a 2 MiB page and, on Linux with transparent huge pages
// not "never", are advised for huge pages; values survive growth, copies and shrinking across
// that size, and freed large blocks go back to the system.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "core/aligned_vector.hpp"

namespace floes {
namespace {

std::uintptr_t addr(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

/// The "THPeligible" line of the mapping holding `p` in /proc/self/smaps (-1: not found).
int thp_eligible(const void* p) {
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= addr(p) && addr(p) < hi;
      continue;
    }
    if (inside && line.rfind("THPeligible:", 0) == 0) return std::stoi(line.substr(12));
  }
  return -1;
}

/// The kernel's THP mode: the bracketed word of .../transparent_hugepage/enabled, or "".
std::string thp_mode() {
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string s;
  std::getline(f, s);
  const auto a = s.find('['), b = s.find(']');
  return a == std::string::npos || b == std::string::npos ? "" : s.substr(a + 1, b - a - 1);
}

long vm_size_kb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmSize:", 0) == 0) return std::stol(line.substr(7));
  return -1;
}

TEST(AlignedVector, SmallBlocksStartOnACacheLine) {
  for (std::size_t n : {1u, 3u, 17u, 1000u, 100000u}) {
    AlignedVector<double> v(n, 1.0);
    EXPECT_EQ(addr(v.data()) % kCacheLine, 0u) << n;
  }
}

TEST(AlignedVector, LargeBlocksStartOnAHugePageAndKeepTheirValuesAcrossTheThreshold) {
  AlignedVector<double> v;
  const std::size_t n = 3 * kHugeBlockBytes / sizeof(double) + 12345;  // not a whole page
  for (std::size_t k = 0; k < n; ++k) v.push_back(0.5 * static_cast<double>(k));  // grows past it
  EXPECT_EQ(addr(v.data()) % kHugePage, 0u);
  AlignedVector<double> copy = v;
  EXPECT_EQ(addr(copy.data()) % kHugePage, 0u);
  for (std::size_t k = 0; k < n; k += 997) ASSERT_EQ(copy[k], 0.5 * static_cast<double>(k));
  ASSERT_EQ(copy.back(), 0.5 * static_cast<double>(n - 1));
  copy.resize(100);
  copy.shrink_to_fit();  // a large block freed, a small one allocated
  EXPECT_EQ(addr(copy.data()) % kCacheLine, 0u);
  EXPECT_EQ(copy[99], 49.5);
}

TEST(AlignedVector, LargeBlocksAreAdvisedForHugePages) {
  const std::string mode = thp_mode();
  if (mode != "madvise" && mode != "always") GTEST_SKIP() << "THP mode '" << mode << "'";
  AlignedVector<double> v(kHugeBlockBytes / sizeof(double) + 1, 2.0);
  const int eligible = thp_eligible(v.data());
  if (eligible < 0) GTEST_SKIP() << "no THPeligible line in /proc/self/smaps (kernel < 5.0)";
  EXPECT_EQ(eligible, 1);
}

TEST(AlignedVector, FreedLargeBlocksGoBackToTheSystem) {
  const long before = vm_size_kb();
  if (before < 0) GTEST_SKIP() << "no /proc/self/status";
  for (int k = 0; k < 200; ++k) {  // 200 x ~10 MiB: 2 GiB if none were returned
    AlignedVector<char> v(5 * kHugePage - 4096 * k % kHugePage + 1);
    v.back() = 1;
  }
  EXPECT_LT(vm_size_kb() - before, 64 * 1024);
}

// The head of a range before its first cache line: what is left of the line, never more than
// the range, none on a line or at an address that is not 8-byte aligned.
TEST(AlignedVector, DoublesToTheNextLine) {
  AlignedVector<double> v(64);
  EXPECT_EQ(doubles_to_line(v.data(), 64), 0u);
  EXPECT_EQ(doubles_to_line(v.data() + 1, 63), 7u);
  EXPECT_EQ(doubles_to_line(v.data() + 5, 59), 3u);
  EXPECT_EQ(doubles_to_line(v.data() + 8, 56), 0u);
  EXPECT_EQ(doubles_to_line(v.data() + 17, 0), 0u);
  EXPECT_EQ(doubles_to_line(v.data() + 1, 2), 2u);  // the whole range is head
  const auto* odd = reinterpret_cast<const double*>(reinterpret_cast<const char*>(v.data()) + 4);
  EXPECT_EQ(doubles_to_line(odd, 10), 0u);
}

}  // namespace
}  // namespace floes
