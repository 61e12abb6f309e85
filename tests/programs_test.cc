// The program corpus: programs in the styles language models write, run by the sandboxed
// interpreter against the Instruct2Act API on real episodes, seen through the default perception
// (classic segmentation, features retrieval) as an agent sees them.
//
// Each tests/programs/*.py opens with header comments:
//   # task: rotate              the task it is written for
//   # seeds: 0-4                the seeds it runs on (default 0-4)
//   # floor: 9                  optional: how many of them it must succeed on (default all), the
//                               rate measured on a range taken whole rather than seeds picked
//                               around its failures
//   # modality: text            optional, default multi
//   # level: L4                 optional, default L1 (for a task L1 lacks)
//   # expect: line 7: NameError: name 'Foo' is not defined
//                               a broken program: the episode's failure must be exactly
//                               "script: " + this, on the first seed
// A program is written for one instruction, so the words an instruction fills in are marked
// <<angle>>, <<dragged_texture>>, <<base_texture>> (the task's word slots) and
// <<dragged_obj>> (a placeholder's description, for pure-language programs); the test writes
// them in for each seed, as a model reading that seed's instruction would.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "i2a/agent/episode_runner.h"
#include "i2a/bench/bench_runner.h"
#include "i2a/tasks/task.h"

namespace i2a {
namespace {

struct Program {
  std::string name, path, text, task, modality = "multi", expect, level = "L1";
  std::vector<uint64_t> seeds = {0, 1, 2, 3, 4};
  size_t floor = 0;  // successes it needs; every seed when 0
};

std::string HeaderValue(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  std::string prefix = "# " + key + ": ";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
  }
  return "";
}

std::vector<Program> LoadCorpus() {
  std::vector<Program> corpus;
  for (const auto& entry : std::filesystem::directory_iterator(I2A_PROGRAMS_DIR)) {
    if (entry.path().extension() != ".py") continue;
    Program p;
    p.name = entry.path().stem().string();
    p.path = entry.path().string();
    std::ifstream in(p.path);
    std::stringstream s;
    s << in.rdbuf();
    p.text = s.str();
    p.task = HeaderValue(p.text, "task");
    p.expect = HeaderValue(p.text, "expect");
    if (std::string m = HeaderValue(p.text, "modality"); !m.empty()) p.modality = m;
    if (std::string l = HeaderValue(p.text, "level"); !l.empty()) p.level = l;
    if (std::string seeds = HeaderValue(p.text, "seeds"); !seeds.empty()) {
      p.seeds = bench::ParseSeeds(seeds);
    }
    if (std::string floor = HeaderValue(p.text, "floor"); !floor.empty()) {
      p.floor = std::stoul(floor);
    }
    corpus.push_back(p);
  }
  std::sort(corpus.begin(), corpus.end(),
            [](const Program& a, const Program& b) { return a.name < b.name; });
  return corpus;
}

void ReplaceAll(std::string& text, const std::string& token, const std::string& with) {
  for (size_t at = text.find(token); at != std::string::npos; at = text.find(token, at)) {
    text.replace(at, token.size(), with);
    at += with.size();
  }
}

// the program as written for this seed's instruction
std::string ForEpisode(const Program& p, uint64_t seed) {
  tasks::EpisodeSpec spec = tasks::FindTask(p.task).Sample(assets::ParseLevel(p.level), seed);
  std::string text = p.text;
  for (const auto& [slot, word] : spec.words) ReplaceAll(text, "<<" + slot + ">>", word);
  for (const tasks::Placeholder& ph : spec.placeholders) {
    ReplaceAll(text, "<<" + ph.name + ">>", ph.description);
  }
  return text;
}

agent::EpisodeRecord RunProgram(const Program& p, uint64_t seed) {
  std::string file = testing::TempDir() + "/program_" + p.name + "_" + std::to_string(seed) + ".py";
  std::ofstream(file) << ForEpisode(p, seed);
  agent::EpisodeOptions o;
  o.task = p.task;
  o.seed = seed;
  o.level = p.level;
  o.modality = p.modality;
  o.program_file = file;
  return agent::RunEpisode(o);
}

// gtest prints a failing parameter with this
void PrintTo(const Program& p, std::ostream* out) { *out << p.path; }

class Corpus : public testing::TestWithParam<Program> {};

TEST_P(Corpus, RunsAsExpected) {
  const Program& p = GetParam();
  ASSERT_FALSE(p.task.empty()) << p.path << " has no '# task:' line";
  if (!p.expect.empty()) {
    agent::EpisodeRecord r = RunProgram(p, p.seeds.front());
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.failure.value_or(""), "script: " + p.expect);
    return;
  }
  size_t successes = 0;
  std::string failures;
  for (uint64_t seed : p.seeds) {
    agent::EpisodeRecord r = RunProgram(p, seed);
    successes += r.success;
    if (!r.success) failures += " seed " + std::to_string(seed) + ": " + r.failure.value_or("");
  }
  size_t needed = p.floor > 0 ? p.floor : p.seeds.size();
  EXPECT_GE(successes, needed) << p.name << " failed" << failures;
}

INSTANTIATE_TEST_SUITE_P(Programs, Corpus, testing::ValuesIn(LoadCorpus()),
                         [](const testing::TestParamInfo<Program>& info) {
                           return info.param.name;
                         });

TEST(CorpusShape, EnoughProgramsOfEveryKind) {
  std::vector<Program> corpus = LoadCorpus();
  int broken = 0;
  std::set<std::string> tasks;
  for (const Program& p : corpus) {
    broken += !p.expect.empty();
    if (p.expect.empty()) tasks.insert(p.task);
  }
  EXPECT_GE(corpus.size(), 40u);
  EXPECT_GE(broken, 15);
  // the six tasks of the paper and 09, 10, 11, 14, 15, 16
  EXPECT_GE(tasks.size(), 12u);
}

}  // namespace
}  // namespace i2a
