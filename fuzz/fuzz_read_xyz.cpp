// fuzz_read_xyz.cpp - the .xyz reader on arbitrary bytes: it refuses with kFormat or
// kInvalidInput, or returns finite points that the .xyz writer reproduces bit for bit.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dt3/io.hpp"
#include "fuzz_support.hpp"

namespace {

dt3::fuzz::ScratchFile g_in("read_xyz", ".xyz");
dt3::fuzz::ScratchFile g_out("read_xyz-out", ".xyz");

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using dt3::ErrorCode;
  std::vector<double> xyz;
  try {
    xyz = dt3::read_points(g_in.write(data, size), dt3::PointFormat::kXyz);
  } catch (...) {
    dt3::fuzz::accept_only({ErrorCode::kFormat, ErrorCode::kInvalidInput});
    return 0;
  }
  if (xyz.empty()) dt3::fuzz::fail(".xyz reader returned no points without an error");
  dt3::fuzz::expect_points_round_trip(xyz, g_out.path(), dt3::PointFormat::kXyz);
  return 0;
}
