#include "i2a/script/function.h"

#include "i2a/script/runtime.h"

namespace i2a::script {
namespace {

void AppendValue(const Value& v, std::vector<GcObject*>& out) {
  if (GcObject* object = v.gc_object()) out.push_back(object);
}

}  // namespace

namespace internal {

Env::~Env() { ClearReferences(); }

void Env::AppendReferences(std::vector<GcObject*>& out) const {
  for (const auto& [name, value] : vars) AppendValue(value, out);
  if (parent) out.push_back(parent.get());
}

void Env::ClearReferences() {
  std::vector<Value> values;
  values.reserve(vars.size());
  for (auto& [name, value] : vars) values.push_back(std::move(value));
  vars.clear();
  ReleaseDeferred(values);
  parent.reset();
}

std::shared_ptr<Env> NewEnv(std::shared_ptr<Env> parent) {
  auto env = std::make_shared<Env>(std::move(parent));
  Track(env);
  return env;
}

}  // namespace internal

Function::~Function() { ClearReferences(); }

void Function::AppendReferences(std::vector<GcObject*>& out) const {
  for (const Param& p : params) {
    if (p.default_value) AppendValue(*p.default_value, out);
  }
  if (closure) out.push_back(closure.get());
}

void Function::ClearReferences() {
  std::vector<Value> values;
  for (Param& p : params) {
    if (p.default_value) values.push_back(std::move(*p.default_value));
    p.default_value.reset();
  }
  internal::ReleaseDeferred(values);
  closure.reset();
}

BoundMethod::~BoundMethod() {
  std::vector<Value> values{std::move(self)};
  internal::ReleaseDeferred(values);
}

void BoundMethod::AppendReferences(std::vector<GcObject*>& out) const { AppendValue(self, out); }

}  // namespace i2a::script
