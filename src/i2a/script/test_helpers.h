// Helpers for the script module's tests: run a program, get what it printed or the error.
//
//   EXPECT_EQ(Output("print(1 + 1)"), "2\n");
//   EXPECT_EQ(Error("x = y"), "line 1: NameError: name 'y' is not defined");
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "i2a/script/interpreter.h"

namespace i2a::script::testing {

// what the program printed; a failed run fails the test and returns the error
inline std::string Output(const std::string& source, const Limits& limits = {}) {
  Interpreter interp(limits);
  RunResult r = interp.Run(source);
  EXPECT_TRUE(r.ok) << r.error << "\nin:\n" << source;
  return r.ok ? r.output : r.error;
}

// the error of the program; a run that succeeds fails the test
inline std::string Error(const std::string& source, const Limits& limits = {}) {
  Interpreter interp(limits);
  RunResult r = interp.Run(source);
  EXPECT_FALSE(r.ok) << "expected an error, printed:\n" << r.output << "\nin:\n" << source;
  return r.error;
}

// repr of an expression's value, from printing it
inline std::string Eval(const std::string& expression) {
  std::string out = Output("print(repr((" + expression + ")))");
  if (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

}  // namespace i2a::script::testing
