// dt3/io.hpp - point and mesh files: .xyz, .npy, TetGen .node/.ele/.neigh.
//
// Every reader throws dt3::Error naming the file and the line (text) or byte offset (binary)
// of the first problem: kIo (cannot open/read), kFormat (unknown format, malformed, truncated,
// header that lies about its count), kInvalidInput (NaN/Inf coordinate, vertex index out of
// range). Every writer writes to "<path>.tmp.<pid>" and renames it over <path> only when the
// file is complete, so a failure never leaves a partial file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dt3 {

enum class PointFormat { kAuto, kXyz, kNpy, kNode };

// From the extension (.xyz, .npy, .node, case-insensitive); throws kFormat for anything else,
// naming the known extensions.
PointFormat point_format_from_path(const std::string& path);

// Returns 3n doubles, x0 y0 z0 x1 ... in file order.
//  .xyz:  one point a line "x y z"; extra columns ignored; blank lines and '#' comments skipped.
//  .npy:  float64 (little or big endian) or float32, C or Fortran order, shape (N, 3).
//  .node: TetGen; header "<n> 3 <#attr> <#markers>", then "<i> x y z [attr...] [marker]";
//         first index 0 or 1, consecutive.
// An empty file (or one holding only comments) is kFormat "no points"; a valid header that
// declares 0 points gives an empty vector (the triangulator refuses it later).
std::vector<double> read_points(const std::string& path, PointFormat format = PointFormat::kAuto);

// Shortest round-trip decimal text for .xyz/.node (reads back bit-exact); .npy is '<f8',
// C order, shape (n, 3), numpy's 64-byte-aligned v1.0 header; .node numbers from 0.
void write_points(const std::string& path, const double* xyz, std::size_t n,
                  PointFormat format = PointFormat::kAuto);

// .node, also reporting the index base the file uses (0 or 1; 0 for a file with no points),
// so outputs can follow the input's numbering as TetGen does.
std::vector<double> read_node(const std::string& path, int* first_index = nullptr);

// A tetrahedral mesh as read from / written to TetGen files, 0-based in memory.
struct TetFile {
  std::vector<std::uint32_t> tets;   // 4 vertex ids per tet
  int first_index = 0;               // index base the file declared (0 or 1)
};

// .ele: "<#tets> 4 <#attr>" then "<i> n1 n2 n3 n4 [attr]". Vertex ids are converted to
// 0-based using the base of the first tet's own index; ids are not checked against the point
// count here, but an id below the base or beyond 2^32 - 2 is kInvalidInput.
TetFile read_ele(const std::string& path);

// Writes .ele with the given index base (0 or 1) applied to tet and vertex numbers. The TetGen
// writers throw kUsage for any other base.
void write_ele(const std::string& path, const std::uint32_t* tets, std::size_t m,
               int first_index = 0);

// .neigh: "<#tets> 4" then "<i> t1 t2 t3 t4"; t_k opposite corner k, -1 for none.
// neighbors holds 4 entries per tet, 0-based, -1 for the hull (any negative entry is written
// as -1). read_neigh returns the same layout; a neighbour number below the base other than -1,
// or beyond the file's last tet, is kInvalidInput.
void write_neigh(const std::string& path, const std::int64_t* neighbors, std::size_t m,
                 int first_index = 0);
std::vector<std::int64_t> read_neigh(const std::string& path);

// .node with the given index base.
void write_node(const std::string& path, const double* xyz, std::size_t n, int first_index = 0);

// The three files of a triangulation, stem.node / stem.ele / stem.neigh, written together: all
// three are complete before any is renamed into place, none is renamed unless all can be,
// and a rename that still fails removes the ones already renamed, so a failure never leaves
// a mix of old and new files. neighbors: 4 per tet, as in Triangulation (-1 on the hull).
void write_tetgen_mesh(const std::string& stem, const double* xyz, std::size_t n,
                       const std::uint32_t* tets, const std::int32_t* neighbors, std::size_t m,
                       int first_index = 0);

// Given "foo.ele" or "foo" returns "foo" (the stem TetGen's sibling files share). Only the
// TetGen extensions .node .ele .neigh .face .edge are stripped: "foo.1.ele" gives "foo.1".
std::string tetgen_stem(const std::string& path);

// Writes `text` to path atomically (temporary name, then rename), like every writer above.
void write_text(const std::string& path, const std::string& text);

// For a process being interrupted (SIGINT, SIGTERM): removes the temporary file of every write
// in progress and makes every later write or rename in this process fail with kIo, so the
// outputs stay as they were before the run. Takes a lock (waiting for a rename in progress to
// finish), so call it from a thread, not from inside a signal handler; the dt3 command runs
// it on a thread that waits for those signals, then dies of the signal.
void abandon_writes_in_progress();

}  // namespace dt3
