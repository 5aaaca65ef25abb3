// delaunay.cpp - dt3.Delaunay: input conversion, the triangulation under a released GIL, and
// the attributes built from it.
#include "delaunay.hpp"

#include <cstdint>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "arrays.hpp"
#include "dt3/error.hpp"
#include "dt3/triangulate.hpp"

namespace dt3::python {

namespace {

std::string shape_text(const py::array& a) {
  std::ostringstream o;
  o << "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) o << (k ? ", " : "") << a.shape(k);
  o << (a.ndim() == 1 ? ",)" : ")");
  return o.str();
}

// Runs a NumPy call on the caller's input. NumPy's ValueError or TypeError (text, ragged rows,
// objects that are not numbers) becomes dt3::Error(kInvalidInput) naming the argument.
template <class F>
py::object numpy_call(const char* what, F&& f) {
  try {
    return f(py::module_::import("numpy"));
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_ValueError) && !e.matches(PyExc_TypeError)) throw;
    throw Error(ErrorCode::kInvalidInput, std::string(what) + " cannot be read as float64: " +
                                              std::string(py::str(e.value())));
  }
}

void check_shape(const py::array& a, const char* what, bool any_leading_shape) {
  const bool ok = any_leading_shape ? a.ndim() >= 1 && a.shape(a.ndim() - 1) == 3
                                    : a.ndim() == 2 && a.shape(1) == 3;
  if (!ok)
    throw Error(ErrorCode::kInvalidInput, std::string(what) + " must have shape " +
                                              (any_leading_shape ? "(..., 3)" : "(n, 3)") +
                                              ", got " + shape_text(a));
}

// The object's own coordinates, in a capsule-owned buffer: the tets, transform and
// find_simplex are only right for the coordinates triangulated, so nobody else may hold them
// writeable (a caller's array, or an array whose WRITEABLE flag could be turned back on). One
// copy, converting on the way: an array of any dtype or layout goes straight into the buffer.
py::array private_points(const py::object& obj) {
  py::array a = numpy_call("points", [&](py::module_ np) { return np.attr("asarray")(obj); });
  check_shape(a, "points", false);
  const py::ssize_t n = a.shape(0);
  py::array out = owned_array<double>(std::vector<double>(3 * std::size_t(n)), {n, 3},
                                      Access::kWriteable);
  numpy_call("points", [&](py::module_ np) {
    return np.attr("copyto")(out, a, py::arg("casting") = "unsafe");
  });
  return read_only(out);
}

// Query points as NumPy gives them (no copy when already C-contiguous float64), shape (..., 3).
py::array_t<double> as_queries(const py::object& obj) {
  py::array_t<double> a = numpy_call("xi", [&](py::module_ np) {
    return np.attr("ascontiguousarray")(obj, "float64");
  });
  check_shape(a, "xi", true);
  return a;
}

}  // namespace

Delaunay::Delaunay(const py::object& points, int threads, bool check, const std::string& kernel) {
  if (kernel != "cavity" && kernel != "flip")
    throw Error(ErrorCode::kUsage, "kernel must be 'cavity' or 'flip', got '" + kernel + "'");
  const py::array pts = private_points(points);
  const auto* xyz = static_cast<const double*>(pts.data());
  const auto n = static_cast<std::size_t>(pts.shape(0));
  if (n > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw Error(ErrorCode::kResources, std::to_string(n) + " points: scipy's intc indices hold "
                                           "at most 2147483647");
  Triangulation tri;
  std::vector<std::int32_t> v2s, rows;
  {
    py::gil_scoped_release nogil;
    Options options;
    options.threads = threads;
    options.check = check;
    options.kernel = kernel == "flip" ? Kernel::kFlip : Kernel::kCavity;
    tri = triangulate(xyz, n, options);
    MeshView view{xyz, n, tri.tets.data(), tri.neighbors.data(), tri.size()};
    v2s = python::vertex_to_simplex(view);  // the free function, not the accessor
    rows = duplicate_rows(tri.vertex_map, v2s);
  }
  const auto m = static_cast<py::ssize_t>(tri.size());
  const auto sn = static_cast<py::ssize_t>(n);
  stats_json_ = tri.stats.json();
  points_ = pts;
  const py::ssize_t nrows = static_cast<py::ssize_t>(rows.size() / 3);
  simplices_ = owned_array<std::int32_t>(std::move(tri.tets), {m, 4});
  neighbors_ = owned_array<std::int32_t>(std::move(tri.neighbors), {m, 4});
  vertex_map_ = owned_array<std::int32_t>(std::move(tri.vertex_map), {sn});
  vertex_to_simplex_ = owned_array<std::int32_t>(std::move(v2s), {sn});
  coplanar_ = owned_array<std::int32_t>(std::move(rows), {nrows, 3});
  mesh_ = MeshView{xyz, n, static_cast<const std::uint32_t*>(simplices_.data()),
                   static_cast<const std::int32_t*>(neighbors_.data()), std::size_t(m)};
}

py::dict Delaunay::stats() const {
  return py::module_::import("json").attr("loads")(stats_json_);
}

// Lazy attributes: computed with the GIL released; if another thread filled the slot meanwhile,
// its array stays (every caller sees one object) and this result is dropped.
py::array Delaunay::transform() {
  if (transform_) return transform_.cast<py::array>();
  std::vector<double> t;
  {
    py::gil_scoped_release nogil;
    t = barycentric_transforms(mesh_);
  }
  py::array a = owned_array<double>(std::move(t), {py::ssize_t(mesh_.ntets), 4, 3});
  if (!transform_) transform_ = a;
  return transform_.cast<py::array>();
}

py::array Delaunay::convex_hull() {
  if (convex_hull_) return convex_hull_.cast<py::array>();
  std::vector<std::int32_t> h;
  {
    py::gil_scoped_release nogil;
    h = hull_triangles(mesh_);
  }
  const auto rows = static_cast<py::ssize_t>(h.size() / 3);
  py::array a = owned_array<std::int32_t>(std::move(h), {rows, 3});
  if (!convex_hull_) convex_hull_ = a;
  return convex_hull_.cast<py::array>();
}

py::tuple Delaunay::vertex_neighbor_vertices() {
  if (vertex_neighbor_vertices_) return vertex_neighbor_vertices_.cast<py::tuple>();
  Adjacency adj;
  {
    py::gil_scoped_release nogil;
    adj = vertex_adjacency(mesh_);
  }
  const auto nnz = static_cast<py::ssize_t>(adj.indices.size());
  const auto rows = static_cast<py::ssize_t>(adj.indptr.size());
  py::array indptr = owned_array<std::int32_t>(std::move(adj.indptr), {rows});
  py::array indices = owned_array<std::int32_t>(std::move(adj.indices), {nnz});
  if (!vertex_neighbor_vertices_) vertex_neighbor_vertices_ = py::make_tuple(indptr, indices);
  return vertex_neighbor_vertices_.cast<py::tuple>();
}

py::array Delaunay::find_simplex(const py::object& xi, bool bruteforce) const {
  py::array_t<double> q = as_queries(xi);
  std::vector<py::ssize_t> shape(q.shape(), q.shape() + q.ndim() - 1);
  const auto count = static_cast<std::size_t>(q.size() / 3);
  std::vector<std::int32_t> found;
  {
    py::gil_scoped_release nogil;
    found = find_simplices(mesh_, q.data(), count, bruteforce);
  }
  return owned_array<std::int32_t>(std::move(found), std::move(shape), Access::kWriteable);
}

}  // namespace dt3::python
