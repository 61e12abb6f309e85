// instruct2act._core: the extension module under the instruct2act package. Bad input (an
// unknown task, a level a task lacks, an option out of range) raises instruct2act.InputError, a
// ValueError, with the command line's message; an internal failure raises RuntimeError.
#include <pybind11/pybind11.h>

#include "env_bindings.h"
#include "episode_bindings.h"
#include "i2a/core/error.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "instruct2act's C++ core: episodes, the loop, perception and the VIMA tabletop";
  pybind11::register_exception<i2a::InputError>(m, "InputError", PyExc_ValueError);
  i2a::python::BindEpisodes(m);
  i2a::python::BindEnv(m);
}
