#include "i2a/bench/merge.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <tuple>

#include "i2a/agent/episode_record.h"
#include "i2a/bench/results_file.h"
#include "i2a/bench/run_config.h"
#include "i2a/bench/summary.h"
#include "i2a/bench/summary_report.h"
#include "i2a/core/error.h"

namespace i2a::bench {
namespace {

struct Found {
  Json record;
  std::string dir;
};

// the records of a shard folder; an unfinished last line is left out (and in the file)
std::vector<Json> ReadShard(const std::string& dir) {
  std::string path = ResultsPath(dir);
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError("--merge: '" + dir + "' holds no results.jsonl");
  }
  ResultsFile file = ReadResults(path);
  if (file.torn) {
    std::cerr << "note: " << path << " ends in an unfinished line (a run killed mid-write); "
              << "the merge leaves that episode out\n";
  }
  return std::move(file.records);
}

// the first field in which two records of one episode disagree
std::string FirstDifference(const Json& a, const Json& b) {
  for (const auto& [key, value] : a.items()) {
    if (!b.contains(key) || b[key] != value) return key;
  }
  return "fields";
}

// the configuration of the merged folder: the shards', which must agree but for the modality,
// with the modalities of every shard
Json MergeConfigs(const std::vector<std::string>& dirs, const std::vector<Json>& configs) {
  Json merged;
  std::string merged_from;
  std::set<std::string> modalities;
  for (size_t i = 0; i < dirs.size(); ++i) {
    if (configs[i].is_null()) continue;
    Json config = configs[i];
    Json modality = config["modality"];
    for (const Json& m : modality.is_array() ? modality : Json::array({modality})) {
      modalities.insert(m.get<std::string>());
    }
    config.erase("modality");
    if (merged.is_null()) {
      merged = config;
      merged_from = dirs[i];
    } else if (auto d = FindConfigDifference(merged, config)) {
      throw InputError("--merge: '" + merged_from + "' and '" + dirs[i] +
                       "' were run with different options: " +
                       d->Describe("'" + merged_from + "'", "'" + dirs[i] + "'"));
    }
  }
  if (merged.is_null()) return merged;
  merged["modality"] = modalities.size() == 1
                           ? Json(*modalities.begin())
                           : Json(std::vector<std::string>(modalities.begin(), modalities.end()));
  return merged;
}

// every episode once; agreeing duplicates counted, disagreeing ones refused
std::vector<Json> Deduplicate(const std::vector<std::vector<Json>>& shards,
                              const std::vector<std::string>& dirs, int* duplicates) {
  std::map<std::string, Found> by_key;
  for (size_t i = 0; i < shards.size(); ++i) {
    for (const Json& record : shards[i]) {
      std::string key = agent::EpisodeRecord::Key(record);
      auto [it, inserted] = by_key.emplace(key, Found{record, dirs[i]});
      if (inserted) continue;
      Json a = WithoutTimings(it->second.record), b = WithoutTimings(record);
      if (a != b) {
        throw InputError("--merge: episode " + key + " differs between '" + it->second.dir +
                         "' and '" + dirs[i] + "' (" + FirstDifference(a, b) + ")");
      }
      ++*duplicates;
    }
  }
  std::vector<Json> records;
  for (auto& [key, found] : by_key) records.push_back(std::move(found.record));
  auto order = [](const Json& r) {
    return std::make_tuple(r.at("task").get<std::string>(), r.at("level").get<std::string>(),
                           r.at("seed").get<uint64_t>(), r.at("modality").get<std::string>(),
                           r.at("planner").get<std::string>());
  };
  std::sort(records.begin(), records.end(),
            [&](const Json& a, const Json& b) { return order(a) < order(b); });
  return records;
}

bool SameFolder(const std::string& a, const std::string& b) {
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec);
}

// --out may be one of the shards (it is rewritten whole), but not a folder of other results
void CheckOut(const std::vector<std::string>& dirs, const std::string& out) {
  if (!std::filesystem::exists(ResultsPath(out))) return;
  for (const std::string& dir : dirs) {
    if (SameFolder(dir, out)) return;
  }
  throw InputError("--merge: '" + out + "' already holds a results.jsonl that is not among the " +
                   "folders to merge; give a new --out folder");
}

void WriteResults(const std::string& dir, const std::vector<Json>& records) {
  std::string text;
  for (const Json& r : records) text += r.dump() + "\n";
  ReplaceFile(ResultsPath(dir), text);
}

}  // namespace

Json WithoutTimings(const Json& record) {
  Json r = record;
  r.erase("timings_ms");
  if (r.contains("tries")) {
    for (Json& t : r["tries"]) t.erase("ms");
  }
  return r;
}

MergeReport MergeShards(const std::vector<std::string>& dirs, const std::string& out) {
  if (dirs.empty()) throw InputError("--merge: give the folders to merge");
  std::vector<std::vector<Json>> shards;
  std::vector<Json> configs;
  for (const std::string& dir : dirs) {
    shards.push_back(ReadShard(dir));
    configs.push_back(StoredConfig(dir, shards.back()));
  }
  Json config = MergeConfigs(dirs, configs);
  MergeReport report;
  std::vector<Json> records = Deduplicate(shards, dirs, &report.duplicates);
  CheckOut(dirs, out);
  MakeResultsFolder(out);

  WriteResults(out, records);
  if (!config.is_null()) WriteConfig(out, config);
  report.folders = static_cast<int>(dirs.size());
  report.episodes = static_cast<int>(records.size());
  report.summary = Summarize(records);
  WriteSummaries(out, report.summary, FindTraces(out, records));
  return report;
}

}  // namespace i2a::bench
