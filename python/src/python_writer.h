// A program writer that is a Python callable: `writer(messages, last_error) -> str`, so that a
// model living in Python (a local model, a policy, a test's script) writes the programs of the
// Instruct2Act loop in-process. `messages` is the chat so far as a list of {"role", "content"}
// dicts (the prompt, then each earlier answer and the feedback it got), `last_error` the exact
// error of the previous attempt (None on the first). The answer's code is taken from it as
// from a chat model's (a ``` block, or the lines from the first `def`/`import`/`from`).
//
//   auto writer = std::make_shared<PythonWriter>(callable);   // made while holding the GIL
//   options.shared_writer = writer;   // Write() takes the GIL for each call
#pragma once

#include <pybind11/pybind11.h>

#include "i2a/llm/writer.h"

namespace i2a::python {

namespace py = pybind11;

class PythonWriter : public llm::ProgramWriter {
 public:
  explicit PythonWriter(py::object callable);
  ~PythonWriter() override;
  std::string name() const override { return "python"; }
  // an exception the callable raises goes up to the caller of the episode unchanged
  llm::Answer Write(const llm::Request& request) override;

 private:
  py::object callable_;
};

}  // namespace i2a::python
