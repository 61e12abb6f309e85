# Turns the program templates (llm/families/*.py) into one C++ source, each file's text a raw
# string keyed by its file name, so the binary carries them and editing a .py rebuilds.
#   cmake -DOUTPUT=templates.cc -DINPUTS="a.py;b.py" -P embed_templates.cmake
set(delimiter "i2a_py")
set(entries "")
foreach(input ${INPUTS})
  get_filename_component(name ${input} NAME)
  file(READ ${input} text)
  string(FIND "${text}" ")${delimiter}\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${input} contains the raw-string delimiter )${delimiter}\"")
  endif()
  string(APPEND entries "      {\"${name}\", R\"${delimiter}(${text})${delimiter}\"},\n")
endforeach()
file(WRITE ${OUTPUT} "// generated from src/i2a/llm/families/*.py by cmake/embed_templates.cmake
#include <map>
#include <string_view>

namespace i2a::llm {

const std::map<std::string_view, std::string_view>& EmbeddedTemplates() {
  static const std::map<std::string_view, std::string_view> templates = {
${entries}  };
  return templates;
}

}  // namespace i2a::llm
")
