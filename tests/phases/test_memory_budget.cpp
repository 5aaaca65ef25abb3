// test_memory_budget.cpp - the up-front memory check: the estimate, the byte-size parser, the
// DT3_MEMORY_LIMIT override, and triangulate() refusing before it allocates.
#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <string>

#include "dt3/error.hpp"
#include "dt3/generate.hpp"
#include "dt3/triangulate.hpp"
#include "phases/memory_budget.hpp"

namespace dt3 {
namespace {

// Sets DT3_MEMORY_LIMIT for one scope.
class MemoryLimit {
 public:
  explicit MemoryLimit(const char* value) { ::setenv("DT3_MEMORY_LIMIT", value, 1); }
  ~MemoryLimit() { ::unsetenv("DT3_MEMORY_LIMIT"); }
};

TEST(MemoryBudget, ParsesBytesWithBinarySuffixes) {
  EXPECT_EQ(parse_byte_size("0"), 0u);
  EXPECT_EQ(parse_byte_size("123"), 123u);
  EXPECT_EQ(parse_byte_size("64K"), 64u << 10);
  EXPECT_EQ(parse_byte_size("512m"), std::size_t{512} << 20);
  EXPECT_EQ(parse_byte_size("2G"), std::size_t{2} << 30);
  EXPECT_EQ(parse_byte_size("1t"), std::size_t{1} << 40);
}

TEST(MemoryBudget, RefusesMalformedSizes) {
  for (const char* bad : {"", "G", "-1", "1.5G", "12 G", "1GB", "10X", "0x10", " 5"})
    EXPECT_FALSE(parse_byte_size(bad).has_value()) << "'" << bad << "'";
  EXPECT_FALSE(parse_byte_size("99999999999999999999").has_value());  // overflow
  EXPECT_FALSE(parse_byte_size("20000000T").has_value());             // overflow by suffix
}

TEST(MemoryBudget, EstimateGrowsWithThePointsAndSaturates) {
  EXPECT_EQ(estimated_peak_bytes(0), kPeakBytesFixed);
  EXPECT_EQ(estimated_peak_bytes(1000000), kPeakBytesFixed + 1000000 * kPeakBytesPerPoint);
  EXPECT_EQ(estimated_peak_bytes(std::numeric_limits<std::size_t>::max()),
            std::numeric_limits<std::size_t>::max());
}

TEST(MemoryBudget, EstimateCoversTheMeasuredPeak) {
  // Measured with `dt3 triangulate --stats -` (peak_rss_bytes), uniform points, 2 threads.
  EXPECT_GE(estimated_peak_bytes(200000), std::size_t{104521728});
  EXPECT_GE(estimated_peak_bytes(1000000), std::size_t{494206976});
  EXPECT_GE(estimated_peak_bytes(2000000), std::size_t{935702528});
}

TEST(MemoryBudget, CheckNamesNeedAvailableAndSource) {
  MemoryAvailable avail{std::size_t{1} << 30, "MemAvailable", false};
  EXPECT_NO_THROW(check_memory(std::size_t{1} << 30, avail, 5));
  try {
    check_memory(std::size_t{3} << 30, avail, 2000000);
    ADD_FAILURE() << "nothing thrown";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kResources);
    EXPECT_STREQ(e.what(),
                 "triangulating 2000000 points needs about 3 GiB, 1 GiB available (MemAvailable)");
  }
}

TEST(MemoryBudget, EnvironmentOverridesWhatIsAvailable) {
  MemoryLimit limit("3M");
  std::optional<MemoryAvailable> a = available_memory();
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->bytes, std::size_t{3} << 20);
  EXPECT_EQ(a->source, "DT3_MEMORY_LIMIT");
}

TEST(MemoryBudget, WithoutOverrideLinuxReportsSomething) {
  ::unsetenv("DT3_MEMORY_LIMIT");
  std::optional<MemoryAvailable> a = available_memory();
  ASSERT_TRUE(a.has_value());  // /proc/meminfo has MemAvailable
  EXPECT_GT(a->bytes, 0u);
  EXPECT_FALSE(a->source.empty());
}

TEST(MemoryBudget, TriangulateRefusesWhenTheLimitIsTooSmall) {
  std::vector<double> xyz = generate_points(Distribution::kUniform, 1000, 1);
  MemoryLimit limit("1M");
  try {
    triangulate(xyz.data(), 1000);
    ADD_FAILURE() << "nothing thrown";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kResources);
    std::string what = e.what();
    EXPECT_NE(what.find("triangulating 1000 points needs about"), std::string::npos) << what;
    EXPECT_NE(what.find("GiB available (DT3_MEMORY_LIMIT)"), std::string::npos) << what;
  }
}

TEST(MemoryBudget, TriangulateRunsWhenTheLimitIsEnough) {
  std::vector<double> xyz = generate_points(Distribution::kUniform, 1000, 1);
  MemoryLimit limit("1G");
  EXPECT_GT(triangulate(xyz.data(), 1000).size(), 0u);
}

TEST(MemoryBudget, MalformedLimitIsUsageError) {
  std::vector<double> xyz = generate_points(Distribution::kUniform, 100, 1);
  MemoryLimit limit("lots");
  try {
    triangulate(xyz.data(), 100);
    ADD_FAILURE() << "nothing thrown";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUsage);
    EXPECT_NE(std::string(e.what()).find("DT3_MEMORY_LIMIT='lots'"), std::string::npos) << e.what();
  }
}

TEST(MemoryBudget, GuardTurnsNestedCallsIntoTheWork) {
  // The outer call runs the checks and the work; a result comes back, so the guard did not
  // swallow the nested call.
  std::vector<double> xyz = generate_points(Distribution::kUniform, 200, 2);
  std::optional<Triangulation> tri = guarded_entry(xyz.data(), 200, Options{});
  ASSERT_TRUE(tri.has_value());
  EXPECT_EQ(tri->tets.size(), triangulate(xyz.data(), 200).tets.size());
}

}  // namespace
}  // namespace dt3
