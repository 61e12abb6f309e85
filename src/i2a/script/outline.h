// What a program does, read from its syntax tree without running it: the functions it defines,
// whether its top level acts (calls something outside a function body), every name it binds
// and every plain name it calls, each with its first line. Hosts use it to check a program
// before it runs (does it define main? does it call only known functions? does it read
// `templates`?).
//
//   script::Outline o = script::OutlineProgram(source);   // throws ScriptError (SyntaxError..)
//   o.defines("main"), o.top_level_calls, o.reads("templates")
//   for (const auto& [name, line] : o.called) if (!o.binds(name) && !known(name)) ...
#pragma once

#include <map>
#include <set>
#include <string>
#include <string_view>

namespace i2a::script {

struct Outline {
  std::set<std::string> functions;    // names of functions defined at the top level
  bool top_level_calls = false;       // a call runs when the top level runs
  std::set<std::string> bound;        // every name assigned, defined, imported or a parameter
  std::map<std::string, int> called;  // plain names called (f(...), not x.f(...)), first line
  std::map<std::string, int> read;    // plain names read anywhere, first line

  bool defines(const std::string& name) const { return functions.count(name) > 0; }
  bool binds(const std::string& name) const { return bound.count(name) > 0; }
  bool reads(const std::string& name) const { return read.count(name) > 0; }
};

// the outline of `source`; a program that does not parse throws its ScriptError (with line)
Outline OutlineProgram(std::string_view source);

// whether `name` is one of the interpreter's built-in functions or exception names
bool IsBuiltinName(const std::string& name);

}  // namespace i2a::script
