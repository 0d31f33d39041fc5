// rtire for Python: a walk over K numpy arrays of one shape and any strides (0 for a
// broadcast axis), in C order, without copying them. The GIL may be released during the walk: it
// reads only the arrays' memory, never a Python object.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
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
    }
  }

  /// Calls f(flat_index, values) for every element in C order; values[k] is array k's element.
  template <class F>
  void ForEach(F&& f) const {
    if (size == 0) return;
    double v[K];
    const std::size_t nd = shape.size();
    if (nd == 0) {
      for (std::size_t k = 0; k < K; ++k) std::memcpy(&v[k], base[k], sizeof(double));
      f(py::ssize_t{0}, v);
      return;
    }
    std::array<const char*, K> row = base;  // the current innermost row of each array
    std::vector<py::ssize_t> index(nd, 0);
    const py::ssize_t inner = shape[nd - 1];
    py::ssize_t flat = 0;
    for (;;) {
      for (py::ssize_t i = 0; i < inner; ++i, ++flat) {
        for (std::size_t k = 0; k < K; ++k) std::memcpy(&v[k], row[k] + i * strides[k][nd - 1], sizeof(double));
        f(flat, v);
      }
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
