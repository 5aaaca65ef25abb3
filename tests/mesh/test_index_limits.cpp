// test_index_limits.cpp - the 32-bit id limits are enforced at their boundary, cheaply: the
// size checks run on sizes that are never allocated, and triangulate() refuses a point count
// beyond the vertex ids before it reads a single coordinate (the array passed is null).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>

#include "dt3/error.hpp"
#include "dt3/triangulate.hpp"
#include "mesh/tet_mesh.hpp"
#include "phases/memory_budget.hpp"

namespace dt3 {
namespace {

template <class F>
std::string error_of(F&& f, ErrorCode want) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(static_cast<int>(e.code()), static_cast<int>(want)) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "nothing thrown";
  return "";
}

TEST(IndexLimits, FacetRefsOfTheLastSlotStayBelowTheMarkers) {
  const TetId last = static_cast<TetId>(kMaxTets - 1);
  for (int f = 0; f < 4; ++f) {
    FacetRef r = make_ref(last, f);
    EXPECT_LT(r, kNoFacet);
    EXPECT_EQ(ref_tet(r), last);
    EXPECT_EQ(ref_facet(r), f);
  }
  // One slot more and its last facet would be kNoFacet itself: the limit is tight.
  EXPECT_EQ(std::uint64_t{4} * (kMaxTets + 1) + 3, std::uint64_t{kNoFacet});
}

TEST(IndexLimits, TetSlotCheckAcceptsTheLimitItself) {
  EXPECT_NO_THROW(check_tet_slots(0));
  EXPECT_NO_THROW(check_tet_slots(kMaxTets));
}

TEST(IndexLimits, TetSlotCheckRefusesOneMore) {
  std::string what = error_of([] { check_tet_slots(kMaxTets + 1); }, ErrorCode::kResources);
  EXPECT_NE(what.find(std::to_string(kMaxTets + 1) + " tets"), std::string::npos) << what;
  EXPECT_NE(what.find("32-bit"), std::string::npos) << what;
}

TEST(IndexLimits, TetSlotCheckRefusesTheLargestSize) {
  error_of([] { check_tet_slots(std::numeric_limits<std::size_t>::max()); }, ErrorCode::kResources);
}

TEST(IndexLimits, MeshResizeBeyondTheLimitThrowsBeforeAllocating) {
  TetMesh mesh;
  mesh.resize(5);
  error_of([&] { mesh.resize(kMaxTets + 1); }, ErrorCode::kResources);
  EXPECT_EQ(mesh.size(), 5u);  // unchanged: nothing was allocated
}

TEST(IndexLimits, PointCountCheckAcceptsTheLimitItself) {
  EXPECT_NO_THROW(check_point_count(kMaxVertices));
  EXPECT_LT(kMaxVertices, std::size_t{kGhostVertex});  // the reserved ids stay free
  EXPECT_LT(kMaxVertices, std::size_t{kDeadVertex});
}

TEST(IndexLimits, PointCountCheckRefusesOneMore) {
  std::string what = error_of([] { check_point_count(kMaxVertices + 1); }, ErrorCode::kResources);
  EXPECT_NE(what.find(std::to_string(kMaxVertices + 1) + " points"), std::string::npos) << what;
  EXPECT_NE(what.find("32-bit vertex ids"), std::string::npos) << what;
}

TEST(IndexLimits, TriangulateRefusesTwoToThe32PointsWithoutReadingThem) {
  std::string what =
      error_of([] { triangulate(nullptr, std::size_t{1} << 32); }, ErrorCode::kResources);
  EXPECT_NE(what.find("4294967296 points"), std::string::npos) << what;
}

TEST(IndexLimits, TriangulateRefusesOneBeyondTheVertexIdsWithoutReadingThem) {
  error_of([] { triangulate(nullptr, kMaxVertices + 1); }, ErrorCode::kResources);
}

TEST(IndexLimits, TriangulateAtTheVertexLimitIsRefusedByTheMemoryCheck) {
  // kMaxVertices points pass the id check; a budget far below their ~5 TB stops them before
  // any coordinate is read (the array is null).
  ASSERT_EQ(::setenv("DT3_MEMORY_LIMIT", "64G", 1), 0);
  std::string what = error_of([] { triangulate(nullptr, kMaxVertices); }, ErrorCode::kResources);
  ::unsetenv("DT3_MEMORY_LIMIT");
  EXPECT_NE(what.find("needs about"), std::string::npos) << what;
}

}  // namespace
}  // namespace dt3
