#include "i2a/script/binding.h"

#include <optional>

namespace i2a::script::internal {
namespace {

ScriptError TypeError(const SignatureView& s, const std::string& message) {
  return ScriptError("TypeError", s.name + "() " + message);
}

std::string Plural(size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// 'a'; 'a' and 'b'; 'a', 'b', and 'c'
std::string NameList(const std::vector<std::string>& names) {
  std::string text;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += names.size() == 2 ? " and " : i + 1 == names.size() ? ", and " : ", ";
    text += "'" + names[i] + "'";
  }
  return text;
}

ScriptError TooManyPositional(const SignatureView& s, size_t positional_params, size_t given,
                              size_t keyword_only_given) {
  size_t defaults = 0;
  for (size_t i = 0; i < positional_params; ++i) defaults += s.params[i].default_value ? 1 : 0;
  std::string takes = defaults > 0
                          ? "from " + std::to_string(positional_params - defaults) + " to " +
                                std::to_string(positional_params) + " positional arguments"
                          : Plural(positional_params, "positional argument");
  std::string keyword_part;
  if (keyword_only_given > 0) {
    keyword_part = std::string(" positional argument") + (given == 1 ? "" : "s") + " (and " +
                   Plural(keyword_only_given, "keyword-only argument") + ")";
  }
  const char* verb = given == 1 && keyword_only_given == 0 ? "was" : "were";
  return TypeError(
      s, "takes " + takes + " but " + std::to_string(given) + keyword_part + " " + verb + " given");
}

}  // namespace

BoundArguments Bind(const SignatureView& s, std::vector<Value> positional,
                    std::vector<std::pair<std::string, Value>> keywords) {
  const std::vector<Param>& params = s.params;
  size_t positional_params = 0;
  while (positional_params < params.size() && !params[positional_params].keyword_only) {
    ++positional_params;
  }
  BoundArguments bound;
  std::vector<std::optional<Value>> slots(params.size());
  size_t given = positional.size();
  for (size_t i = 0; i < given && i < positional_params; ++i) slots[i] = std::move(positional[i]);
  if (given > positional_params && !s.var_positional.empty()) {
    bound.extra_positional.assign(std::make_move_iterator(positional.begin() + positional_params),
                                  std::make_move_iterator(positional.end()));
  }
  // keywords are matched before the positional count is checked, as CPython does
  std::vector<std::string> positional_only_by_keyword;
  for (auto& [name, value] : keywords) {
    size_t j = 0;
    while (j < params.size() && params[j].name != name) ++j;
    if (j < params.size() && j >= s.positional_only) {
      if (slots[j]) throw TypeError(s, "got multiple values for argument '" + name + "'");
      slots[j] = std::move(value);
    } else if (!s.var_keyword.empty()) {
      bound.extra_keywords.emplace_back(name, std::move(value));
    } else if (j < params.size()) {
      positional_only_by_keyword.push_back(name);
    } else {
      throw TypeError(s, "got an unexpected keyword argument '" + name + "'");
    }
  }
  if (!positional_only_by_keyword.empty()) {
    std::string names;
    for (const std::string& n : positional_only_by_keyword)
      names += (names.empty() ? "" : ", ") + n;
    throw TypeError(
        s, "got some positional-only arguments passed as keyword arguments: '" + names + "'");
  }
  if (given > positional_params && s.var_positional.empty()) {
    size_t keyword_only_given = 0;
    for (size_t j = positional_params; j < params.size(); ++j)
      keyword_only_given += slots[j] ? 1 : 0;
    throw TooManyPositional(s, positional_params, given, keyword_only_given);
  }
  std::vector<std::string> missing;
  std::vector<std::string> missing_keyword_only;
  for (size_t j = 0; j < params.size(); ++j) {
    if (slots[j]) continue;
    if (params[j].default_value) {
      slots[j] = *params[j].default_value;
    } else {
      (params[j].keyword_only ? missing_keyword_only : missing).push_back(params[j].name);
    }
  }
  for (auto [names, kind] :
       {std::pair{&missing, "positional"}, std::pair{&missing_keyword_only, "keyword-only"}}) {
    if (names->empty()) continue;
    throw TypeError(s, "missing " + std::to_string(names->size()) + " required " + kind +
                           " argument" + (names->size() == 1 ? "" : "s") + ": " + NameList(*names));
  }
  bound.values.reserve(slots.size());
  for (std::optional<Value>& slot : slots) bound.values.push_back(std::move(*slot));
  return bound;
}

}  // namespace i2a::script::internal
