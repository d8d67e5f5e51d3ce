// Python values and calls across the C++ boundary: JSON-able values as
// nlohmann::json, and calls into Python made from C++ code that runs without the
// GIL (the participant waits on the bus with the GIL released).
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

namespace swarmsim::python {

namespace py = pybind11;

// A JSON-able Python value (dict, list, str, int, float, bool, None) as JSON, keys
// sorted; raises ValueError for what JSON cannot hold (NaN, sets, objects).
nlohmann::json ToJson(const py::handle& value);

// JSON as the Python value json.loads gives.
py::object FromJson(const nlohmann::json& value);

// Prints the Python exception `e` with its traceback to sys.stderr and returns it as
// a C++ exception "<type>: <message>", which the caller may throw without the GIL.
std::runtime_error PythonFailure(py::error_already_set& e);

// Runs `call` holding the GIL and returns its result; a Python exception becomes
// PythonFailure(e).
template <class F>
auto WithPython(F&& call) -> decltype(call()) {
  py::gil_scoped_acquire gil;
  try {
    return std::forward<F>(call)();
  } catch (py::error_already_set& e) {
    throw PythonFailure(e);
  }
}

// A Python object owned from C++ code that may run without the GIL: the reference
// is dropped with the GIL held.
class HeldObject {
 public:
  explicit HeldObject(py::object object) : object_(std::move(object)) {}
  HeldObject(const HeldObject&) = delete;
  HeldObject& operator=(const HeldObject&) = delete;
  ~HeldObject() {
    py::gil_scoped_acquire gil;
    object_ = py::object();
  }
  // The object; use only while holding the GIL.
  const py::object& get() const { return object_; }

 private:
  py::object object_;
};

}  // namespace swarmsim::python
