#include "i2a/agent/verify.h"

#include <cstdio>

namespace i2a::agent {
namespace {

const char kShape[] = "{'done': bool, 'why': str}";

std::string Bad(const std::string& what) { return "check: verify() " + what; }

}  // namespace

std::optional<std::string> ReadVerdict(const script::Value& value, Verification& v) {
  if (!value.is_dict()) {
    return Bad("must return a dict " + std::string(kShape) + ", not " + script::TypeName(value));
  }
  const script::Value* done = nullptr;
  const script::Value* why = nullptr;
  for (const script::Dict::Entry* e : value.AsDict().Entries()) {
    std::string key = e->key.is_str() ? e->key.AsStr() : "";
    if (key == "done") {
      done = &e->value;
    } else if (key == "why") {
      why = &e->value;
    } else {
      return Bad("returned the key " + script::Repr(e->key) + "; it returns " +
                 std::string(kShape) + " and nothing else");
    }
  }
  if (!done) return Bad("returned a dict without 'done': it returns " + std::string(kShape));
  if (!done->is_bool()) {
    return Bad("returned 'done' as " + script::TypeName(*done) + "; it must be True or False");
  }
  if (why && !why->is_str()) {
    return Bad("returned 'why' as " + script::TypeName(*why) + "; it must be a str");
  }
  v.done = done->AsBool();
  v.why = why ? why->AsStr() : "";
  if (!*v.done && v.why.empty()) {
    v.done.reset();
    return Bad("said not done without saying why: return {'done': False, 'why': '...'}");
  }
  return std::nullopt;
}

std::vector<std::string> SeenLines(const std::vector<api::SeenObject>& seen) {
  std::vector<std::string> out;
  for (const api::SeenObject& s : seen) {
    char place[64];
    std::snprintf(place, sizeof place, " at (%.3f, %.3f)", s.x, s.y);
    out.push_back(s.texture + " " + s.shape + place);
  }
  return out;
}

VerifyRun RunVerify(script::Interpreter& interp, api::Api& bindings, int attempt) {
  VerifyRun out;
  out.verification.attempt = attempt;
  std::optional<script::Value> fn = interp.GetGlobal("verify");
  if (!fn) return out;
  out.ran = true;
  Verification& v = out.verification;
  if (fn->kind() != script::Value::Kind::kFunction) {
    v.error = Bad("is not a function the program defines: verify is " + script::TypeName(*fn));
    return out;
  }
  size_t checks_before = bindings.checks().size();
  bindings.set_looking_only(true);
  out.run = interp.Call("verify");
  bindings.set_looking_only(false);
  v.checks.assign(bindings.checks().begin() + checks_before, bindings.checks().end());
  if (!out.run.ok) {
    v.error = "script: " + out.run.error;
  } else if (std::optional<std::string> bad = ReadVerdict(out.run.value, v)) {
    v.error = bad;
  } else if (!*v.done) {
    v.seen = SeenLines(bindings.DescribeScene());
  }
  return out;
}

}  // namespace i2a::agent
