// The simulator under instruct2act.vima: one task at one level, an episode per reset, its
// observations as numpy arrays over the renderer's images, its prompt assets, the oracle's
// action and a step judged by the task's rules. instruct2act/vima.py gives it VIMA-Bench's
// names and shapes.
#pragma once

#include <pybind11/pybind11.h>

namespace i2a::python {

void BindEnv(pybind11::module_& m);

}  // namespace i2a::python
