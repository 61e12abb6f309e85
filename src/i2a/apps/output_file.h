// Output files and folders the commands write (`--json FILE`, `--out DIR`, `--pictures DIR`):
// opened or made before the work starts, so that a path that cannot be written is refused at
// once as bad input instead of after a long run.
#pragma once

#include <fstream>
#include <string>

#include "i2a/core/json.h"

namespace i2a::apps {

// makes the folder and its parents; throws InputError naming the path when it cannot
void MakeFolder(const std::string& path);

// the file opened for writing, its parent folders made; throws InputError naming the path when
// it cannot be
std::ofstream OpenOutput(const std::string& path);

// writes `value` as indented JSON and a newline; throws Error naming the path when it fails
void WriteJson(std::ofstream& out, const std::string& path, const Json& value);

}  // namespace i2a::apps
