#include "i2a/bench/results_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "i2a/core/error.h"

namespace i2a::bench {

std::string ResultsPath(const std::string& dir) { return dir + "/results.jsonl"; }

void MakeResultsFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("cannot make the folder '" + dir + "': " + ec.message());
}

void ReplaceFile(const std::string& path, const std::string& text) {
  std::string partial = path + ".partial";
  {
    std::ofstream out(partial, std::ios::binary);
    out << text;
    if (!out.flush()) throw Error("cannot write '" + partial + "'");
  }
  std::filesystem::rename(partial, path);
}

ResultsFile ReadResults(const std::string& path) {
  ResultsFile file;
  std::ifstream in(path, std::ios::binary);
  if (!in) return file;
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  size_t last_newline = text.rfind('\n');
  file.complete_bytes = last_newline == std::string::npos ? 0 : last_newline + 1;
  file.torn = file.complete_bytes < text.size();
  std::istringstream lines(text.substr(0, file.complete_bytes));
  std::string line;
  for (int n = 1; std::getline(lines, line); ++n) {
    if (line.empty()) continue;
    file.records.push_back(ParseJson(line, path + " line " + std::to_string(n)));
  }
  return file;
}

}  // namespace i2a::bench
