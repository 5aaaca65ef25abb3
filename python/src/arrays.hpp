// arrays.hpp - NumPy arrays that take over a std::vector's buffer instead of copying it.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <vector>

namespace dt3::python {

namespace py = pybind11;

enum class Access { kReadOnly, kWriteable };

// The vector moves to the heap and a capsule owns it; the array is a view of its buffer that
// keeps the capsule alive, so the data is never copied and lives exactly as long as the last
// array (or view of it) that refers to it. Item type Out must have T's size: dt3's uint32 tet
// indices are exposed as scipy's intc once the caller has checked they fit. Attributes are
// read-only: they describe one triangulation and must not drift from it.
template <class Out, class T>
py::array owned_array(std::vector<T>&& data, std::vector<py::ssize_t> shape,
                      Access access = Access::kReadOnly) {
  static_assert(sizeof(Out) == sizeof(T), "a view reinterprets items, it cannot resize them");
  auto heap = std::make_unique<std::vector<T>>(std::move(data));
  heap->reserve(1);  // even an empty array views the capsule's buffer (NumPy would own a null one)
  const Out* ptr = reinterpret_cast<const Out*>(heap->data());
  py::capsule owner(heap.get(), [](void* p) { delete static_cast<std::vector<T>*>(p); });
  heap.release();  // the capsule owns it from here on
  py::array out(py::dtype::of<Out>(), std::move(shape), ptr, owner);
  if (access == Access::kReadOnly) out.attr("flags").attr("writeable") = false;
  return out;
}

// A fresh array the caller may not alias: marked read-only in place.
inline py::array read_only(py::array a) {
  a.attr("flags").attr("writeable") = false;
  return a;
}

}  // namespace dt3::python
