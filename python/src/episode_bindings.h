// The Instruct2Act loop's functions in the extension module (run_episode, prompt, read,
// perceive, bench, the task tables); instruct2act/__init__.py wraps them for users.
#pragma once

#include <pybind11/pybind11.h>

namespace i2a::python {

void BindEpisodes(pybind11::module_& m);

}  // namespace i2a::python
