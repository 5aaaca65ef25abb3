// delaunay.hpp - the Python dt3.Delaunay object: a dt3 triangulation with the attributes and
// methods of scipy.spatial.Delaunay (docs/conventions.md section 6 in the shared docs).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>

#include "mesh_queries.hpp"

namespace dt3::python {

namespace py = pybind11;

class Delaunay {
 public:
  // points: any array-like of shape (n, 3) that NumPy casts to float64; copied once into the
  // object's own read-only buffer. Triangulates with the GIL released; throws dt3::Error (bad
  // input, degenerate input, bad options).
  Delaunay(const py::object& points, int threads, bool check, const std::string& kernel);

  // Built once in the constructor (read-only arrays, the same object on every access).
  const py::array& points() const { return points_; }
  const py::array& simplices() const { return simplices_; }
  const py::array& neighbors() const { return neighbors_; }
  const py::array& vertex_to_simplex() const { return vertex_to_simplex_; }
  const py::array& coplanar() const { return coplanar_; }
  const py::array& vertex_map() const { return vertex_map_; }
  std::size_t npoints() const { return mesh_.npoints; }
  std::size_t nsimplex() const { return mesh_.ntets; }
  py::dict stats() const;

  // Built on first access (as scipy does), then the same object every time.
  py::array transform();
  py::array convex_hull();
  py::tuple vertex_neighbor_vertices();

  // xi: array-like of shape (..., 3); returns intc of shape xi.shape[:-1], -1 outside.
  py::array find_simplex(const py::object& xi, bool bruteforce) const;

 private:
  py::array points_, simplices_, neighbors_, vertex_to_simplex_, coplanar_, vertex_map_;
  // Null until first access (a default py::array or py::tuple would be a real, empty object).
  py::object transform_, convex_hull_, vertex_neighbor_vertices_;
  std::string stats_json_;
  MeshView mesh_;  // raw pointers into points_, simplices_ and neighbors_
};

}  // namespace dt3::python
