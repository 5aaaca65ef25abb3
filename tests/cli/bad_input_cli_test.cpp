// bad_input_cli_test.cpp - `dt3 triangulate` and `dt3 verify` on bad inputs, files, options
// and limits: each invalid case exits with its documented code (docs/exit-codes.md), prints
// exactly one line "dt3: ..." naming the problem, and leaves no output and no temporary file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "cli/cli_run.hpp"
#include "dt3/generate.hpp"
#include "dt3/io.hpp"

namespace dt3 {
namespace {

using test::ScratchDir;
using test::write_bytes;

// Runs `<prefix> dt3 <args>` through the shell (prefix: environment or ulimit), from dir.
CliResult run_cli(const ScratchDir& dir, const std::string& args, const std::string& prefix = "") {
  ScratchDir streams;  // outside dir, so dir's listing shows only what dt3 left
  std::string out = streams.file("out"), err = streams.file("err");
  std::string cmd = "cd '" + dir.path().string() + "' && " + prefix + " '" DT3_CLI_PATH "' " +
                    args + " >'" + out + "' 2>'" + err + "'";
  int raw = std::system(cmd.c_str());
  CliResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = test::read_bytes(out);
  r.err = test::read_bytes(err);
  return r;
}

std::vector<std::string> listing(const ScratchDir& dir) {
  std::vector<std::string> e = dir.entries();
  std::sort(e.begin(), e.end());
  return e;
}

// The run fails with `status`, one stderr line "dt3: ..." holding every needle, and the
// directory holds exactly what it held before.
void expect_cli_error(const ScratchDir& dir, const std::string& args, int status,
                      std::initializer_list<std::string> needles, const std::string& prefix = "") {
  const std::vector<std::string> before = listing(dir);
  CliResult r = run_cli(dir, args, prefix);
  EXPECT_EQ(r.status, status) << args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("dt3: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line: " << r.err;
  for (const std::string& needle : needles)
    EXPECT_NE(r.err.find(needle), std::string::npos) << "lacks '" << needle << "': " << r.err;
  EXPECT_EQ(listing(dir), before) << args << ": left files behind";
}

void expect_triangulate_error(const std::string& text, const char* name, int status,
                              std::initializer_list<std::string> needles) {
  ScratchDir dir;
  write_bytes(dir.file(name), text);
  expect_cli_error(dir, std::string("triangulate ") + name + " -o m.ele --stats s.json", status,
                   needles);
}

std::string xyz_text(const std::vector<double>& xyz) {
  ScratchDir dir;
  write_points(dir.file("p.xyz"), xyz.data(), xyz.size() / 3);
  return test::read_bytes(dir.file("p.xyz"));
}

const char* const kCube =
    "0 0 0\n1 0 0.1\n0 1 0.2\n1 1 0.3\n0.1 0 1\n1 0.2 1\n0 1 1.1\n1 1 1.2\n";

// Triangulates p.xyz in dir (exit 0) and verifies the mesh with `dt3 verify` (exit 0).
void expect_triangulates(const ScratchDir& dir, const std::string& extra = "") {
  CliResult r = run_cli(dir, "triangulate p.xyz -o m.ele " + extra);
  ASSERT_EQ(r.status, 0) << r.err;
  CliResult v = run_cli(dir, "verify p.xyz m.ele");
  EXPECT_EQ(v.status, 0) << v.out << v.err;
  EXPECT_EQ(read_points(dir.file("m.node")), read_points(dir.file("p.xyz")));
}

TEST(CliBadInput, EmptyXyzFileIsFormatError) {
  expect_triangulate_error("", "p.xyz", 4, {"p.xyz", "no points"});
}

TEST(CliBadInput, CommentOnlyXyzFileIsFormatError) {
  expect_triangulate_error("# nothing here\n\n", "p.xyz", 4, {"p.xyz", "no points"});
}

TEST(CliBadInput, NodeDeclaringZeroPointsIsDegenerate) {
  expect_triangulate_error("0 3 0 0\n", "p.node", 6, {"0 points"});
}

TEST(CliBadInput, OnePointIsDegenerate) {
  expect_triangulate_error("1 2 3\n", "p.xyz", 6, {"1 points", "at least 4"});
}

TEST(CliBadInput, TwoPointsAreDegenerate) {
  expect_triangulate_error("0 0 0\n1 1 1\n", "p.xyz", 6, {"2 points"});
}

TEST(CliBadInput, ThreePointsAreDegenerate) {
  expect_triangulate_error("0 0 0\n1 0 0\n0 1 0\n", "p.xyz", 6, {"3 points"});
}

TEST(CliBadInput, FourCoplanarPointsAreDegenerate) {
  expect_triangulate_error("0 0 0\n1 0 0\n0 1 0\n1 1 0\n", "p.xyz", 6,
                           {"input spans only a plane: no tetrahedra"});
}

TEST(CliBadInput, AllCoplanarPointsAreDegenerate) {
  expect_triangulate_error(xyz_text(generate_points(Distribution::kCoplanar, 500, 2)), "p.xyz",
                           6, {"input spans only a plane: no tetrahedra"});
}

TEST(CliBadInput, CollinearPointsAreDegenerate) {
  expect_triangulate_error(xyz_text(generate_points(Distribution::kCollinear, 500, 2)), "p.xyz",
                           6, {"input spans only a line: no tetrahedra"});
}

TEST(CliBadInput, AllPointsEqualAreDegenerate) {
  std::string text;
  for (int i = 0; i < 100; ++i) text += "0.5 0.25 -1\n";
  expect_triangulate_error(text, "p.xyz", 6, {"only 1 distinct points"});
}

TEST(CliBadInput, NinetyNinePercentDuplicatesTriangulateAndVerify) {
  std::vector<double> distinct = generate_points(Distribution::kUniform, 30, 5), xyz = distinct;
  std::mt19937_64 rng(7);
  while (xyz.size() < 3 * 3000) {
    std::size_t k = rng() % 30;
    xyz.insert(xyz.end(), distinct.begin() + 3 * k, distinct.begin() + 3 * k + 3);
  }
  ScratchDir dir;
  write_points(dir.file("p.xyz"), xyz.data(), xyz.size() / 3);
  expect_triangulates(dir);
}

// NaN / Inf in each coordinate of a text file: the line and the coordinate are named.
TEST(CliBadInput, NonFiniteCoordinatesInXyzNameLineAndCoordinate) {
  const char* names[] = {"x coordinate", "y coordinate", "z coordinate"};
  for (const char* token : {"nan", "inf", "-inf"})
    for (int c = 0; c < 3; ++c) {
      std::string row[3] = {"0.5", "0.5", "0.5"};
      row[c] = token;
      SCOPED_TRACE(std::string(token) + " in " + names[c]);
      expect_triangulate_error(std::string(kCube) + row[0] + " " + row[1] + " " + row[2] + "\n",
                               "p.xyz", 5, {"p.xyz:9:", names[c], token});
    }
}

TEST(CliBadInput, NonFiniteCoordinatesInNodeNameLineAndCoordinate) {
  expect_triangulate_error("5 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n4 1 1 -inf\n", "p.node",
                           5, {"p.node:6:", "z coordinate", "-inf"});
}

TEST(CliBadInput, NonFiniteCoordinatesInNpyNameThePoint) {
  std::vector<double> xyz = generate_points(Distribution::kUniform, 10, 1);
  for (int c = 0; c < 3; ++c)
    for (double bad : {NAN, INFINITY, -INFINITY}) {
      std::vector<double> p = xyz;
      p[3 * 7 + c] = bad;
      ScratchDir dir;
      write_points(dir.file("p.npy"), p.data(), 10);
      std::string coordinate = std::string("coordinate ") + "xyz"[c];
      expect_cli_error(dir, "triangulate p.npy -o m.ele", 5, {"p.npy", "point 7", coordinate});
    }
}

TEST(CliBadInput, HugeCoordinateIsOutsideTheRange) {
  expect_triangulate_error(std::string(kCube) + "0.5 1e300 0.5\n", "p.xyz", 5,
                           {"point 8", "coordinate y", "outside the supported range"});
}

TEST(CliBadInput, SubnormalCoordinateIsRefusedNamingThePoint) {
  expect_triangulate_error(std::string(kCube) + "0.5 0.5 4.9406564584124654e-324\n", "p.xyz", 5,
                           {"point 8", "coordinate z", "outside the supported range"});
}

TEST(CliBadInput, TinyCoordinatesInsideTheRangeTriangulateAndVerify) {
  std::vector<double> xyz = generate_points(Distribution::kUniform, 2000, 4);
  for (double& v : xyz) v *= 1e-30;
  ScratchDir dir;
  write_points(dir.file("p.xyz"), xyz.data(), xyz.size() / 3);
  expect_triangulates(dir);
}

TEST(CliBadInput, MixedScalesTriangulateAndVerify) {
  std::vector<double> xyz = generate_points(Distribution::kUniform, 1000, 4);
  std::vector<double> far = generate_points(Distribution::kBall, 1000, 5);
  for (double& v : xyz) v *= 1e-8;
  for (double v : far) xyz.push_back(v * 1e8);
  ScratchDir dir;
  write_points(dir.file("p.xyz"), xyz.data(), xyz.size() / 3);
  expect_triangulates(dir);
}

// ---- files: every point reader, and the .ele reader of `dt3 verify` ----

std::string npy_of_cube() {
  ScratchDir dir;
  write_bytes(dir.file("c.xyz"), kCube);
  std::vector<double> xyz = read_points(dir.file("c.xyz"));
  write_points(dir.file("c.npy"), xyz.data(), xyz.size() / 3);
  return test::read_bytes(dir.file("c.npy"));
}

std::string node_of_cube() {
  ScratchDir dir;
  write_bytes(dir.file("c.xyz"), kCube);
  std::vector<double> xyz = read_points(dir.file("c.xyz"));
  write_points(dir.file("c.node"), xyz.data(), xyz.size() / 3);
  return test::read_bytes(dir.file("c.node"));
}

const std::string kGarbage = std::string("\x7f" "ELF\x02\x01\x01\0\0\0\xff\xfe\x80", 13) + "zz\n";

TEST(CliBadFile, MissingInputIsIoErrorForEveryFormat) {
  for (const char* name : {"absent.xyz", "absent.npy", "absent.node"}) {
    ScratchDir dir;
    expect_cli_error(dir, std::string("triangulate ") + name + " -o m.ele", 3,
                     {name, "cannot open", "No such file"});
  }
}

TEST(CliBadFile, EmptyInputIsFormatErrorForEveryFormat) {
  expect_triangulate_error("", "p.npy", 4, {"p.npy", "no points"});
  expect_triangulate_error("", "p.node", 4, {"p.node", "no points"});
}

TEST(CliBadFile, TruncatedXyzNamesTheLine) {
  expect_triangulate_error("0 0 0\n1 0 0\n0 1 0\n0 0", "p.xyz", 4,
                           {"p.xyz:4:", "missing z coordinate"});
}

TEST(CliBadFile, TruncatedNpyNamesTheByte) {
  std::string npy = npy_of_cube();
  expect_triangulate_error(npy.substr(0, npy.size() - 5), "p.npy", 4,
                           {"p.npy: byte " + std::to_string(npy.size() - 5), "truncated"});
}

TEST(CliBadFile, TruncatedNpyHeaderNamesTheByte) {
  expect_triangulate_error(npy_of_cube().substr(0, 40), "p.npy", 4, {"p.npy: byte 40", "header"});
}

TEST(CliBadFile, TruncatedNodeNamesTheLine) {
  std::string node = node_of_cube();
  expect_triangulate_error(node.substr(0, node.find("\n3 ") + 4), "p.node", 4,
                           {"p.node:5:", "missing y coordinate"});
}

TEST(CliBadFile, BinaryGarbageIsFormatErrorForEveryFormat) {
  expect_triangulate_error(kGarbage, "p.xyz", 4, {"p.xyz:1:", "bad x coordinate", "\\x7fELF"});
  expect_triangulate_error(kGarbage, "p.npy", 4, {"p.npy: byte 0", "not an npy file"});
  expect_triangulate_error(kGarbage, "p.node", 4, {"p.node:1:", "bad number of points"});
}

TEST(CliBadFile, WrongExtensionIsFormatError) {
  for (const char* name : {"p.txt", "p", "p.ele", "p.XYZ.gz"}) {
    SCOPED_TRACE(name);
    expect_triangulate_error(kCube, name, 4, {name, "unknown point format", ".xyz, .npy, .node"});
  }
}

TEST(CliBadFile, UppercaseExtensionIsAccepted) {
  ScratchDir dir;
  write_bytes(dir.file("P.XYZ"), kCube);
  EXPECT_EQ(run_cli(dir, "triangulate P.XYZ").status, 0);
}

TEST(CliBadFile, NpyContentUnderXyzNameIsFormatErrorOnLineOne) {
  expect_triangulate_error(npy_of_cube(), "p.xyz", 4, {"p.xyz:1:", "bad x coordinate"});
}

TEST(CliBadFile, NodeHeaderClaimingMorePointsIsFormatError) {
  expect_triangulate_error("9 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n", "p.node", 4,
                           {"p.node:1:", "declares 9 points", "ends after 4"});
}

TEST(CliBadFile, NodeHeaderClaimingFewerPointsIsFormatError) {
  expect_triangulate_error("4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n4 1 1 1\n", "p.node",
                           4, {"p.node:6:", "more points than the 4"});
}

// The cube's .npy with the shape field replaced, the header kept the same length.
std::string npy_with_rows(const std::string& rows) {
  std::string npy = npy_of_cube();
  std::size_t at = npy.find("(8, 3)");
  npy.replace(at, 2, "(" + rows);
  std::size_t pad = npy.find("} ") + 1;
  npy.erase(pad, rows.size() - 1);
  return npy;
}

TEST(CliBadFile, NpyShapeClaimingMoreRowsIsFormatError) {
  std::string npy = npy_of_cube();
  expect_triangulate_error(npy_with_rows("80"), "p.npy", 4,
                           {"p.npy: byte " + std::to_string(npy.size()), "truncated", "(80, 3)"});
}

TEST(CliBadFile, NpyShapeClaimingFewerRowsIsFormatError) {
  std::string npy = npy_of_cube();
  expect_triangulate_error(npy_with_rows("5"), "p.npy", 4,
                           {"p.npy: byte " + std::to_string(npy.size() - 3 * 24),
                            "continues past the shape (5, 3)"});
}

// `dt3 verify` reads POINTS and MESH.ele: each bad .ele is named with its line.
void expect_verify_error(const std::string& ele, int status,
                         std::initializer_list<std::string> needles) {
  ScratchDir dir;
  write_bytes(dir.file("p.xyz"), kCube);
  write_bytes(dir.file("m.ele"), ele);
  expect_cli_error(dir, "verify p.xyz m.ele", status, needles);
}

TEST(CliBadFile, VerifyMissingEleIsIoError) {
  ScratchDir dir;
  write_bytes(dir.file("p.xyz"), kCube);
  expect_cli_error(dir, "verify p.xyz m.ele", 3, {"m.ele", "No such file"});
  expect_cli_error(dir, "verify p.xyz m.txt", 3, {"m.txt.ele", "No such file"});
}

TEST(CliBadFile, VerifyEmptyEleIsFormatError) { expect_verify_error("", 4, {"m.ele", "no tets"}); }

TEST(CliBadFile, VerifyTruncatedEleNamesTheLine) {
  expect_verify_error("2 4 0\n0 0 1 2 3\n1 1 2", 4, {"m.ele:3:", "missing vertex number"});
}

TEST(CliBadFile, VerifyGarbageEleNamesTheLine) {
  expect_verify_error(kGarbage, 4, {"m.ele:1:", "bad number of tets"});
}

TEST(CliBadFile, VerifyNodeContentAsEleIsFormatError) {
  expect_verify_error(node_of_cube(), 4, {"m.ele:1:", "nodes per tet is 3"});
}

TEST(CliBadFile, VerifyEleHeaderClaimingMoreTetsIsFormatError) {
  expect_verify_error("5 4 0\n0 0 1 2 3\n", 4, {"m.ele:1:", "declares 5 tets", "ends after 1"});
}

TEST(CliBadFile, VerifyEleVertexOutOfRangeIsInvalidInput) {
  expect_verify_error("1 4 0\n0 0 1 2 -3\n", 5, {"m.ele:2:", "vertex number -3"});
}

TEST(CliBadFile, VerifyMissingPointsIsIoError) {
  ScratchDir dir;
  write_bytes(dir.file("m.ele"), "1 4 0\n0 0 1 2 3\n");
  expect_cli_error(dir, "verify nope.xyz m.ele", 3, {"nope.xyz", "No such file"});
}

// ---- outputs ----

TEST(CliBadOutput, MissingOutputDirectoryIsIoErrorBeforeTheWork) {
  ScratchDir dir;
  write_bytes(dir.file("p.xyz"), kCube);
  expect_cli_error(dir, "triangulate p.xyz -o no/such/dir/m.ele", 3,
                   {"no/such/dir/m.node", "directory no/such/dir does not exist"});
}

TEST(CliBadOutput, OutputNamedLikeADirectoryIsIoError) {
  ScratchDir dir;
  write_bytes(dir.file("p.xyz"), kCube);
  std::filesystem::create_directory(dir.file("m.ele"));
  expect_cli_error(dir, "triangulate p.xyz -o m.ele", 3, {"m.ele", "it is a directory"});
}

TEST(CliBadOutput, SiblingNamedLikeADirectoryWritesNoneOfTheThree) {
  ScratchDir dir;
  write_bytes(dir.file("p.xyz"), kCube);
  std::filesystem::create_directory(dir.file("m.neigh"));
  expect_cli_error(dir, "triangulate p.xyz -o m.ele", 3, {"m.neigh", "it is a directory"});
}

TEST(CliBadOutput, UnwritableStatsPathWritesNoMesh) {
  ScratchDir dir;
  write_bytes(dir.file("p.xyz"), kCube);
  expect_cli_error(dir, "triangulate p.xyz -o m.ele --stats gone/s.json", 3,
                   {"gone/s.json", "does not exist"});
  std::filesystem::create_directory(dir.file("s.json"));
  expect_cli_error(dir, "triangulate p.xyz -o m.ele --stats s.json", 3, {"s.json", "directory"});
}

TEST(CliBadOutput, ReadOnlyDirectoryIsIoError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only directories";
  ScratchDir dir;
  write_bytes(dir.file("p.xyz"), kCube);
  std::filesystem::create_directory(dir.file("ro"));
  std::filesystem::permissions(dir.file("ro"), std::filesystem::perms::owner_read |
                                                   std::filesystem::perms::owner_exec);
  expect_cli_error(dir, "triangulate p.xyz -o ro/m.ele", 3, {"ro/m.node", "Permission denied"});
  EXPECT_TRUE(std::filesystem::is_empty(dir.file("ro")));
}

TEST(CliBadOutput, FailedRunLeavesThePreviousOutputsUntouched) {
  ScratchDir dir;
  for (const char* ext : {".node", ".ele", ".neigh"})
    write_bytes(dir.file(std::string("m") + ext), std::string("old") + ext);
  write_bytes(dir.file("p.xyz"), std::string(kCube) + "nan 0 0\n");
  expect_cli_error(dir, "triangulate p.xyz -o m.ele", 5, {"p.xyz:9:"});
  for (const char* ext : {".node", ".ele", ".neigh"})
    EXPECT_EQ(test::read_bytes(dir.file(std::string("m") + ext)), std::string("old") + ext);
}

// ---- options ----

TEST(CliBadOption, ThreadCountZeroMeansAllCores) {
  ScratchDir dir;
  write_bytes(dir.file("p.xyz"), kCube);
  expect_triangulates(dir, "--threads 0");
}

TEST(CliBadOption, NegativeThreadCountIsUsageError) {
  ScratchDir dir;
  write_bytes(dir.file("p.xyz"), kCube);
  expect_cli_error(dir, "triangulate p.xyz -o m.ele --threads -1", 2, {"--threads", "0..1024"});
}

TEST(CliBadOption, ThreadCountAbove1024IsUsageError) {
  ScratchDir dir;
  write_bytes(dir.file("p.xyz"), kCube);
  expect_cli_error(dir, "triangulate p.xyz -o m.ele --threads 1025", 2, {"--threads", "0..1024"});
  expect_cli_error(dir, "triangulate p.xyz -o m.ele -t 99999999999", 2, {"threads"});
}

TEST(CliBadOption, NonNumericThreadCountIsUsageError) {
  ScratchDir dir;
  write_bytes(dir.file("p.xyz"), kCube);
  expect_cli_error(dir, "triangulate p.xyz -o m.ele --threads many", 2, {"threads", "many"});
}

// ---- memory ----

TEST(CliMemory, LimitBelowTheEstimateIsResourcesError) {
  ScratchDir dir;
  write_bytes(dir.file("p.xyz"), kCube);
  expect_cli_error(dir, "triangulate p.xyz -o m.ele", 7,
                   {"triangulating 8 points needs about", "GiB available (DT3_MEMORY_LIMIT)"},
                   "DT3_MEMORY_LIMIT=1M");
}

TEST(CliMemory, MalformedLimitIsUsageError) {
  ScratchDir dir;
  write_bytes(dir.file("p.xyz"), kCube);
  expect_cli_error(dir, "triangulate p.xyz -o m.ele", 2, {"DT3_MEMORY_LIMIT='12Q'"},
                   "DT3_MEMORY_LIMIT=12Q");
}

// AddressSanitizer reserves terabytes of address space for its shadow at start-up, so under
// `ulimit -v` a sanitized dt3 aborts before main(): the address-space tests cannot apply to
// the scripts/asan.sh build (the test and the CLI are built with the same flags).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

std::string write_uniform_npy(const ScratchDir& dir, std::size_t n) {
  std::vector<double> xyz = generate_points(Distribution::kUniform, n, 11);
  write_points(dir.file("u.npy"), xyz.data(), n);
  return "u.npy";
}

TEST(CliMemory, AddressSpaceLimitIsCheckedUpFront) {
  if (kAddressSanitizer) GTEST_SKIP() << "ulimit -v cannot apply under AddressSanitizer";
  ScratchDir dir;
  std::string pts = write_uniform_npy(dir, 200000);
  // 100 MB of address space: dt3 starts (about 15 MB) but 200K points need about 0.3 GiB.
  expect_cli_error(dir, "triangulate " + pts + " -o m.ele", 7,
                   {"triangulating 200000 points needs about", "address-space limit"},
                   "ulimit -v 100000;");
}

TEST(CliMemory, AllocationFailurePastTheCheckIsResourcesErrorNotACrash) {
  if (kAddressSanitizer) GTEST_SKIP() << "ulimit -v cannot apply under AddressSanitizer";
  ScratchDir dir;
  std::string pts = write_uniform_npy(dir, 200000);
  // DT3_MEMORY_LIMIT lifts the up-front check, so an allocation really fails (one thread:
  // the failure then never falls inside a parallel region). 200K points: since the output
  // reuses the mesh buffer, 100K points fit in 80 MB of address space.
  expect_cli_error(dir, "triangulate " + pts + " -o m.ele -t 1", 7,
                   {"out of memory triangulating 200000 points"},
                   "ulimit -v 80000; DT3_MEMORY_LIMIT=1T");
}

}  // namespace
}  // namespace dt3
