// DIR/results.jsonl, the episode records of a benchmark folder, one JSON object a line, appended
// and flushed as each episode finishes. A run killed in the middle of a write leaves an
// unfinished last line; reading reports it so that the bench can cut it off and run that episode
// again, and a merge can leave the shard's file as it is.
//
//   bench::ResultsFile f = bench::ReadResults(dir + "/results.jsonl");
//   if (f.torn) ...;   // f.records holds the complete lines, f.complete_bytes their length
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "i2a/core/json.h"

namespace i2a::bench {

struct ResultsFile {
  std::vector<Json> records;
  size_t complete_bytes = 0;  // the length of the file up to its last complete line
  bool torn = false;          // the file ends in a line without its newline
};

// the records of the file, none when it does not exist; throws InputError naming the line for
// a complete line that is not JSON
ResultsFile ReadResults(const std::string& path);

// the folder's results file: DIR/results.jsonl
std::string ResultsPath(const std::string& dir);

// makes a benchmark folder and its parents; throws InputError naming it when it cannot
void MakeResultsFolder(const std::string& dir);

// writes `text` to `path` through a temporary file and a rename, so that a reader, or a run
// killed meanwhile, sees the old file or the new one, never half of it
void ReplaceFile(const std::string& path, const std::string& text);

}  // namespace i2a::bench
