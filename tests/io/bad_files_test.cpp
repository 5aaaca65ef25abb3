// bad_files_test.cpp - every reader (.xyz .npy .node .ele .neigh) on a missing, empty,
// truncated, binary-garbage or misnamed file, and headers that lie about their count: each
// gets its ErrorCode and a one-line message naming the file and where (line or byte). Then
// the mesh writer on unwritable targets, and writes abandoned by an interruption.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "dt3/io.hpp"
#include "io/atomic_file.hpp"
#include "io/io_test_util.hpp"
#include "support/expect_error.hpp"

namespace dt3 {
namespace {

using test::ScratchDir;
using test::write_bytes;

using Reader = std::function<void(const std::string&)>;

struct Format {
  const char* ext;
  Reader read;
  std::string valid;      // a small valid file
  std::string truncated;  // the valid file cut short
  std::string truncated_at;  // where the message must say it broke (":3:", "byte 204")
  const char* empty_words;   // what an empty file is called
};

const std::vector<double> kPts = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};

std::string npy_bytes() {
  ScratchDir dir;
  write_points(dir.file("p.npy"), kPts.data(), 4);
  return test::read_bytes(dir.file("p.npy"));
}

std::vector<Format> formats() {
  auto points = [](const std::string& p) { read_points(p); };
  std::string npy = npy_bytes();  // 128 bytes of header, 96 of data
  return {
      {"xyz", points, "0 0 0\n1 0 0\n0 1 0\n0 0 1\n", "0 0 0\n1 0 0\n0 1", ":3:", "no points"},
      {"npy", points, npy, npy.substr(0, npy.size() - 20),
       "byte " + std::to_string(npy.size() - 20), "no points"},
      {"node", points, "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n",
       "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0", ":5:", "no points"},
      {"ele", [](const std::string& p) { read_ele(p); }, "2 4 0\n0 0 1 2 3\n1 1 2 3 4\n",
       "2 4 0\n0 0 1 2 3\n1 1 2", ":3:", "no tets"},
      {"neigh", [](const std::string& p) { read_neigh(p); }, "2 4\n0 -1 -1 -1 1\n1 0 -1 -1 -1\n",
       "2 4\n0 -1 -1 -1 1\n1 0 -1", ":3:", "no tets"},
  };
}

// Expects code and a one-line message holding every needle.
void expect_refused(const Reader& read, const std::string& path, ErrorCode code,
                    std::initializer_list<std::string> needles) {
  SCOPED_TRACE(path);
  test::expect_refused([&] { read(path); }, code, needles);
}

class BadFile : public testing::TestWithParam<int> {
 protected:
  Format f = formats()[static_cast<std::size_t>(GetParam())];
  ScratchDir dir;
  std::string file(const std::string& stem) const { return dir.file(stem + "." + f.ext); }
};

TEST_P(BadFile, ValidFileReads) {
  write_bytes(file("ok"), f.valid);
  EXPECT_NO_THROW(f.read(file("ok")));
}

TEST_P(BadFile, MissingFileIsIoErrorNamingIt) {
  expect_refused(f.read, file("missing"), ErrorCode::kIo, {file("missing"), "No such file"});
}

TEST_P(BadFile, EmptyFileIsFormatError) {
  write_bytes(file("empty"), "");
  expect_refused(f.read, file("empty"), ErrorCode::kFormat, {file("empty"), f.empty_words});
}

TEST_P(BadFile, TruncatedFileNamesWhereItBreaks) {
  write_bytes(file("cut"), f.truncated);
  expect_refused(f.read, file("cut"), ErrorCode::kFormat, {file("cut"), f.truncated_at});
}

TEST_P(BadFile, BinaryGarbageIsFormatErrorAtTheStart) {
  std::string junk("\x7f" "ELF\x02\x01\x01\0\0\0\0\0\0\0\0\0", 16);
  for (int i = 0; i < 512; ++i) junk += static_cast<char>((i * 151 + 7) & 0xff);
  write_bytes(file("junk"), junk);
  const bool binary = std::string(f.ext) == "npy";
  expect_refused(f.read, file("junk"), ErrorCode::kFormat,
                 {file("junk"), binary ? "byte 0" : std::string(".") + f.ext + ":1:"});
}

TEST_P(BadFile, DirectoryInsteadOfFileIsIoError) {
  std::filesystem::create_directory(file("dir"));
  expect_refused(f.read, file("dir"), ErrorCode::kIo, {file("dir"), "Is a directory"});
}

INSTANTIATE_TEST_SUITE_P(Readers, BadFile, testing::Range(0, 5),
                         [](const testing::TestParamInfo<int>& info) {
                           return std::string(formats()[static_cast<std::size_t>(info.param)].ext);
                         });

TEST(BadFileName, WrongExtensionIsFormatErrorListingTheKnownOnes) {
  ScratchDir dir;
  for (const char* name : {"p.txt", "p.csv", "p", "p.xyz.bak", "p.ele"}) {
    write_bytes(dir.file(name), "0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
    expect_refused([](const std::string& p) { read_points(p); }, dir.file(name),
                   ErrorCode::kFormat,
                   {dir.file(name), "unknown point format", ".xyz, .npy, .node"});
  }
}

TEST(BadFileName, NodeFileReadAsEleIsFormatErrorOnTheHeaderLine) {
  ScratchDir dir;
  write_bytes(dir.file("m.ele"), "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n");
  expect_refused([](const std::string& p) { read_ele(p); }, dir.file("m.ele"), ErrorCode::kFormat,
                 {"m.ele:1:", "nodes per tet is 3"});
}

TEST(BadFileName, EleFileReadAsNodeIsFormatErrorOnTheHeaderLine) {
  ScratchDir dir;
  write_bytes(dir.file("m.node"), "2 4 0\n0 0 1 2 3\n1 1 2 3 4\n");
  expect_refused([](const std::string& p) { read_points(p); }, dir.file("m.node"),
                 ErrorCode::kFormat, {"m.node:1:", "dimension is 4"});
}

TEST(BadFileName, NpyFileNamedXyzIsFormatErrorOnLineOne) {
  ScratchDir dir;
  write_bytes(dir.file("p.xyz"), npy_bytes());
  expect_refused([](const std::string& p) { read_points(p); }, dir.file("p.xyz"),
                 ErrorCode::kFormat, {"p.xyz:1:"});
}

TEST(LyingHeader, NodeClaimingMorePointsNamesTheHeaderLine) {
  ScratchDir dir;
  write_bytes(dir.file("p.node"), "# points\n6 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n");
  expect_refused([](const std::string& p) { read_points(p); }, dir.file("p.node"),
                 ErrorCode::kFormat, {"p.node:2:", "declares 6 points", "ends after 4"});
}

TEST(LyingHeader, NodeClaimingFewerPointsNamesTheFirstExtraLine) {
  ScratchDir dir;
  write_bytes(dir.file("p.node"), "3 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n");
  expect_refused([](const std::string& p) { read_points(p); }, dir.file("p.node"),
                 ErrorCode::kFormat, {"p.node:5:", "more points than the 3"});
}

TEST(LyingHeader, NodeClaimingAHugeCountDoesNotAllocateIt) {
  ScratchDir dir;
  write_bytes(dir.file("p.node"), "9000000000000000 3 0 0\n0 0 0 0\n1 1 0 0\n");
  expect_refused([](const std::string& p) { read_points(p); }, dir.file("p.node"),
                 ErrorCode::kFormat, {"p.node:1:", "ends after 2"});
}

// A valid .npy whose shape field says `rows` while the data holds 4 rows.
std::string npy_claiming(std::size_t rows) {
  std::string bytes = npy_bytes();
  const std::string real = "(4, 3)";
  std::string fake = "(" + std::to_string(rows) + ", 3)";
  std::size_t at = bytes.find(real);
  // Keep the header length: the padding after the dict absorbs the difference.
  bytes.replace(at, real.size(), fake);
  std::size_t pad = bytes.find("} ") + 1;
  if (fake.size() > real.size())
    bytes.erase(pad, fake.size() - real.size());
  else
    bytes.insert(pad, real.size() - fake.size(), ' ');
  return bytes;
}

TEST(LyingHeader, NpyClaimingMoreRowsNamesTheByteWhereDataEnds) {
  ScratchDir dir;
  write_bytes(dir.file("p.npy"), npy_claiming(10));
  expect_refused([](const std::string& p) { read_points(p); }, dir.file("p.npy"),
                 ErrorCode::kFormat, {"p.npy: byte 224", "truncated", "(10, 3)", "holds 4"});
}

TEST(LyingHeader, NpyClaimingFewerRowsNamesTheByteWhereExtraDataStarts) {
  ScratchDir dir;
  write_bytes(dir.file("p.npy"), npy_claiming(2));
  expect_refused([](const std::string& p) { read_points(p); }, dir.file("p.npy"),
                 ErrorCode::kFormat, {"p.npy: byte 176", "continues past the shape (2, 3)"});
}

TEST(LyingHeader, NpyClaimingAHugeShapeDoesNotAllocateIt) {
  ScratchDir dir;
  write_bytes(dir.file("p.npy"), npy_claiming(std::size_t{1} << 50));
  expect_refused([](const std::string& p) { read_points(p); }, dir.file("p.npy"),
                 ErrorCode::kFormat, {"p.npy: byte", "truncated", "holds 4"});
}

TEST(LyingHeader, EleClaimingMoreTetsNamesTheHeaderLine) {
  ScratchDir dir;
  write_bytes(dir.file("m.ele"), "3 4 0\n0 0 1 2 3\n1 1 2 3 4\n");
  expect_refused([](const std::string& p) { read_ele(p); }, dir.file("m.ele"), ErrorCode::kFormat,
                 {"m.ele:1:", "declares 3 tets", "ends after 2"});
}

TEST(LyingHeader, NeighClaimingFewerTetsNamesTheExtraLine) {
  ScratchDir dir;
  write_bytes(dir.file("m.neigh"), "1 4\n0 -1 -1 -1 1\n1 0 -1 -1 -1\n");
  expect_refused([](const std::string& p) { read_neigh(p); }, dir.file("m.neigh"),
                 ErrorCode::kFormat, {"m.neigh:3:", "more tets than the 1"});
}

// ---- the three mesh files written as one, and interrupted writes ----

const std::vector<std::uint32_t> kTet = {0, 1, 2, 3};
const std::vector<std::int32_t> kHull = {-1, -1, -1, -1};

TEST(MeshWrite, WritesAllThreeFiles) {
  ScratchDir dir;
  write_tetgen_mesh(dir.file("m"), kPts.data(), 4, kTet.data(), kHull.data(), 1);
  EXPECT_EQ(read_points(dir.file("m.node")), kPts);
  EXPECT_EQ(read_ele(dir.file("m.ele")).tets, kTet);
  EXPECT_EQ(read_neigh(dir.file("m.neigh")), (std::vector<std::int64_t>{-1, -1, -1, -1}));
  EXPECT_EQ(dir.entries().size(), 3u);
}

TEST(MeshWrite, OneTargetADirectoryChangesNoneOfTheThree) {
  ScratchDir dir;
  write_bytes(dir.file("m.node"), "old node\n");
  std::filesystem::create_directory(dir.file("m.neigh"));
  expect_refused(
      [&](const std::string& stem) {
        write_tetgen_mesh(stem, kPts.data(), 4, kTet.data(), kHull.data(), 1);
      },
      dir.file("m"), ErrorCode::kIo, {dir.file("m.neigh"), "Is a directory"});
  EXPECT_EQ(test::read_bytes(dir.file("m.node")), "old node\n");
  std::vector<std::string> e = dir.entries();
  std::sort(e.begin(), e.end());
  EXPECT_EQ(e, (std::vector<std::string>{"m.neigh", "m.node"}));
}

TEST(MeshWrite, MissingDirectoryIsIoErrorLeavingNothing) {
  expect_refused(
      [&](const std::string& stem) {
        write_tetgen_mesh(stem, kPts.data(), 4, kTet.data(), kHull.data(), 1);
      },
      "/nonexistent/dt3/m", ErrorCode::kIo, {"/nonexistent/dt3/m.node", "No such file"});
}

// In a child process, since abandoning is for good: the temporary of a write in progress
// goes, its commit and any new write fail with kIo, and the old file stays.
TEST(MeshWrite, AbandonRemovesTemporariesAndRefusesFurtherWrites) {
  ScratchDir dir;
  write_bytes(dir.file("a.txt"), "old\n");
  pid_t pid = ::fork();
  if (pid == 0) {
    int failures = 0;
    {
      io::AtomicFile f(dir.file("a.txt"));
      f.put("new contents");
      failures += !std::filesystem::exists(f.temp_path());
      abandon_writes_in_progress();
      failures += std::filesystem::exists(f.temp_path());
      try {
        f.commit();
        ++failures;
      } catch (const Error& e) {
        failures += e.code() != ErrorCode::kIo;
      }
    }
    try {
      write_text(dir.file("b.txt"), "x");
      ++failures;
    } catch (const Error& e) {
      failures += e.code() != ErrorCode::kIo;
    }
    ::_exit(failures);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "checks failed in the child";
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.txt"});
  EXPECT_EQ(test::read_bytes(dir.file("a.txt")), "old\n");
}

}  // namespace
}  // namespace dt3
