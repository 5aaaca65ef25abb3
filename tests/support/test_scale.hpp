// test_scale.hpp - DT3_TEST_SCALE, a divisor for the sizes of the heaviest tests. Sanitizer
// builds run several times slower, so scripts/asan.sh sets it (4) and those tests run the
// same checks on smaller inputs; unset, every test keeps its full size.
#pragma once

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace dt3::test {

// 1 when DT3_TEST_SCALE is unset or empty; a value that is not a positive integer throws,
// failing the test that asked rather than silently testing at full or no size.
inline std::size_t test_scale() {
  const char* s = std::getenv("DT3_TEST_SCALE");
  if (!s || !*s) return 1;
  std::size_t v = 0;
  const char* end = s + std::strlen(s);
  auto [ptr, ec] = std::from_chars(s, end, v);
  if (ec != std::errc{} || ptr != end || v == 0) {
    throw std::invalid_argument(std::string("DT3_TEST_SCALE must be a positive integer, got '") +
                                s + "'");
  }
  return v;
}

// n divided by the scale, never below `at_least`.
inline std::size_t scaled(std::size_t n, std::size_t at_least = 1) {
  return std::max(n / test_scale(), at_least);
}

}  // namespace dt3::test
