#include "python_calls.h"

#include <string>

namespace swarmsim::python {

nlohmann::json ToJson(const py::handle& value) {
  py::object dumps = py::module_::import("json").attr("dumps");
  const auto text = dumps(value, py::arg("separators") = py::make_tuple(",", ":"),
                          py::arg("sort_keys") = true, py::arg("allow_nan") = false)
                        .cast<std::string>();
  return nlohmann::json::parse(text);
}

py::object FromJson(const nlohmann::json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

std::runtime_error PythonFailure(py::error_already_set& e) {
  py::module_ sys = py::module_::import("sys");
  py::module_::import("traceback").attr("print_exception")(e.type(), e.value(), e.trace());
  sys.attr("stderr").attr("flush")();
  const std::string type = py::str(e.type().attr("__name__"));
  return std::runtime_error(type + ": " + std::string(py::str(e.value())));
}

}  // namespace swarmsim::python
