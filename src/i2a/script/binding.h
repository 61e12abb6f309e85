// Internal to script/: binds a call's arguments to a signature as CPython does, with its exact
// messages ("f() missing 1 required positional argument: 'place'", "f() got an unexpected
// keyword argument 'yaw'", "f() takes 2 positional arguments but 3 were given").
//
//   BoundArguments b = Bind({name, params, 0, "", ""}, std::move(positional), std::move(keywords));
//   b.values[i]   // one per parameter, defaults filled in
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "i2a/script/host.h"

namespace i2a::script::internal {

struct SignatureView {
  const std::string& name;
  const std::vector<Param>& params;
  size_t positional_only;
  const std::string& var_positional;
  const std::string& var_keyword;
};

struct BoundArguments {
  std::vector<Value> values;
  std::vector<Value> extra_positional;
  std::vector<std::pair<std::string, Value>> extra_keywords;
};

BoundArguments Bind(const SignatureView& signature, std::vector<Value> positional,
                    std::vector<std::pair<std::string, Value>> keywords);

}  // namespace i2a::script::internal
