// fuzz_read_ele.cpp - the TetGen .ele reader on arbitrary bytes: it refuses with kFormat or
// kInvalidInput, or returns 4 vertex ids per tet (each at most 2^32 - 2, the largest id the
// reader admits) and an index base that write_ele reproduces exactly.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include "dt3/io.hpp"
#include "fuzz_support.hpp"

namespace {

dt3::fuzz::ScratchFile g_in("read_ele", ".ele");
dt3::fuzz::ScratchFile g_out("read_ele-out", ".ele");

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using dt3::ErrorCode;
  dt3::TetFile file;
  try {
    file = dt3::read_ele(g_in.write(data, size));
  } catch (...) {
    dt3::fuzz::accept_only({ErrorCode::kFormat, ErrorCode::kInvalidInput});
    return 0;
  }
  if (file.tets.size() % 4 != 0) dt3::fuzz::fail("ids not a multiple of 4");
  if (file.first_index != 0 && file.first_index != 1) dt3::fuzz::fail("bad index base");
  if (file.tets.empty() && file.first_index != 0) dt3::fuzz::fail("base 1 with no tets");
  for (std::uint32_t v : file.tets) {
    if (v == std::numeric_limits<std::uint32_t>::max()) dt3::fuzz::fail("id 2^32 - 1 admitted");
  }
  dt3::TetFile back;
  try {
    dt3::write_ele(g_out.path(), file.tets.data(), file.tets.size() / 4, file.first_index);
    back = dt3::read_ele(g_out.path());
  } catch (const std::exception& e) {
    dt3::fuzz::fail(std::string("round trip threw: ") + e.what());
  }
  if (back.tets != file.tets || back.first_index != file.first_index) {
    dt3::fuzz::fail("tets or index base differ after write and read back");
  }
  return 0;
}
