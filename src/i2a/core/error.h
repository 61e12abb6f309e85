// Errors of instruct2act: one exception type per exit status.
//
// `InputError` is bad input from outside (a flag, a file, JSON, a program): the command line
// reports it as `error: ...` and exits 2. `Error` is anything else that went wrong inside
// (a renderer that fails to start): exit 1. Messages name what was wrong and what is accepted.
//
//   if (level < 1) throw i2a::InputError("level must be one of L1, L2, L3, L4, got '" + s + "'");
#pragma once

#include <stdexcept>
#include <string>

namespace i2a {

// An internal failure: the input was fine but something could not be done.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Input from outside that is not acceptable; the message says what was expected.
class InputError : public Error {
 public:
  using Error::Error;
};

}  // namespace i2a
