// Internal to script/: the modules `import` finds unless the host replaces them: math, numpy
// (a small part: angles, elementwise math and small arrays), time (sleep only, which does not
// sleep), typing (names for annotations) and __future__. Any other import fails with
// "ModuleNotFoundError: No module named 'os'".
//
//   for (const std::shared_ptr<Module>& m : DefaultModules()) modules[m->name()] = m;
#pragma once

#include <memory>
#include <vector>

#include "i2a/script/host.h"

namespace i2a::script::internal {

// shared by every interpreter; programs cannot change a module's attributes
const std::vector<std::shared_ptr<Module>>& DefaultModules();

// numpy, defined in ndarray.cc
std::shared_ptr<Module> MakeNumpyModule();

// a number argument of a math function, else TypeError "must be real number, not str"
double RealArgument(const Value& v);

}  // namespace i2a::script::internal
