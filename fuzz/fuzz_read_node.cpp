// fuzz_read_node.cpp - the TetGen .node reader on arbitrary bytes: it refuses with kFormat or
// kInvalidInput, or returns finite points and an index base (0 or 1, 0 for no points) that
// write_node reproduces bit for bit, base included.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dt3/io.hpp"
#include "fuzz_support.hpp"

namespace {

dt3::fuzz::ScratchFile g_in("read_node", ".node");
dt3::fuzz::ScratchFile g_out("read_node-out", ".node");

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using dt3::ErrorCode;
  std::vector<double> xyz;
  int base = -1;
  try {
    xyz = dt3::read_node(g_in.write(data, size), &base);
  } catch (...) {
    dt3::fuzz::accept_only({ErrorCode::kFormat, ErrorCode::kInvalidInput});
    return 0;
  }
  if (base != 0 && base != 1) dt3::fuzz::fail("index base " + std::to_string(base));
  if (xyz.empty() && base != 0) dt3::fuzz::fail("index base 1 for a file with no points");
  // The generic round trip writes base 0; this one keeps the file's own base.
  dt3::fuzz::expect_points_round_trip(xyz, g_out.path(), dt3::PointFormat::kNode);
  int back_base = -1;
  try {
    dt3::write_node(g_out.path(), xyz.data(), xyz.size() / 3, base);
    if (dt3::read_node(g_out.path(), &back_base) != xyz) dt3::fuzz::fail("points differ");
  } catch (const std::exception& e) {
    dt3::fuzz::fail(std::string("round trip threw: ") + e.what());
  }
  if (back_base != base) dt3::fuzz::fail("index base changed in the round trip");
  return 0;
}
