#include "i2a/script/host.h"

#include <unordered_set>

#include "i2a/core/error.h"

namespace i2a::script {
namespace {

bool IsIdentifier(std::string_view s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

}  // namespace

std::string HostFunction::Signature() const {
  std::vector<std::string> parts;
  bool star_written = false;
  for (size_t i = 0; i < params.size(); ++i) {
    const Param& p = params[i];
    if (p.keyword_only && !star_written) {
      parts.push_back(var_positional.empty() ? "*" : "*" + var_positional);
      star_written = true;
    }
    parts.push_back(p.default_value ? p.name + "=" + Repr(*p.default_value) : p.name);
    if (positional_only > 0 && i + 1 == positional_only) parts.push_back("/");
  }
  if (!var_positional.empty() && !star_written) parts.push_back("*" + var_positional);
  if (!var_keyword.empty()) parts.push_back("**" + var_keyword);
  std::string text = name + "(";
  for (size_t i = 0; i < parts.size(); ++i) text += (i > 0 ? ", " : "") + parts[i];
  return text + ")";
}

void ValidateHostFunction(const HostFunction& f) {
  auto fail = [&](const std::string& why) {
    throw Error("host function '" + f.name + "': " + why);
  };
  if (!IsIdentifier(f.name)) fail("the name must be an identifier");
  if (!f.callback) fail("no callback");
  std::unordered_set<std::string> names;
  size_t positional = 0;
  bool seen_default = false;
  bool seen_keyword_only = false;
  for (const Param& p : f.params) {
    if (!IsIdentifier(p.name)) fail("parameter '" + p.name + "' is not an identifier");
    if (!names.insert(p.name).second) fail("parameter '" + p.name + "' is repeated");
    if (p.keyword_only) {
      seen_keyword_only = true;
      continue;
    }
    if (seen_keyword_only) fail("parameter '" + p.name + "' follows keyword-only parameters");
    if (seen_default && !p.default_value) {
      fail("parameter '" + p.name + "' without a default follows one with a default");
    }
    seen_default = seen_default || p.default_value.has_value();
    ++positional;
  }
  if (f.positional_only > positional) fail("more positional-only than positional parameters");
  for (const std::string* extra : {&f.var_positional, &f.var_keyword}) {
    if (extra->empty()) continue;
    if (!IsIdentifier(*extra)) fail("'" + *extra + "' is not an identifier");
    if (!names.insert(*extra).second) fail("parameter '" + *extra + "' is repeated");
  }
}

Args::Args(const HostFunction& function, std::vector<Value> values, std::vector<Value> rest,
           std::vector<std::pair<std::string, Value>> keywords, Value self, Caller* caller)
    : function_(function),
      values_(std::move(values)),
      rest_(std::move(rest)),
      keywords_(std::move(keywords)),
      self_(std::move(self)),
      caller_(caller) {}

const Value& Args::Get(std::string_view name) const {
  for (size_t i = 0; i < function_.params.size(); ++i) {
    if (function_.params[i].name == name) return values_[i];
  }
  throw Error("host function '" + function_.name + "' has no parameter '" + std::string(name) +
              "'");
}

ScriptError Args::WrongType(std::string_view name, std::string_view expected,
                            const Value& v) const {
  return ScriptError("TypeError", function_.name + "() argument '" + std::string(name) +
                                      "' must be " + std::string(expected) + ", not " +
                                      TypeName(v));
}

double Args::Float(std::string_view name) const {
  const Value& v = Get(name);
  if (!v.is_number()) throw WrongType(name, "int or float", v);
  return v.AsFloat();
}

int64_t Args::Int(std::string_view name) const {
  const Value& v = Get(name);
  if (!v.is_integer()) throw WrongType(name, "int", v);
  return v.AsInt();
}

const std::string& Args::Str(std::string_view name) const {
  const Value& v = Get(name);
  if (!v.is_str()) throw WrongType(name, "str", v);
  return v.AsStr();
}

Value Args::Call(const Value& callable, std::vector<Value> args) const {
  if (caller_ == nullptr) throw Error("host function '" + function_.name + "' cannot call back");
  return caller_->CallValue(callable, std::move(args));
}

Module::Module(std::string name, std::string doc) : name_(std::move(name)), doc_(std::move(doc)) {}

void Module::Set(const std::string& name, Value value) {
  auto [it, inserted] = index_.emplace(name, attributes_.size());
  if (inserted) {
    attributes_.emplace_back(name, std::move(value));
  } else {
    attributes_[it->second].second = std::move(value);
  }
}

void Module::AddFunction(HostFunction function) {
  ValidateHostFunction(function);
  std::string name = function.name;
  Set(name, Value::Host(std::make_shared<const HostFunction>(std::move(function))));
}

std::optional<Value> Module::GetAttr(std::string_view name) const {
  auto it = index_.find(std::string(name));
  if (it == index_.end()) return std::nullopt;
  return attributes_[it->second].second;
}

}  // namespace i2a::script
