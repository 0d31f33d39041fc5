// rtire for Python: a walk over K numpy double arrays of one shape and any strides (0 for a
// broadcast axis), in C order, row by row, without copying them. The GIL may be released during the walk: it
// reads only the arrays' memory, never a Python object.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "bindings.h"

namespace rtire::python {

template <std::size_t K>
struct StridedInputs {
  std::vector<py::ssize_t> shape;                    ///< the common shape
  std::array<const char*, K> base{};                 ///< each array's first element
  std::array<std::vector<py::ssize_t>, K> strides{};  ///< each array's strides, bytes
  py::ssize_t size = 1;                              ///< number of elements

  /// The arrays, which must all have `arrays[0]`'s shape (else std::invalid_argument).
  explicit StridedInputs(const std::array<const InArray*, K>& arrays) {
    const InArray& first = *arrays[0];
    shape.assign(first.shape(), first.shape() + first.ndim());
    for (const py::ssize_t n : shape) size *= n;
    for (std::size_t k = 0; k < K; ++k) {
      const InArray& a = *arrays[k];
      if (a.ndim() != first.ndim() || !std::equal(shape.begin(), shape.end(), a.shape()))
        throw std::invalid_argument("rtire: the input arrays do not have one shape (broadcast them first)");
      base[k] = reinterpret_cast<const char*>(a.data());
      strides[k].assign(a.strides(), a.strides() + a.ndim());
      for (const py::ssize_t st : strides[k])
        if (st % static_cast<py::ssize_t>(sizeof(double)) != 0)
          throw std::invalid_argument("rtire: an input array's strides are not whole doubles");
    }
  }

  /// Calls f(flat, rows, steps, n) once per innermost row, in C order: the row's n elements are
  /// array k's rows[k][i * steps[k]] (i < n) and the outputs' flat + i. One call per row, not per
  /// element: the caller's loop over the row keeps its pointers in registers.
  template <class F>
  void ForEachRow(F&& f) const {
    if (size == 0) return;
    std::array<const double*, K> rows{};
    std::array<py::ssize_t, K> steps{};  // elements, not bytes (a double array's strides are multiples of 8)
    const std::size_t nd = shape.size();
    if (nd == 0) {
      for (std::size_t k = 0; k < K; ++k) rows[k] = reinterpret_cast<const double*>(base[k]);
      f(py::ssize_t{0}, rows, steps, py::ssize_t{1});
      return;
    }
    std::array<const char*, K> row = base;  // the current innermost row of each array
    for (std::size_t k = 0; k < K; ++k) steps[k] = strides[k][nd - 1] / static_cast<py::ssize_t>(sizeof(double));
    std::vector<py::ssize_t> index(nd, 0);
    const py::ssize_t inner = shape[nd - 1];
    for (py::ssize_t flat = 0;; flat += inner) {
      for (std::size_t k = 0; k < K; ++k) rows[k] = reinterpret_cast<const double*>(row[k]);
      f(flat, rows, steps, inner);
      if (!NextRow(index, row)) return;
    }
  }

 private:
  // Advances the outer index (every axis but the last) and the row pointers; false at the end.
  bool NextRow(std::vector<py::ssize_t>& index, std::array<const char*, K>& row) const {
    for (std::size_t d = shape.size() - 1; d-- > 0;) {
      if (++index[d] < shape[d]) {
        for (std::size_t k = 0; k < K; ++k) row[k] += strides[k][d];
        return true;
      }
      for (std::size_t k = 0; k < K; ++k) row[k] -= strides[k][d] * (shape[d] - 1);
      index[d] = 0;
    }
    return false;
  }
};

}  // namespace rtire::python
