// The configuration a benchmark folder was made with, kept in DIR/config.json so that a rerun
// (a resume) or a merge never mixes episodes of different configurations: the options that
// change an episode's outcome (planner, modality, instruction, program file and its text,
// perception, prompt style, attempts, the writer's model and sampling, the replay file, image
// scale), keyed by their option names. The grid (tasks, levels, seeds, shard) and how a run goes
// (--jobs, timeouts, the cache, the server's address) are not part of it: a rerun may add seeds
// or run another shard into the same folder.
//
//   Json config = bench::RunConfig(options.episode);   // reads the program file, if any
//   if (auto d = bench::ConfigDifference(bench::StoredConfig(dir, records), config)) ...
//   bench::WriteConfig(dir, config);
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "i2a/agent/episode_runner.h"
#include "i2a/core/json.h"

namespace i2a::bench {

// {"planner", "modality", "instruction", "program", "program-text", "segmenter", "retriever",
//  "sam-encoder", "sam-decoder", "clip-model", "clip-vocab" (the files the backends read, else
//  ""), "no-preprocess", "no-postprocess", "prompt-style", "attempts", "model", "temperature",
//  "max-tokens", "replay", "scale"}; "program-text" is a hash of the program file's text
Json RunConfig(const agent::EpisodeOptions& episode);

// DIR/config.json; without it, what the folder's records tell ({"planner", "modality"}, each
// a string, or a list when the records hold several); null when there is neither
Json StoredConfig(const std::string& dir, const std::vector<Json>& records);

// DIR/config.json, replaced whole (a run killed while writing it leaves the old one)
void WriteConfig(const std::string& dir, const Json& config);

struct ConfigDifference {
  std::string key;
  Json a, b;  // its values in either configuration
  // "planner \"oracle\" in A, \"offline\" in B"
  std::string Describe(const std::string& a_name, const std::string& b_name) const;
};

// the first option that differs between two configurations, comparing only the keys both hold
// (a configuration told by records holds only planner and modality); none when they agree
std::optional<ConfigDifference> FindConfigDifference(const Json& a, const Json& b);

}  // namespace i2a::bench
