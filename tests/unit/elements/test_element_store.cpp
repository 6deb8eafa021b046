// ElementStore: every field starts on a cache line (core/aligned_vector.hpp), through growth,
// copies, reorders and compaction, and those operations keep each element's values together.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

#include "elements/element_store.hpp"

namespace floes {
namespace {

bool on_cache_line(const void* p) {
  return reinterpret_cast<std::uintptr_t>(p) % kCacheLine == 0;
}

void expect_aligned(const ElementStore& e, const char* when) {
  for (int f = 0; f < kFieldCount; ++f) {
    const Field fld = static_cast<Field>(f);
    EXPECT_TRUE(on_cache_line(e.field(fld).data())) << field_name(fld) << " " << when;
  }
}

TEST(ElementStore, FieldsStartOnACacheLine) {
  ElementStore e;
  for (int k = 0; k < 1000; ++k) {  // grown one element at a time: many reallocations
    ElementInit in;
    in.x = k;
    in.y = -k;
    in.radius = 1.0 + 1e-3 * k;
    in.ice_area = 4.0;
    in.ice_volume = 4.0;
    e.add(in);
  }
  expect_aligned(e, "after add");
  ElementStore copy = e;
  expect_aligned(copy, "after a copy");
  std::vector<std::size_t> perm(e.size());
  std::iota(perm.rbegin(), perm.rend(), std::size_t{0});  // reversed
  copy.reorder(perm);
  expect_aligned(copy, "after reorder");
  for (std::size_t k = 0; k < copy.size(); ++k) {
    ASSERT_EQ(copy.x[k], e.x[perm[k]]);
    ASSERT_EQ(copy.radius[k], e.radius[perm[k]]);
    ASSERT_EQ(copy.id[k], e.id[perm[k]]);
  }
  std::vector<char> keep(copy.size());
  for (std::size_t k = 0; k < keep.size(); ++k) keep[k] = k % 3 != 0;
  EXPECT_EQ(copy.compact(keep), 334u);
  expect_aligned(copy, "after compact");
  EXPECT_EQ(copy.y[0], -998.0);  // old index 1 of the reversed store: element 998
}

}  // namespace
}  // namespace floes
