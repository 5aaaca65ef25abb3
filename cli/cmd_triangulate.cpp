// cmd_triangulate.cpp - `dt3 triangulate POINTS [-o MESH.ele] [--threads N] [--stats FILE|-]`.
#include <bit>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"
#include "dt3/error.hpp"
#include "dt3/io.hpp"
#include "dt3/triangulate.hpp"

namespace dt3::cli {

namespace {

struct TriangulateArgs {
  std::string points, mesh, stats;
  int threads = 0;
  std::string kernel = "cavity";
  bool check = false;
};

void write_stats(const std::string& path, const Stats& st) {
  if (path == "-")
    std::printf("%s\n", st.json().c_str());
  else
    write_text(path, st.json() + "\n");
}

// Fails before the (long) triangulation when an output could never be written: its directory
// is missing, or the name is taken by a directory. The writers check again at the end.
void check_output(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec))
    throw Error(ErrorCode::kIo,
                path + ": cannot write: directory " + dir.string() + " does not exist");
  if (fs::is_directory(path, ec))
    throw Error(ErrorCode::kIo, path + ": cannot write: it is a directory");
}

// A fingerprint of the points, to tell whether a second read of the file gave the same ones.
std::uint64_t fingerprint(const std::vector<double>& xyz) {
  std::uint64_t h = 0xcbf29ce484222325ull ^ xyz.size();
  for (double x : xyz) h = (h ^ std::bit_cast<std::uint64_t>(x)) * 0x100000001b3ull;
  return h;
}

// The points again, after input_done freed them: the file read a second time, refused if it
// changed in between (the mesh was made from the first read).
std::vector<double> read_again(const std::string& path, std::uint64_t print) {
  std::vector<double> xyz = read_points(path);
  if (fingerprint(xyz) != print)
    throw Error(ErrorCode::kIo, path + ": changed while it was being triangulated; nothing written");
  return xyz;
}

int run(const TriangulateArgs& a) {
  if (a.threads < 0 || a.threads > 1024)
    throw Error(ErrorCode::kUsage, "--threads must be in 0..1024 (0 = all cores)");
  const std::string stem = a.mesh.empty() ? "" : tetgen_stem(a.mesh);
  if (!stem.empty())
    for (const char* ext : {".node", ".ele", ".neigh"}) check_output(stem + ext);
  if (!a.stats.empty() && a.stats != "-") check_output(a.stats);
  std::vector<double> xyz = read_points(a.points);
  Options opt;
  opt.threads = a.threads;
  opt.check = a.check;
  opt.kernel = a.kernel == "cavity" ? Kernel::kCavity : Kernel::kFlip;
  // The points are not needed while the library works on its own sorted copy: they go when
  // it says it is done with them, and come back from the file if they are to be written
  // (not from a pipe or the like, which cannot be read twice).
  const std::size_t n = xyz.size() / 3;
  std::error_code ec;
  const bool again = std::filesystem::is_regular_file(a.points, ec);
  const bool freed = stem.empty() || again;
  const std::uint64_t print = !stem.empty() && freed ? fingerprint(xyz) : 0;
  if (freed) opt.input_done = [&xyz] { std::vector<double>().swap(xyz); };
  Triangulation tri = triangulate(xyz.data(), n, opt);
  const Stats& st = tri.stats;
  if (!stem.empty()) {
    if (xyz.empty()) xyz = read_again(a.points, print);
    write_tetgen_mesh(stem, xyz.data(), n, tri.tets.data(), tri.neighbors.data(), tri.size());
  }
  if (!a.stats.empty()) write_stats(a.stats, st);
  std::FILE* out = a.stats == "-" ? stderr : stdout;
  std::fprintf(out,
               "triangulate: %zu points (%zu duplicates), %zu tets, %d threads, %.3f s; "
               "non-Delaunay after flipping: %zu points (%.4f%%), %zu facets; %zu stars rebuilt\n",
               st.points, st.duplicates, st.tets, st.threads, st.seconds_total,
               st.nondelaunay_points_after_flip,
               st.points ? 100.0 * double(st.nondelaunay_points_after_flip) / double(st.points) : 0.0,
               st.nondelaunay_facets_after_flip, st.stars_rebuilt);
  return 0;
}

}  // namespace

Runner add_triangulate(CLI::App& app) {
  auto args = std::make_shared<TriangulateArgs>();
  CLI::App* sub = app.add_subcommand("triangulate", "Exact 3D Delaunay triangulation of a point file");
  sub->add_option("POINTS", args->points, "input points (.xyz, .npy or .node)")->required();
  sub->add_option("-o,--output", args->mesh,
                  "write MESH.node/.ele/.neigh (TetGen, 0-based); nothing is written without it");
  sub->add_option("-t,--threads", args->threads, "threads (0 = all cores)");
  sub->add_option("--stats", args->stats, "write statistics as JSON to FILE, or - for stdout");
  sub->add_option("--kernel", args->kernel,
                  "cavity (default): Bowyer-Watson insertion in parallel ranges; flip: the "
                  "paper's rounds of 1-4 splits and flips, then star-splaying repair")
      ->check(CLI::IsMember({"flip", "cavity"}));
  sub->add_flag("--check", args->check, "check the mesh invariants after every phase (slow)");
  return [args] { return run(*args); };
}

}  // namespace dt3::cli
