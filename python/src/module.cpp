// module.cpp - the `dt3` Python module: dt3.Delaunay, dt3.ErrorCode and the exception classes.
//
// Exceptions: every dt3::Error becomes a dt3.Error carrying .code (a dt3.ErrorCode), raised as
// the subclass that also derives from the builtin Python code expects for it: dt3.InputError
// (a ValueError) for bad options, invalid or degenerate input; dt3.ResourceError (a
// MemoryError) for sizes beyond the index types; dt3.InternalError (a RuntimeError) otherwise.
#include <pybind11/pybind11.h>

#include "delaunay.hpp"
#include "dt3/error.hpp"

namespace py = pybind11;

namespace dt3::python {

namespace {

// Created once per process and referenced by the module from then on; plain handles, because a
// static py::object would be released after the interpreter is gone.
struct ExceptionClasses {
  py::handle base, input, resource, internal;
};
ExceptionClasses g_classes;

py::handle new_exception(py::module_& m, const char* name, py::tuple bases, const char* doc) {
  std::string qualified = std::string("dt3.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (!cls) throw py::error_already_set();
  m.add_object(name, py::handle(cls));  // takes a new reference; ours stays for the translator
  return cls;
}

py::handle class_for(ErrorCode code) {
  switch (code) {
    case ErrorCode::kUsage:
    case ErrorCode::kInvalidInput:
    case ErrorCode::kDegenerate: return g_classes.input;
    case ErrorCode::kResources: return g_classes.resource;
    default: return g_classes.internal;
  }
}

void raise(const Error& e) {
  py::handle cls = class_for(e.code());
  py::object exc = cls(e.what());
  exc.attr("code") = py::cast(e.code());
  PyErr_SetObject(cls.ptr(), exc.ptr());
}

void bind_errors(py::module_& m) {
  py::enum_<ErrorCode>(m, "ErrorCode", "What went wrong; int(code) is the dt3 CLI's exit status.")
      .value("USAGE", ErrorCode::kUsage)
      .value("IO", ErrorCode::kIo)
      .value("FORMAT", ErrorCode::kFormat)
      .value("INVALID_INPUT", ErrorCode::kInvalidInput)
      .value("DEGENERATE", ErrorCode::kDegenerate)
      .value("RESOURCES", ErrorCode::kResources)
      .value("VERIFY_FAILED", ErrorCode::kVerifyFailed)
      .value("INTERNAL", ErrorCode::kInternal);
  py::handle exception(PyExc_Exception), value(PyExc_ValueError), memory(PyExc_MemoryError),
      runtime(PyExc_RuntimeError);
  g_classes.base = new_exception(m, "Error", py::make_tuple(exception),
                                 "Any dt3 failure; .code is a dt3.ErrorCode.");
  g_classes.input = new_exception(m, "InputError", py::make_tuple(g_classes.base, value),
                                  "Bad options, invalid or degenerate input.");
  g_classes.resource = new_exception(m, "ResourceError", py::make_tuple(g_classes.base, memory),
                                     "A size beyond dt3's or scipy's index types.");
  g_classes.internal = new_exception(m, "InternalError", py::make_tuple(g_classes.base, runtime),
                                     "An invariant of dt3 itself failed (a bug).");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      raise(e);
    }
  });
}

constexpr const char* kDelaunayDoc = R"doc(Delaunay(points, *, threads=0, check=False, kernel="cavity")

The exact 3D Delaunay triangulation of `points`, computed by dt3, with the attributes of
scipy.spatial.Delaunay: points, simplices, neighbors, vertex_to_simplex, convex_hull, coplanar,
vertex_neighbor_vertices, transform, npoints, nsimplex, ndim, find_simplex(xi).

points: array-like of shape (n, 3), converted to C-contiguous float64. threads: 0 for all
cores, else 1..1024. check: run dt3's mesh invariant check after every phase (slow).
kernel: "cavity" (Bowyer-Watson in parallel ranges, the fastest) or "flip" (the paper's rounds
of splits and flips, then repair); both give the same tets.
Simplices are positively oriented; duplicate points are left out and listed in `coplanar` as
(point, simplex, representative vertex), and `vertex_map` gives every point's representative.
Arrays are read-only. Raises dt3.InputError (a ValueError) for invalid or degenerate input.)doc";

void bind_delaunay(py::module_& m) {
  py::class_<Delaunay>(m, "Delaunay", kDelaunayDoc)
      .def(py::init<const py::object&, int, bool, const std::string&>(), py::arg("points"),
           py::kw_only(), py::arg("threads") = 0, py::arg("check") = false,
           py::arg("kernel") = "cavity")
      .def_property_readonly("points", &Delaunay::points, "(npoints, 3) float64: the input")
      .def_property_readonly("simplices", &Delaunay::simplices,
                             "(nsimplex, 4) intc: point indices, positively oriented")
      .def_property_readonly("neighbors", &Delaunay::neighbors,
                             "(nsimplex, 4) intc: neighbour k is opposite vertex k, -1 on the hull")
      .def_property_readonly("vertex_to_simplex", &Delaunay::vertex_to_simplex,
                             "(npoints,) intc: a simplex with that vertex, -1 for duplicates")
      .def_property_readonly("coplanar", &Delaunay::coplanar,
                             "(ncoplanar, 3) intc: duplicates as (point, simplex, vertex kept)")
      .def_property_readonly("vertex_map", &Delaunay::vertex_map,
                             "(npoints,) intc: the point kept for each point (itself if kept)")
      .def_property_readonly("convex_hull", &Delaunay::convex_hull,
                             "(nfaces, 3) intc: hull triangles, normals (b-a)x(c-a) outward")
      .def_property_readonly("vertex_neighbor_vertices", &Delaunay::vertex_neighbor_vertices,
                             "(indptr, indices): neighbours of k are indices[indptr[k]:indptr[k+1]]")
      .def_property_readonly("transform", &Delaunay::transform,
                             "(nsimplex, 4, 3) float64: barycentric maps, as scipy's")
      .def_property_readonly("npoints", &Delaunay::npoints)
      .def_property_readonly("nsimplex", &Delaunay::nsimplex)
      .def_property_readonly("ndim", [](const Delaunay&) { return 3; })
      .def_property_readonly("furthest_site", [](const Delaunay&) { return false; })
      .def_property_readonly("stats", &Delaunay::stats, "dt3's statistics of the run (a new dict)")
      .def("find_simplex", &Delaunay::find_simplex, py::arg("xi"), py::arg("bruteforce") = false,
           "Index of a simplex containing each point of xi (..., 3), -1 outside. Exact: a\n"
           "walk deciding every step with dt3's exact orient3d. bruteforce=True tests every\n"
           "simplex instead (slower; may pick another of the simplices sharing a boundary\n"
           "point). NaN, infinite and huge queries give -1.")
      .def("__repr__", [](const Delaunay& d) {
        return "<dt3.Delaunay npoints=" + std::to_string(d.npoints()) +
               " nsimplex=" + std::to_string(d.nsimplex()) + ">";
      });
}

}  // namespace

}  // namespace dt3::python

PYBIND11_MODULE(dt3, m) {
  m.doc() = "dt3: exact parallel 3D Delaunay triangulation, shaped like scipy.spatial.Delaunay";
  m.attr("__version__") = DT3_VERSION;
  dt3::python::bind_errors(m);
  dt3::python::bind_delaunay(m);
}
