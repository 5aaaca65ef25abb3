// problems.cpp - bounded problem lists and their one-line descriptions.
#include "verify/problems.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <tuple>

namespace dt3::verifier {

bool operator<(const Problem& a, const Problem& b) {
  return std::tie(a.kind, a.index, a.other, a.v[0], a.v[1], a.v[2], a.value) <
         std::tie(b.kind, b.index, b.other, b.v[0], b.v[1], b.v[2], b.value);
}

void ProblemList::add(const Problem& p) {
  if (keep_ == 0) return;
  items_.push_back(p);
  if (items_.size() >= 4 * keep_ + 16) trim();
}

void ProblemList::absorb(const ProblemList& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
  trim();
}

std::vector<Problem> ProblemList::sorted() const {
  std::vector<Problem> out = items_;
  std::sort(out.begin(), out.end());
  if (out.size() > keep_) out.resize(keep_);
  return out;
}

void ProblemList::trim() {
  if (items_.size() <= keep_) return;
  std::nth_element(items_.begin(), items_.begin() + static_cast<std::ptrdiff_t>(keep_),
                   items_.end());
  items_.resize(keep_);
}

namespace {

std::string tet_text(const VerifyContext& ctx, std::uint64_t t) {
  const std::uint32_t* v = ctx.tet(t);
  char buf[96];
  std::snprintf(buf, sizeof buf, "tet %llu (%u %u %u %u)", static_cast<unsigned long long>(t), v[0],
                v[1], v[2], v[3]);
  return buf;
}

std::string point_text(const VerifyContext& ctx, std::uint64_t i) {
  const double* p = ctx.xyz + 3 * i;
  char buf[128];
  std::snprintf(buf, sizeof buf, "point %llu (%.17g %.17g %.17g)",
                static_cast<unsigned long long>(i), p[0], p[1], p[2]);
  return buf;
}

std::string ids(const std::uint32_t* v, int k) {
  std::string s = "(";
  for (int i = 0; i < k; ++i) {
    if (i) s += ' ';
    s += std::to_string(v[i]);
  }
  return s + ")";
}

// Problems about a facet or an edge shared by two tets.
std::string describe_pair(const Problem& p, const VerifyContext& ctx) {
  const std::string t1 = tet_text(ctx, p.index);
  const std::string t2 = p.other == Problem::kNone ? "?" : tet_text(ctx, p.other);
  switch (p.kind) {
    case ProblemKind::kOvershared:
      return "facet " + ids(p.v, 3) + " is in " + std::to_string(p.value) + " tets, e.g. " + t1 +
             " and " + t2;
    case ProblemKind::kSameOrientation:
      return "facet " + ids(p.v, 3) + " has the same orientation in " + t1 + " and " + t2 +
             " (the tets overlap)";
    case ProblemKind::kHullMisoriented:
      return "hull edge " + ids(p.v, 2) + " runs the same way in the hull facets of " + t1 +
             " and " + t2;
    case ProblemKind::kHullReflex:
      return "hull edge " + ids(p.v, 2) + " between " + t1 + " and " + t2 +
             (p.value < 0 ? " is reflex (hull not convex)"
                          : " is flat with both facets on one side (folded hull)");
    default:  // kNonDelaunay
      return "facet " + ids(p.v, 3) + " is not locally Delaunay: vertex " +
             std::to_string(p.value) + " of " + t2 + " is strictly inside the circumsphere of " +
             t1;
  }
}

}  // namespace

std::string describe(const Problem& p, const VerifyContext& ctx) {
  switch (p.kind) {
    case ProblemKind::kBadIndex:
      return tet_text(ctx, p.index) + ": vertex id " + std::to_string(ctx.tet(p.index)[p.value]) +
             " out of range (" + std::to_string(ctx.n) + " points)";
    case ProblemKind::kDegenerate:
      return tet_text(ctx, p.index) + ": repeated vertex";
    case ProblemKind::kNonPositive:
      return tet_text(ctx, p.index) +
             (p.value == 0 ? ": flat (orient3d == 0)" : ": negatively oriented (orient3d < 0)");
    case ProblemKind::kHullNonmanifold:
      return "hull edge " + ids(p.v, 2) + " (at " + tet_text(ctx, p.index) + ") is in " +
             std::to_string(p.value) + " hull facet(s), not 2";
    case ProblemKind::kMissingPoint:
      return point_text(ctx, p.index) + " is no vertex of any tet";
    case ProblemKind::kDuplicateVertex:
      return point_text(ctx, p.index) + " is a vertex and so is the equal point " +
             std::to_string(p.other);
    case ProblemKind::kNoProbe:
      return "no tet is positive: no probe point, cannot check the covering";
    case ProblemKind::kProbeCovered:
      return tet_text(ctx, p.index) + " overlaps " + tet_text(ctx, p.other) +
             " (both hold that tet's probe point)";
    case ProblemKind::kHullFacingAway:
      return "hull facet " + ids(p.v, 3) + " of " + tet_text(ctx, p.index) +
             " faces away from the interior (the hull is not one convex surface)";
    case ProblemKind::kEuler:
      return "Euler characteristic V - E + F - T = " + std::to_string(p.value) + ", not 1";
    default:
      return describe_pair(p, ctx);
  }
}

}  // namespace dt3::verifier
