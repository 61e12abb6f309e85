#include "i2a/bench/merge.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "i2a/agent/episode_record.h"
#include "i2a/bench/bench_runner.h"
#include "i2a/core/error.h"

namespace i2a::bench {
namespace {

std::string FreshDir(const std::string& name) {
  std::string dir = testing::TempDir() + "/merge_test_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

std::vector<Json> Records(const std::string& dir) {
  std::ifstream in(dir + "/results.jsonl");
  std::vector<Json> out;
  for (std::string line; std::getline(in, line);) out.push_back(ParseJson(line, dir));
  return out;
}

// the records without their timings, by episode; fails the test on an episode found twice
std::map<std::string, Json> ByEpisode(const std::string& dir) {
  std::map<std::string, Json> out;
  for (const Json& r : Records(dir)) {
    EXPECT_TRUE(out.emplace(agent::EpisodeRecord::Key(r), WithoutTimings(r)).second)
        << "twice: " << agent::EpisodeRecord::Key(r);
  }
  return out;
}

BenchOptions Grid(const std::string& out) {
  BenchOptions b;
  b.tasks = {"visual_manipulation", "rotate"};
  b.levels = {"L1", "L2"};
  b.seeds = {0, 1, 2};
  b.out = out;
  b.episode.planner = "oracle";
  return b;
}

// the grid run as `count` shards into ROOT/shard-I
std::vector<std::string> RunShards(const std::string& root, int count) {
  std::vector<std::string> dirs;
  for (int i = 0; i < count; ++i) {
    BenchOptions b = Grid(root + "/shard-" + std::to_string(i));
    b.shard_index = i;
    b.shard_count = count;
    RunBench(b);
    dirs.push_back(b.out);
  }
  return dirs;
}

// the summary without its timings, which differ from run to run
Json Rates(Json summary) {
  summary.erase("timings_ms");
  return summary;
}

void ExpectRefused(const std::vector<std::string>& dirs, const std::string& out,
                   const std::vector<std::string>& mentions) {
  try {
    MergeShards(dirs, out);
    ADD_FAILURE() << "not refused";
  } catch (const InputError& e) {
    for (const std::string& m : mentions) {
      EXPECT_NE(std::string(e.what()).find(m), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(std::filesystem::exists(out + "/results.jsonl"));
}

TEST(Merge, ShardsMergeIntoTheUnshardedRun) {
  std::string root = FreshDir("shards");
  std::vector<std::string> dirs = RunShards(root, 3);
  BenchReport whole = RunBench(Grid(root + "/whole"));
  MergeReport merged = MergeShards(dirs, root + "/merged");
  EXPECT_EQ(merged.folders, 3);
  EXPECT_EQ(merged.episodes, 12);
  EXPECT_EQ(merged.duplicates, 0);
  EXPECT_EQ(ByEpisode(root + "/merged"), ByEpisode(root + "/whole"));
  EXPECT_EQ(Rates(merged.summary), Rates(whole.summary));
  for (const char* file : {"summary.json", "summary.md", "summary.png", "config.json"}) {
    EXPECT_TRUE(std::filesystem::exists(root + "/merged/" + file)) << file;
  }
  // sorted by task, level, seed
  std::vector<Json> records = Records(root + "/merged");
  EXPECT_EQ(records.front()["task"], "rotate");
  EXPECT_EQ(records.back()["task"], "visual_manipulation");
  EXPECT_EQ(records.back()["seed"], 2);
}

TEST(Merge, AnEpisodeInTwoFoldersIsKeptOnceWhenTheyAgree) {
  std::string root = FreshDir("twice");
  std::vector<std::string> dirs = RunShards(root, 2);
  // shard 0 run again elsewhere: the same records, other timings
  BenchOptions again = Grid(root + "/shard-0-again");
  again.shard_count = 2;
  RunBench(again);
  MergeReport m = MergeShards({dirs[0], dirs[1], again.out}, root + "/merged");
  EXPECT_EQ(m.episodes, 12);
  EXPECT_EQ(m.duplicates, 6);
  EXPECT_EQ(ByEpisode(root + "/merged").size(), 12u);
}

TEST(Merge, RecordsThatDisagreeAreRefusedNamingTheEpisodeAndFolders) {
  std::string root = FreshDir("conflict");
  std::vector<std::string> dirs = RunShards(root, 2);
  std::string copy = root + "/copy";
  std::filesystem::create_directories(copy);
  std::vector<Json> records = Records(dirs[1]);
  records[0]["success"] = false;
  records[0]["failure"] = "task: wrong container";
  {
    std::ofstream out(copy + "/results.jsonl");
    for (const Json& r : records) out << r.dump() << "\n";
  }
  ExpectRefused(
      {dirs[0], dirs[1], copy}, root + "/merged",
      {agent::EpisodeRecord::Key(records[0]), "'" + dirs[1] + "'", "'" + copy + "'", "(success)"});
}

TEST(Merge, FoldersOfOtherOptionsAreRefusedButModalitiesCombine) {
  std::string root = FreshDir("options");
  BenchOptions multi = Grid(root + "/multi");
  RunBench(multi);
  BenchOptions oracle_seg = Grid(root + "/oracle_seg");
  oracle_seg.episode.segmenter = "oracle";
  RunBench(oracle_seg);
  ExpectRefused({multi.out, oracle_seg.out}, root + "/merged1",
                {"different options", "segmenter \"classic\" in '" + multi.out + "'"});

  BenchOptions pointing = Grid(root + "/pointing");
  pointing.episode.modality = "pointing";
  RunBench(pointing);
  MergeReport m = MergeShards({multi.out, pointing.out}, root + "/merged2");
  EXPECT_EQ(m.episodes, 24);
  EXPECT_EQ(m.summary["by_modality"]["pointing"]["episodes"], 12);
  std::ifstream in(root + "/merged2/config.json");
  Json config = ParseJson(std::string(std::istreambuf_iterator<char>(in), {}), "config.json");
  EXPECT_EQ(config["modality"], (Json{"multi", "pointing"}));
}

TEST(Merge, AFolderWithoutResultsOrAnOutOfOtherResultsIsRefused) {
  std::string root = FreshDir("refused");
  std::vector<std::string> dirs = RunShards(root, 2);
  std::filesystem::create_directories(root + "/empty");
  ExpectRefused({dirs[0], root + "/empty"}, root + "/merged",
                {"'" + root + "/empty' holds no results.jsonl"});
  ExpectRefused({}, root + "/merged", {"give the folders"});
  // --out holding results that are not merged would lose them
  BenchOptions other = Grid(root + "/other");
  other.seeds = {7};
  RunBench(other);
  EXPECT_THROW(MergeShards(dirs, other.out), InputError);
  EXPECT_EQ(Records(other.out).size(), 4u);
  // --out among the folders is rewritten with everything
  EXPECT_EQ(MergeShards(dirs, dirs[0]).episodes, 12);
  EXPECT_EQ(Records(dirs[0]).size(), 12u);
}

TEST(Merge, AnUnfinishedLastLineOfAShardIsLeftOut) {
  std::string root = FreshDir("torn");
  std::vector<std::string> dirs = RunShards(root, 2);
  std::string path = dirs[1] + "/results.jsonl";
  std::uintmax_t size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size - 10);
  MergeReport m = MergeShards(dirs, root + "/merged");
  EXPECT_EQ(m.episodes, 11);
  EXPECT_EQ(std::filesystem::file_size(path), size - 10);  // the shard's file is left as it is
}

}  // namespace
}  // namespace i2a::bench
