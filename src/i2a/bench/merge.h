// Merging the folders of a sharded benchmark: `i2a bench --merge DIR... --out DIR`. Each folder
// (written by `i2a bench --shard I/N --out DIR`, see docs/cluster.md) holds results.jsonl and
// config.json. The merge writes one results.jsonl holding every episode exactly once, sorted by
// task, level, seed, modality and planner, then config.json and the summaries beside it.
//
// An episode found in two folders (a shard run twice, a folder listed twice) is kept once when
// its records agree but for timings; records that disagree, or folders made with different
// options (other than the modality: the summary splits by it), are refused before anything is
// written.
//
//   bench::MergeReport m = bench::MergeShards({"shard-0", "shard-1", "shard-2"}, "merged");
#pragma once

#include <string>
#include <vector>

#include "i2a/core/json.h"

namespace i2a::bench {

struct MergeReport {
  int folders = 0, episodes = 0, duplicates = 0;
  Json summary;
};

MergeReport MergeShards(const std::vector<std::string>& dirs, const std::string& out);

// the record without what differs between two runs of one episode: its timings_ms and the ms of
// each try
Json WithoutTimings(const Json& record);

}  // namespace i2a::bench
