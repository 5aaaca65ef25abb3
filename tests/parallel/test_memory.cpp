// Tests of parallel/memory.hpp's page helpers: populate_small_pages() faults in the 4 KiB
// pages at an array's ends (all of a small one) and leaves the whole 2 MiB pages inside to
// the first write, and neither changes what the memory reads.
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "parallel/memory.hpp"

namespace dt3 {
namespace {

constexpr std::size_t kHuge = std::size_t{2} << 20, kPage = 4096;

// A mapping of `bytes` starting on a 2 MiB boundary, advised to 4 KiB pages so that
// residency can be read page by page.
class Mapping {
 public:
  explicit Mapping(std::size_t bytes) : len_(bytes + kHuge) {
    raw_ = mmap(nullptr, len_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw_ == MAP_FAILED) raw_ = nullptr;
    if (!raw_) return;
    const auto a = reinterpret_cast<std::uintptr_t>(raw_);
    base_ = reinterpret_cast<char*>((a + kHuge - 1) & ~std::uintptr_t{kHuge - 1});
    madvise(base_, bytes, MADV_NOHUGEPAGE);
  }
  ~Mapping() {
    if (raw_) munmap(raw_, len_);
  }
  char* base() const { return base_; }
  // Whether the 4 KiB page at base() + offset is resident.
  bool resident(std::size_t offset) const {
    unsigned char v = 0;
    return mincore(base_ + offset, kPage, &v) == 0 && (v & 1);
  }

 private:
  std::size_t len_;
  void* raw_ = nullptr;
  char* base_ = nullptr;
};

// MADV_POPULATE_WRITE is Linux 5.14 on; elsewhere the helpers are advice that does nothing.
bool kernel_populates() {
  Mapping m(kPage);
  return m.base() && madvise(m.base(), kPage, 23) == 0;
}

TEST(Memory, PopulateSmallPagesFaultsInTheEndsOnly) {
  if (!kernel_populates()) GTEST_SKIP() << "no MADV_POPULATE_WRITE";
  Mapping m(8 * kHuge);
  ASSERT_NE(m.base(), nullptr);
  // [1 MiB, 6.5 MiB): the ends [1, 2) and [6, 6.5) MiB, the whole pages [2, 6) MiB inside
  const std::size_t begin = kHuge / 2, end = 3 * kHuge + kHuge / 4;
  populate_small_pages(m.base() + begin, end - begin);
  EXPECT_FALSE(m.resident(begin - kPage));
  EXPECT_TRUE(m.resident(begin));
  EXPECT_TRUE(m.resident(kHuge - kPage));
  EXPECT_FALSE(m.resident(kHuge));
  EXPECT_FALSE(m.resident(3 * kHuge - kPage));
  EXPECT_TRUE(m.resident(3 * kHuge));
  EXPECT_TRUE(m.resident(end - kPage));
  EXPECT_FALSE(m.resident(end));
  for (std::size_t i = begin; i < end; i += 512) EXPECT_EQ(m.base()[i], 0) << i;
}

TEST(Memory, PopulateSmallPagesFaultsInAllOfASmallArray) {
  if (!kernel_populates()) GTEST_SKIP() << "no MADV_POPULATE_WRITE";
  Mapping m(2 * kHuge);
  ASSERT_NE(m.base(), nullptr);
  const std::size_t begin = kHuge - 64 * kPage, end = kHuge + 64 * kPage;  // across a boundary
  populate_small_pages(m.base() + begin, end - begin);
  for (std::size_t off = begin; off < end; off += kPage) EXPECT_TRUE(m.resident(off)) << off;
  EXPECT_FALSE(m.resident(begin - kPage));
  EXPECT_FALSE(m.resident(end));
}

// reserve_populated() keeps what the vector holds and leaves its size alone.
TEST(Memory, ReservePopulatedKeepsTheElements) {
  BigVector<std::uint32_t> v(1000);
  for (std::uint32_t i = 0; i < 1000; ++i) v[i] = 3 * i;
  reserve_populated(v, 3'000'000);
  EXPECT_EQ(v.size(), 1000u);
  EXPECT_GE(v.capacity(), 3'000'000u);
  for (std::uint32_t i = 0; i < 1000; ++i) ASSERT_EQ(v[i], 3 * i);
  v.resize(3'000'000, 7);
  EXPECT_EQ(v[2'999'999], 7u);
}

}  // namespace
}  // namespace dt3
