// fuzz_triangulate.cpp - dt3::triangulate on small, heavily degenerate point sets.
//
// Input layout (every byte string decodes to some case, so mutations stay meaningful):
//   byte 0: bits 0-1 thread count - 1, bits 2-4 scale, bits 5-6 coordinate range, bit 7 nudges
//   byte 1: bits 0-1 offset, bit 2 insertion rule
//   then 3 bytes a point (at most kMaxPoints): coordinate v = (b & 15) mod (range + 1), placed
//   at offset + v * scale, then moved one ulp up (bit 4) or down (bit 5) when nudges are on.
// Tiny integer ranges make co-planar, co-spherical and duplicate points the rule; the scales
// and offsets move them to the edges of the supported range and into cancellation.
//
// The outcome is predicted independently: kInvalidInput iff a coordinate is outside
// [2^-140, 2^140] (and not 0), else kDegenerate iff no four points span a tet, else a mesh that
// must pass the exact verifier, have consistent neighbours and duplicate map, match a run on one
// thread with the default rule, and (when CGAL is built) match CGAL's tets. Anything else aborts.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dt3/triangulate.hpp"
#include "dt3/verify.hpp"
#include "fuzz_support.hpp"
#include "predicates/predicates.hpp"
#include "triangulation_checks.hpp"
#ifdef DT3_FUZZ_HAVE_CGAL
#include "support/cgal_dt.hpp"
#endif

namespace {

using dt3::ErrorCode;
using dt3::fuzz::fail;

// The cap on work: 200 points take well under a second even instrumented and with every
// predicate going exact (coordinates near 2^137 nudged by an ulp), yet hold every degeneracy.
constexpr std::size_t kMaxPoints = 200;
constexpr double kScales[8] = {1, 2, 0.5, 3, 0.1, 0x1p-60, 0x1p+137, 0x1p-141};
constexpr int kRanges[4] = {1, 2, 3, 15};
constexpr double kOffsets[4] = {0, 0x1p+20, -2.5, 1e9};

struct Case {
  std::vector<double> xyz;
  dt3::Options options;
};

Case decode(const std::uint8_t* data, std::size_t size) {
  Case c;
  const std::uint8_t b0 = data[0], b1 = data[1];
  c.options.threads = 1 + (b0 & 3);
  c.options.rule = (b1 & 4) ? dt3::InsertionRule::kFirst : dt3::InsertionRule::kCircumcenter;
  c.options.check = true;  // the mesh invariants after every phase, as kInternal
  const double scale = kScales[(b0 >> 2) & 7], offset = kOffsets[b1 & 3];
  const int range = kRanges[(b0 >> 5) & 3];
  const bool nudges = (b0 & 0x80) != 0;
  const std::size_t n = std::min((size - 2) / 3, kMaxPoints);
  c.xyz.reserve(3 * n);
  for (std::size_t i = 0; i < 3 * n; ++i) {
    const std::uint8_t b = data[2 + i];
    double x = offset + (b & 15) % (range + 1) * scale;
    if (nudges && (b & 0x10) && !(b & 0x20)) x = std::nextafter(x, HUGE_VAL);
    if (nudges && (b & 0x20) && !(b & 0x10)) x = std::nextafter(x, -HUGE_VAL);
    c.xyz.push_back(x);
  }
  return c;
}

// The documented range, restated here rather than taken from the library.
bool all_in_range(const std::vector<double>& xyz) {
  for (double x : xyz) {
    const double a = std::fabs(x);
    if (x != 0 && !(a >= 0x1p-140 && a <= 0x1p+140)) return false;
  }
  return true;
}

enum class Expect { kInvalidInput, kDegenerate, kMesh };

Expect predict(const Case& c) {
  if (!all_in_range(c.xyz)) return Expect::kInvalidInput;
  return dt3::fuzz::spans_a_tet(c.xyz) ? Expect::kMesh : Expect::kDegenerate;
}

std::string expectation_name(Expect e) {
  return e == Expect::kInvalidInput ? "kInvalidInput" : e == Expect::kDegenerate ? "kDegenerate"
                                                                                  : "a mesh";
}

void expect_refusal(const Case& c, Expect want) {
  const std::size_t n = c.xyz.size() / 3;
  try {
    dt3::triangulate(c.xyz.data(), n, c.options);
  } catch (const dt3::Error& e) {
    const ErrorCode code = want == Expect::kInvalidInput ? ErrorCode::kInvalidInput
                                                         : ErrorCode::kDegenerate;
    if (e.code() == code) return;
    fail("expected " + expectation_name(want) + ", got code " + std::to_string(e.exit_code()) +
         ": " + e.what());
  } catch (...) {
    dt3::fuzz::accept_only({});
  }
  fail("expected " + expectation_name(want) + ", got a mesh");
}

dt3::Triangulation run(const Case& c, const dt3::Options& options) {
  try {
    return dt3::triangulate(c.xyz.data(), c.xyz.size() / 3, options);
  } catch (...) {
    dt3::fuzz::accept_only({});
  }
  fail("unreachable");
}

void expect_mesh(const Case& c) {
  const std::size_t n = c.xyz.size() / 3;
  const dt3::Triangulation tri = run(c, c.options);
  dt3::VerifyOptions vo;
  vo.threads = 1;
  const dt3::VerifyReport report = dt3::verify_delaunay(c.xyz.data(), n, tri.tets.data(),
                                                        tri.size(), vo);
  if (!report.ok) {
    std::string why = report.summary();
    for (const std::string& p : report.problems) why += "\n  " + p;
    fail("verifier rejected the mesh: " + why);
  }
  dt3::fuzz::expect_consistent(c.xyz, tri, report.hull_facets);
  const std::vector<std::uint32_t> tets = dt3::fuzz::sorted_tets(tri.tets);
  dt3::Options plain;
  plain.threads = 1;
  if (dt3::fuzz::sorted_tets(run(c, plain).tets) != tets) {
    fail("tets differ from a one-thread run with the default rule");
  }
#ifdef DT3_FUZZ_HAVE_CGAL
  if (dt3::fuzz::sorted_tets(dt3::test::cgal_delaunay(c.xyz.data(), n)) != tets) {
    fail("tets differ from CGAL's Delaunay_triangulation_3");
  }
#endif
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const Case c = decode(data, size);
  const Expect want = predict(c);
  if (want == Expect::kMesh) {
    expect_mesh(c);
  } else {
    expect_refusal(c, want);
  }
  return 0;
}
