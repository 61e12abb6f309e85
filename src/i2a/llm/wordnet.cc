#include "i2a/llm/wordnet.h"

#include <wn.h>

#include <map>
#include <mutex>
#include <tuple>

namespace i2a::llm::wordnet {
namespace {

// WordNet's C library keeps its state (open files, result buffers) in globals
std::mutex& Lock() {
  static std::mutex m;
  return m;
}

// opened on first use, once; called with the lock held
bool Open() {
  static const bool opened = wninit() == 0;
  return opened;
}

int Part(Pos pos) {
  switch (pos) {
    case Pos::kNoun:
      return NOUN;
    case Pos::kVerb:
      return VERB;
    case Pos::kAdjective:
      return ADJ;
    case Pos::kAdverb:
      return ADV;
  }
  return NOUN;
}

// WordNet's words join their parts with '_' ("take_hold_of"); the reader's with spaces
std::string Words(const char* w) {
  std::string out = w;
  for (char& c : out) {
    if (c == '_') c = ' ';
  }
  return out;
}

std::vector<std::string> SynsetWords(SynsetPtr s) {
  std::vector<std::string> out;
  for (int i = 0; i < s->wcount; ++i) out.push_back(Words(s->words[i]));
  return out;
}

// WordNet's words join their parts with '_'
std::string Underscored(std::string words) {
  for (char& c : words) {
    if (c == ' ') c = '_';
  }
  return words;
}

// the hypernym chain under `s` (findtheinfo_ds's ptrlist, one level each), nearest first
void AddHypernyms(SynsetPtr s, int depth, int max_depth, Sense& sense) {
  for (SynsetPtr h = s; h && depth <= max_depth; h = h->nextss) {
    if (static_cast<int>(sense.levels.size()) <= depth) sense.levels.resize(depth + 1);
    for (const std::string& w : SynsetWords(h)) sense.levels[depth].push_back(w);
    AddHypernyms(h->ptrlist, depth + 1, max_depth, sense);
  }
}

}  // namespace

bool Available() {
  std::lock_guard<std::mutex> hold(Lock());
  return Open();
}

std::string BaseForm(const std::string& word, Pos pos) {
  static std::map<std::pair<std::string, Pos>, std::string> known;
  std::lock_guard<std::mutex> hold(Lock());
  auto key = std::pair{word, pos};
  if (auto it = known.find(key); it != known.end()) return it->second;
  std::string out;
  if (Open() && !word.empty()) {
    std::string buffer = word;
    if (char* base = morphstr(buffer.data(), Part(pos))) {
      out = base;
    } else if (in_wn(buffer.data(), Part(pos))) {
      out = word;
    }
  }
  return known[key] = out;
}

std::vector<Sense> VerbSenses(const std::string& base, int max_senses, int max_depth) {
  static std::map<std::tuple<std::string, int, int>, std::vector<Sense>> known;
  std::lock_guard<std::mutex> hold(Lock());
  auto key = std::tuple{base, max_senses, max_depth};
  if (auto it = known.find(key); it != known.end()) return it->second;
  std::vector<Sense> out;
  if (Open() && !base.empty()) {
    std::string buffer = Underscored(base);
    SynsetPtr found = findtheinfo_ds(buffer.data(), VERB, -HYPERPTR, ALLSENSES);
    for (SynsetPtr s = found; s && static_cast<int>(out.size()) < max_senses; s = s->nextss) {
      Sense sense = {lexfiles[s->fnum], {SynsetWords(s)}};
      AddHypernyms(s->ptrlist, 1, max_depth, sense);
      out.push_back(sense);
    }
    if (found) free_syns(found);
  }
  return known[key] = out;
}

std::string VerbKind(const std::string& base) {
  std::vector<Sense> first = VerbSenses(base, 1, 0);
  return first.empty() ? "" : first[0].kind;
}

std::string NounKind(const std::string& base) {
  static std::map<std::string, std::string> known;
  std::lock_guard<std::mutex> hold(Lock());
  if (auto it = known.find(base); it != known.end()) return it->second;
  std::string out;
  if (Open() && !base.empty()) {
    std::string buffer = Underscored(base);
    if (SynsetPtr found = findtheinfo_ds(buffer.data(), NOUN, -HYPERPTR, ALLSENSES)) {
      out = lexfiles[found->fnum];
      free_syns(found);
    }
  }
  return known[base] = out;
}

}  // namespace i2a::llm::wordnet
