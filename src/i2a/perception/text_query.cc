#include "i2a/perception/text_query.h"

#include <algorithm>
#include <map>

namespace i2a::perception {
namespace {

using Words = std::vector<std::string>;

// the query's words with pattern variants read as the catalogue's pattern words
Words Normalised(const std::string& text) {
  static const std::map<std::string, Words> kVariants = {{"stripes", {"stripe"}},
                                                         {"striped", {"stripe"}},
                                                         {"stripy", {"stripe"}},
                                                         {"dots", {"polka", "dot"}},
                                                         {"dotted", {"polka", "dot"}},
                                                         {"polkadot", {"polka", "dot"}},
                                                         {"dot", {"dot"}},
                                                         {"swirls", {"swirl"}},
                                                         {"swirly", {"swirl"}},
                                                         {"paisleys", {"paisley"}},
                                                         {"grey", {"gray"}}};
  Words out;
  for (const std::string& w : WordsOf(text)) {
    auto it = kVariants.find(w);
    const Words& add = it == kVariants.end() ? Words{w} : it->second;
    // "polka dots" / "polka dotted" read as one "polka dot"
    if (!out.empty() && out.back() == "polka" && add.size() == 2) {
      out.push_back("dot");
      continue;
    }
    out.insert(out.end(), add.begin(), add.end());
  }
  return out;
}

bool MatchesAt(const Words& text, size_t at, const Words& name) {
  if (name.empty() || at + name.size() > text.size()) return false;
  return std::equal(name.begin(), name.end(), text.begin() + static_cast<std::ptrdiff_t>(at));
}

// the first name (in text order) found in the words, the longest at its position; all names
// of that length and words there (a name may be listed once). Found words are blanked.
template <typename Entry>
std::vector<int> FirstLongestName(Words& text, const std::vector<Entry>& entries) {
  for (size_t at = 0; at < text.size(); ++at) {
    size_t longest = 0;
    std::vector<int> found;
    for (size_t i = 0; i < entries.size(); ++i) {
      const Words& name = entries[i].words;
      if (!MatchesAt(text, at, name) || name.size() < longest) continue;
      if (name.size() > longest) found.clear();
      longest = name.size();
      found.push_back(static_cast<int>(i));
    }
    if (!found.empty()) {
      std::fill_n(text.begin() + static_cast<std::ptrdiff_t>(at), longest, "");
      return found;
    }
  }
  return {};
}

bool Contains(const Words& words, const Words& part) {
  for (size_t at = 0; at + part.size() <= words.size(); ++at) {
    if (MatchesAt(words, at, part)) return true;
  }
  return false;
}

// the colour words, then the pattern words (each as its words), that the text says
std::vector<Words> SaidTextureWords(const Words& text, const Vocabulary& v, size_t& colours) {
  std::vector<Words> said;
  for (const std::string& colour : v.colours) {
    if (Contains(text, {colour})) said.push_back({colour});
  }
  colours = said.size();
  for (const std::string& pattern : v.patterns) {
    Words p = WordsOf(pattern);
    if (Contains(text, p)) said.push_back(p);
  }
  return said;
}

bool HasAll(const Words& name, const std::vector<Words>& said) {
  return std::all_of(said.begin(), said.end(), [&](const Words& w) { return Contains(name, w); });
}

// a partial description: the textures with every colour and pattern word the text says
std::vector<int> TexturesWithWords(const Words& text, const Vocabulary& v) {
  size_t colours = 0;
  std::vector<Words> said = SaidTextureWords(text, v, colours);
  bool any_pattern = said.size() > colours;
  if (said.empty()) return {};
  std::vector<int> found;
  for (size_t i = 0; i < v.textures.size(); ++i) {
    const Words& name = v.textures[i].words;
    if (!any_pattern && colours == 1 && name.size() > 1) continue;  // "red" alone: the colour
    if (name[0] == "dark" && !Contains(text, {"dark"})) continue;
    if (HasAll(name, said)) found.push_back(static_cast<int>(i));
  }
  return found;
}

template <typename T>
bool Has(const std::vector<T>& items, const T& item) {
  return std::find(items.begin(), items.end(), item) != items.end();
}

// the family of a kind the classifier may confuse within: every letter is a letter, every block
// (block, shorter block, small block, L-shaped block) a block; other kinds are their own
std::string KindFamily(const Words& kind) {
  if (kind.front() == "letter") return "letter";
  if (kind.back() == "block") return "block";
  std::string name;
  for (const std::string& w : kind) name += w + " ";
  return name;
}

}  // namespace

TextQuery ParseTextQuery(const std::string& text, const Vocabulary& v) {
  Words words = Normalised(text);
  TextQuery q;
  q.kinds = FirstLongestName(words, v.kinds);
  std::vector<int> described = TexturesWithWords(words, v);
  q.textures = FirstLongestName(words, v.textures);
  // a name found in full that the whole description does not allow was only part of it
  // ("blue" in "blue and yellow stripes"): the description wins
  auto allowed = [&](int i) {
    return std::find(described.begin(), described.end(), i) != described.end();
  };
  if (!described.empty() && std::none_of(q.textures.begin(), q.textures.end(), allowed)) {
    q.textures = described;
  }
  size_t colours = 0;
  for (const Words& w : SaidTextureWords(Normalised(text), v, colours)) {
    q.texture_words.insert(q.texture_words.end(), w.begin(), w.end());
  }
  return q;
}

bool TextureAgrees(const TextQuery& q, const Vocabulary& v, int texture) {
  return q.textures.empty() || Has(q.textures, texture) ||
         (!q.texture_words.empty() &&
          std::all_of(q.texture_words.begin(), q.texture_words.end(), [&](const std::string& w) {
            return Contains(v.textures[texture].words, {w});
          }));
}

bool SharesAColour(const TextQuery& q, const Vocabulary& v, int texture) {
  return std::any_of(q.texture_words.begin(), q.texture_words.end(), [&](const std::string& w) {
    return Has(v.colours, w) && Contains(v.textures[texture].words, {w});
  });
}

bool KindAgrees(const TextQuery& q, const Vocabulary& v, int kind) {
  return q.kinds.empty() || Has(q.kinds, kind) ||
         std::any_of(q.kinds.begin(), q.kinds.end(), [&](int k) {
           return KindFamily(v.kinds[k].words) == KindFamily(v.kinds[kind].words);
         });
}

bool AgreesWith(const TextQuery& q, const Vocabulary& v, int texture, int kind) {
  return TextureAgrees(q, v, texture) && KindAgrees(q, v, kind);
}

}  // namespace i2a::perception
