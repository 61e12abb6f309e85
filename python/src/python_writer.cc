#include "python_writer.h"

namespace i2a::python {
namespace {

// the answer's start on one line, for an error message
std::string Excerpt(const std::string& text) {
  std::string line = text.substr(0, 200);
  for (char& c : line) {
    if (c == '\n') c = ' ';
  }
  return text.size() > 200 ? line + "..." : line;
}

bool IsBlank(const std::string& s) { return s.find_first_not_of(" \t\r\n") == std::string::npos; }

}  // namespace

PythonWriter::PythonWriter(py::object callable) : callable_(std::move(callable)) {
  if (!PyCallable_Check(callable_.ptr())) {
    throw py::type_error("writer must be callable as writer(messages, last_error) -> str, got " +
                         py::str(py::type::of(callable_)).cast<std::string>());
  }
}

PythonWriter::~PythonWriter() {
  py::gil_scoped_acquire gil;
  callable_ = py::object();
}

llm::Answer PythonWriter::Write(const llm::Request& request) {
  py::gil_scoped_acquire gil;
  py::list messages;
  for (const llm::Message& m : request.messages) {
    messages.append(py::dict(py::arg("role") = m.role, py::arg("content") = m.content));
  }
  py::object last_error = py::none();
  if (!request.last_error.empty()) last_error = py::str(request.last_error);
  py::object out = callable_(messages, last_error);
  if (!py::isinstance<py::str>(out)) {
    throw py::type_error("the writer must return its answer as a str, got " +
                         py::str(py::type::of(out)).cast<std::string>());
  }
  llm::Answer answer;
  answer.text = out.cast<std::string>();
  if (IsBlank(answer.text)) throw llm::WriteFailure("llm: the writer's answer is empty");
  answer.program = llm::ExtractCode(answer.text);
  if (IsBlank(answer.program)) {
    throw llm::WriteFailure(
        "llm: the writer's answer holds no code (no ``` block, no line starting with def, "
        "import or from): " +
        Excerpt(answer.text));
  }
  return answer;
}

}  // namespace i2a::python
