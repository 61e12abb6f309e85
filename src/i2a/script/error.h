// Errors raised while a program runs, in Python's terms: a type name and a message.
//
// One exception class serves the interpreter and its hosts. A host callback throws it to raise a
// Python exception in the program (`HostError` is the same class under the name hosts use); the
// interpreter adds the line of the statement or expression that was executing.
//
//   throw script::HostError("ValueError", "no object matches 'red block'");
//   // the program's run then fails with "line 7: ValueError: no object matches 'red block'"
//
// `ResourceError` (a limit was hit), `SandboxError` (the program tried something refused) and
// `Halt` (the host ended the run on purpose, as a robot is stopped when its episode is over) are
// not catchable: no `except` clause of the program stops them.
#pragma once

#include <exception>
#include <string>

namespace i2a::script {

class ScriptError : public std::exception {
 public:
  // `type` is a Python exception name ("TypeError"); `line` 0 means not known yet
  ScriptError(std::string type, std::string message, int line = 0);

  const std::string& type() const { return type_; }
  const std::string& message() const { return message_; }
  int line() const { return line_; }
  void set_line(int line);
  // whether a program's `try/except` may handle it
  bool catchable() const;
  // "line 7: NameError: name 'x' is not defined" ("line N: " left out when the line is 0,
  // ": message" left out when the message is empty, as Python prints a bare `raise ValueError`)
  const char* what() const noexcept override { return text_.c_str(); }

 private:
  std::string type_;
  std::string message_;
  int line_;
  std::string text_;
};

using HostError = ScriptError;

// "ResourceError: <what> limit <n> exceeded", never catchable by the program
ScriptError ResourceError(const std::string& message);
// "Halt: <reason>": a host callback throws it to end the run for good; the run's result then
// has error_type "Halt"
ScriptError Halt(const std::string& reason);

}  // namespace i2a::script
