#pragma once

#include <pybind11/pybind11.h>

namespace uavsim::python {

// Adds uavsim.tune() to the module.
void addTune(pybind11::module_& m);

}  // namespace uavsim::python
