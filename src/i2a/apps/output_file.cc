#include "i2a/apps/output_file.h"

#include <filesystem>
#include <system_error>

#include "i2a/core/error.h"

namespace i2a::apps {

void MakeFolder(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw InputError("cannot make the folder '" + path + "': " + ec.message());
}

std::ofstream OpenOutput(const std::string& path) {
  std::string parent = std::filesystem::path(path).parent_path().string();
  if (!parent.empty()) MakeFolder(parent);
  std::ofstream out(path);
  if (!out) throw InputError("cannot write '" + path + "'");
  return out;
}

void WriteJson(std::ofstream& out, const std::string& path, const Json& value) {
  out << value.dump(2) << "\n";
  out.flush();
  if (!out) throw Error("cannot write '" + path + "'");
}

}  // namespace i2a::apps
