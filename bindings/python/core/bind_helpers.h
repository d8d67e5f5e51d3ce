// Shapes the bindings repeat, written once: an enumeration's names as the tuple a
// submodule exports (SHAPES, METHODS, ...), and the getter of a read-only property
// that converts one member of the bound type (to a tuple, a dict, a name, ...).
#pragma once

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <utility>

#include "swarmsim/core/enum_table.h"

namespace swarmsim::python {

namespace py = pybind11;

// Every name of `names`, in declaration order, as a tuple of str.
template <class E>
py::tuple NamesOf(const EnumTable<E>& names) {
  return py::tuple(py::cast(names.Names()));
}

// A converter for MemberAs: the name of an enumerator in `names` (a static table).
template <class E>
auto NameIn(const EnumTable<E>& names) {
  return [&names](E value) { return names.Name(value); };
}

// A getter for def_property_readonly: convert(self.*member) for a `const T& self`.
// `convert` is copied into the getter.
template <class T, class M, class Convert>
auto MemberAs(M T::*member, Convert convert) {
  return [member, convert = std::move(convert)](const T& self) { return convert(self.*member); };
}

}  // namespace swarmsim::python
