// Runs the held-out paraphrases (tests/reader/heldout.tsv) with the defaults and says how many
// were carried out and how many refused before any action, row by row and in all. A
// measurement, not a test: the list is never tuned on (tests/reader/README.md).
//   build/i2a_reader_heldout tests/reader/heldout.tsv
#include <fstream>
#include <iostream>
#include <sstream>

#include "i2a/agent/episode_runner.h"
#include "i2a/tasks/task.h"

namespace {

using namespace i2a;

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string field; std::getline(s, field, '\t');) out.push_back(field);
  return out;
}

// `text` with each <<slot>> replaced by the episode's word (placeholder descriptions, words)
std::string Fill(std::string text, const tasks::EpisodeSpec& spec) {
  std::vector<std::pair<std::string, std::string>> words = spec.words;
  for (const tasks::Placeholder& p : spec.placeholders) words.push_back({p.name, p.description});
  for (const auto& [slot, word] : words) {
    std::string token = "<<" + slot + ">>";
    for (size_t at = text.find(token); at != std::string::npos; at = text.find(token)) {
      text.replace(at, token.size(), word);
    }
  }
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "error: usage: i2a_reader_heldout FILE.tsv\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << "error: cannot read '" << argv[1] << "'\n";
    return 2;
  }
  int run = 0, carried = 0, refuse = 0, refused = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f = Split(line);
    if (f.size() != 6) {
      std::cerr << "error: a row needs 6 tab-separated fields: " << line << "\n";
      return 2;
    }
    uint64_t seed = std::stoull(f[4]);
    tasks::EpisodeSpec spec = tasks::FindTask(f[1]).Sample(assets::ParseLevel(f[2]), seed);
    agent::EpisodeOptions o{.task = f[1], .level = f[2], .seed = seed, .modality = f[3]};
    o.instruction = Fill(f[5], spec);
    agent::EpisodeRecord r = agent::RunEpisode(o);
    bool ok;
    if (f[0] == "run") {
      ok = r.success;
      ++run;
      carried += ok;
    } else {
      // refused before any action: by the reader (no program), or by the program's first look
      // at the table ("no object on the table looks like ..."), with nothing moved
      ok = !r.success && r.steps == 0;
      ++refuse;
      refused += ok;
    }
    std::cout << (ok ? "ok   " : "FAIL ") << f[0] << " " << f[1] << " | " << o.instruction
              << (ok ? "" : " | " + r.failure.value_or("(succeeded)")) << "\n";
  }
  std::cout << "carried out: " << carried << " / " << run
            << "\nrefused before any action: " << refused << " / " << refuse << "\n";
  return 0;
}
