#include "arrays.h"

#include <algorithm>
#include <limits>
#include <string>

namespace swarmsim::python {
namespace {

[[noreturn]] void Fail(std::string_view name, std::string_view expected, const std::string& got) {
  throw py::value_error(std::string(name) + ": expected " + std::string(expected) + ", got " + got);
}

// `obj` as a NumPy array (no copy when it is one already) whose dtype kind is one
// of `kinds` ('i' signed, 'u' unsigned, 'f' floating); else ValueError.
py::array Numeric(const py::handle& obj, std::string_view name, std::string_view kinds,
                  std::string_view expected) {
  py::array a = py::array::ensure(obj);
  if (!a)
    Fail(name, expected,
         "a " + std::string(py::str(py::type::handle_of(obj).attr("__name__"))) +
             " that is not a rectangular array");
  if (kinds.find(a.dtype().kind()) == std::string_view::npos) {
    Fail(name, expected, "dtype " + std::string(py::str(a.dtype())));
  }
  return a;
}

// True for [], np.empty(0) or np.empty((0, columns)): no items, whatever dtype
// NumPy guessed for them.
bool IsEmpty(const py::handle& obj, py::ssize_t columns) {
  py::array a = py::array::ensure(obj);
  return a && a.size() == 0 && (a.ndim() == 1 || (a.ndim() == 2 && a.shape(1) == columns));
}

using RealArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IntArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

int CheckedInt(std::int64_t v, std::string_view name) {
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    throw py::value_error(std::string(name) + ": value " + std::to_string(v) +
                          " does not fit in int");
  }
  return static_cast<int>(v);
}

}  // namespace

std::string ShapeText(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    if (i > 0) text += ", ";
    text += std::to_string(a.shape(i));
  }
  return text + (a.ndim() == 1 ? ",)" : ")");
}

std::vector<Vec3> ToPoints(const py::handle& obj, std::string_view name) {
  constexpr std::string_view kExpected = "an (n, 3) array of real numbers (x, y, z in m)";
  if (IsEmpty(obj, 3)) return {};
  const py::array a = Numeric(obj, name, "iuf", kExpected);
  if (a.ndim() != 2 || a.shape(1) != 3) Fail(name, kExpected, "shape " + ShapeText(a));
  const auto r = RealArray::ensure(a).unchecked<2>();
  std::vector<Vec3> points(static_cast<std::size_t>(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i) points[i] = Vec3(r(i, 0), r(i, 1), r(i, 2));
  return points;
}

Vec3 ToPoint(const py::handle& obj, std::string_view name) {
  constexpr std::string_view kExpected = "3 real numbers (x, y, z in m)";
  const py::array a = Numeric(obj, name, "iuf", kExpected);
  if (a.ndim() != 1 || a.shape(0) != 3) Fail(name, kExpected, "shape " + ShapeText(a));
  const auto r = RealArray::ensure(a).unchecked<1>();
  return Vec3(r(0), r(1), r(2));
}

std::vector<int> ToInts(const py::handle& obj, std::string_view name) {
  constexpr std::string_view kExpected = "a 1-D array of integers";
  if (IsEmpty(obj, 0)) return {};
  const py::array a = Numeric(obj, name, "iu", kExpected);
  if (a.ndim() != 1) Fail(name, kExpected, "shape " + ShapeText(a));
  const auto r = IntArray::ensure(a).unchecked<1>();
  std::vector<int> values(static_cast<std::size_t>(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i) values[i] = CheckedInt(r(i), name);
  return values;
}

std::vector<std::array<int, 2>> ToIntPairs(const py::handle& obj, std::string_view name) {
  constexpr std::string_view kExpected = "a (k, 2) array of integers";
  if (IsEmpty(obj, 2)) return {};
  const py::array a = Numeric(obj, name, "iu", kExpected);
  if (a.ndim() != 2 || a.shape(1) != 2) Fail(name, kExpected, "shape " + ShapeText(a));
  const auto r = IntArray::ensure(a).unchecked<2>();
  std::vector<std::array<int, 2>> pairs(static_cast<std::size_t>(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    pairs[i] = {CheckedInt(r(i, 0), name), CheckedInt(r(i, 1), name)};
  }
  return pairs;
}

std::vector<double> ToSquareMatrix(const py::handle& obj, std::string_view name, int& n) {
  constexpr std::string_view kExpected = "an (n, n) array of real numbers";
  const py::array a = Numeric(obj, name, "iuf", kExpected);
  if (a.ndim() != 2 || a.shape(0) != a.shape(1)) Fail(name, kExpected, "shape " + ShapeText(a));
  const RealArray c = RealArray::ensure(a);
  n = CheckedInt(c.shape(0), name);
  return {c.data(), c.data() + c.size()};
}

py::array_t<double> ToRealArray(const py::handle& obj, std::string_view name) {
  return RealArray::ensure(Numeric(obj, name, "iuf", "real numbers"));
}

py::array_t<std::int64_t> ToIntArray(const py::handle& obj, std::string_view name) {
  return IntArray::ensure(Numeric(obj, name, "iu", "integers"));
}

py::array_t<double> FromPoints(std::span<const Vec3> points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    w(i, 0) = points[i].x();
    w(i, 1) = points[i].y();
    w(i, 2) = points[i].z();
  }
  return out;
}

py::array_t<double> FromPoint(const Vec3& point) {
  py::array_t<double> out(std::vector<py::ssize_t>{3});
  CopyTo(point, out.mutable_data());
  return out;
}

py::array_t<std::int64_t> FromInts(std::span<const int> values) {
  py::array_t<std::int64_t> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(values.size())});
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

}  // namespace swarmsim::python
