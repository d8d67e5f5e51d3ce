// NumPy conversions of the bindings: every array argument is checked for its
// dtype kind and shape, and a mismatch raises ValueError naming the Python
// parameter ("ground: expected an (n, 3) array of positions [m], got shape (4,)").
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "swarmsim/core/vec.h"

namespace swarmsim::python {

namespace py = pybind11;

// An (n, 3) array-like of real numbers (x east, y north, z up, m) as points.
// `name` is the parameter name used in the error message.
std::vector<Vec3> ToPoints(const py::handle& obj, std::string_view name);

// A length-3 array-like of real numbers as one point, m.
Vec3 ToPoint(const py::handle& obj, std::string_view name);

// A 1-D array-like of integers (any integer dtype) as ints; values must fit in int.
std::vector<int> ToInts(const py::handle& obj, std::string_view name);

// A (k, 2) array-like of integers as pairs (an empty list or array gives none).
std::vector<std::array<int, 2>> ToIntPairs(const py::handle& obj, std::string_view name);

// An (n, n) array-like of real numbers, row-major; sets n.
std::vector<double> ToSquareMatrix(const py::handle& obj, std::string_view name, int& n);

// An array-like of real numbers of any shape, as float64 C-contiguous.
py::array_t<double> ToRealArray(const py::handle& obj, std::string_view name);

// An array-like of integers of any shape, as int64 C-contiguous.
py::array_t<std::int64_t> ToIntArray(const py::handle& obj, std::string_view name);

// NumPy's way of writing the shape of `a`: "(4,)", "(2, 3)".
std::string ShapeText(const py::array& a);

// Points as a new (n, 3) float64 array.
py::array_t<double> FromPoints(std::span<const Vec3> points);

// One point as a new (3,) float64 array.
py::array_t<double> FromPoint(const Vec3& point);

// Ints as a new (n,) int64 array.
py::array_t<std::int64_t> FromInts(std::span<const int> values);

}  // namespace swarmsim::python
