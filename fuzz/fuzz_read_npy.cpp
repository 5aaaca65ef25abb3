// fuzz_read_npy.cpp - the .npy reader on arbitrary bytes: it refuses with kFormat or
// kInvalidInput, or returns finite points (float32 or float64, either byte order, C or Fortran
// order) that the '<f8' writer reproduces bit for bit.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dt3/io.hpp"
#include "fuzz_support.hpp"

namespace {

dt3::fuzz::ScratchFile g_in("read_npy", ".npy");
dt3::fuzz::ScratchFile g_out("read_npy-out", ".npy");

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using dt3::ErrorCode;
  std::vector<double> xyz;
  try {
    xyz = dt3::read_points(g_in.write(data, size), dt3::PointFormat::kNpy);
  } catch (...) {
    dt3::fuzz::accept_only({ErrorCode::kFormat, ErrorCode::kInvalidInput});
    return 0;
  }
  dt3::fuzz::expect_points_round_trip(xyz, g_out.path(), dt3::PointFormat::kNpy);
  return 0;
}
