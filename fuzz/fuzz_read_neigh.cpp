// fuzz_read_neigh.cpp - the TetGen .neigh reader on arbitrary bytes: it refuses with kFormat or
// kInvalidInput, or returns 4 neighbours per tet, each -1 or a 0-based tet number, which
// write_neigh reproduces in either index base.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dt3/io.hpp"
#include "fuzz_support.hpp"

namespace {

dt3::fuzz::ScratchFile g_in("read_neigh", ".neigh");
dt3::fuzz::ScratchFile g_out("read_neigh-out", ".neigh");

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using dt3::ErrorCode;
  std::vector<std::int64_t> nb;
  try {
    nb = dt3::read_neigh(g_in.write(data, size));
  } catch (...) {
    dt3::fuzz::accept_only({ErrorCode::kFormat, ErrorCode::kInvalidInput});
    return 0;
  }
  if (nb.size() % 4 != 0) dt3::fuzz::fail("neighbours not a multiple of 4");
  for (std::int64_t t : nb) {
    if (t < -1) dt3::fuzz::fail("neighbour " + std::to_string(t) + " below -1");
  }
  for (int base : {0, 1}) {
    try {
      dt3::write_neigh(g_out.path(), nb.data(), nb.size() / 4, base);
      if (dt3::read_neigh(g_out.path()) != nb) {
        dt3::fuzz::fail("neighbours differ after a round trip in base " + std::to_string(base));
      }
    } catch (const std::exception& e) {
      dt3::fuzz::fail(std::string("round trip threw: ") + e.what());
    }
  }
  return 0;
}
