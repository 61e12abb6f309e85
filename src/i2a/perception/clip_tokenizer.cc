#include "i2a/perception/clip_tokenizer.h"

#include <unicode/locid.h>
#include <unicode/uchar.h>
#include <unicode/unistr.h>
#include <zlib.h>

#include <climits>
#include <set>

#include "i2a/core/error.h"

namespace i2a::perception {
namespace {

// openai/CLIP keeps this many merges of its vocabulary file (49152 ids in all)
constexpr int kMaxMerges = 49152 - 256 - 2;
const std::string kStart = "<|startoftext|>", kEnd = "<|endoftext|>";
// the merges file is small (1.3 MB plain); a larger one is not a vocabulary
constexpr size_t kMaxFileBytes = 64u << 20;

std::string Utf8(UChar32 c) {
  std::string s;
  icu::UnicodeString(c).toUTF8String(s);
  return s;
}

// CLIP's bytes_to_unicode: every byte as a printable character, the printable Latin-1 bytes as
// themselves and the rest shifted past 255, in CLIP's order
std::vector<std::pair<int, std::string>> ByteCharacters() {
  std::vector<int> bytes;
  for (int b = '!'; b <= '~'; ++b) bytes.push_back(b);
  for (int b = 0xA1; b <= 0xAC; ++b) bytes.push_back(b);
  for (int b = 0xAE; b <= 0xFF; ++b) bytes.push_back(b);
  std::set<int> printable(bytes.begin(), bytes.end());
  std::vector<std::pair<int, std::string>> out;
  for (int b : bytes) out.push_back({b, Utf8(b)});
  int n = 0;
  for (int b = 0; b < 256; ++b) {
    if (!printable.count(b)) out.push_back({b, Utf8(256 + n++)});
  }
  return out;
}

const std::vector<std::string>& ByteEncoder() {
  static const std::vector<std::string> table = [] {
    std::vector<std::string> t(256);
    for (const auto& [b, s] : ByteCharacters()) t[b] = s;
    return t;
  }();
  return table;
}

// Python's str.isspace: Unicode white space plus the four information separators
bool IsSpace(UChar32 c) { return u_isUWhiteSpace(c) || (c >= 0x1C && c <= 0x1F); }
bool IsLetter(UChar32 c) { return U_GET_GC_MASK(c) & U_GC_L_MASK; }
bool IsNumber(UChar32 c) { return U_GET_GC_MASK(c) & U_GC_N_MASK; }

std::vector<UChar32> CodePoints(const std::string& text) {
  icu::UnicodeString u = icu::UnicodeString::fromUTF8(text);
  std::vector<UChar32> out;
  for (int32_t i = 0; i < u.length(); i = u.moveIndex32(i, 1)) out.push_back(u.char32At(i));
  return out;
}

std::string FromCodePoints(const std::vector<UChar32>& cps, size_t from, size_t to) {
  std::string s;
  for (size_t i = from; i < to; ++i) s += Utf8(cps[i]);
  return s;
}

// the character an HTML character reference names, or -1 (numeric references and the common
// named ones; as Python's html.unescape, a bad code point becomes U+FFFD)
UChar32 NamedEntity(const std::string& name) {
  static const std::map<std::string, UChar32> named = {
      {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}, {"nbsp", 0xA0}};
  auto it = named.find(name);
  return it == named.end() ? -1 : it->second;
}

// the reference starting at text[i] == '&': its character and length, or length 0
std::pair<UChar32, size_t> Entity(const std::string& text, size_t i) {
  size_t semi = text.find(';', i);
  if (i + 1 < text.size() && text[i + 1] == '#') {
    bool hex = i + 2 < text.size() && (text[i + 2] == 'x' || text[i + 2] == 'X');
    size_t start = i + 2 + (hex ? 1 : 0), end = start;
    while (end < text.size() && end - start < 12 &&
           (hex ? std::isxdigit(static_cast<unsigned char>(text[end]))
                : std::isdigit(static_cast<unsigned char>(text[end])))) {
      ++end;
    }
    if (end == start) return {0, 0};
    long long v = std::stoll(text.substr(start, end - start), nullptr, hex ? 16 : 10);
    bool bad = v == 0 || v > 0x10FFFF || (v >= 0xD800 && v <= 0xDFFF);
    size_t length = end - i + (end < text.size() && text[end] == ';' ? 1 : 0);
    return {bad ? 0xFFFD : static_cast<UChar32>(v), length};
  }
  if (semi == std::string::npos || semi - i > 33) return {0, 0};
  UChar32 c = NamedEntity(text.substr(i + 1, semi - i - 1));
  return c < 0 ? std::pair<UChar32, size_t>{0, 0} : std::pair<UChar32, size_t>{c, semi - i + 1};
}

std::string UnescapeHtml(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size();) {
    if (text[i] == '&') {
      auto [c, length] = Entity(text, i);
      if (length) {
        out += Utf8(c);
        i += length;
        continue;
      }
    }
    out += text[i++];
  }
  return out;
}

std::string CollapseWhitespace(const std::string& text) {
  std::vector<UChar32> cps = CodePoints(text);
  std::string out;
  bool pending = false;
  for (UChar32 c : cps) {
    if (IsSpace(c)) {
      pending = !out.empty();
      continue;
    }
    if (pending) out += ' ';
    pending = false;
    out += Utf8(c);
  }
  return out;
}

std::string ReadVocabulary(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");  // reads plain files as they are
  if (!f) throw InputError("--clip-vocab '" + path + "' cannot be read");
  std::string text;
  char buffer[1 << 16];
  int n;
  while ((n = gzread(f, buffer, sizeof buffer)) > 0 && text.size() < kMaxFileBytes) {
    text.append(buffer, n);
  }
  int error = 0;
  bool bad = n < 0 || (gzerror(f, &error), error != Z_OK && error != Z_STREAM_END);
  gzclose(f);
  if (bad) throw InputError("--clip-vocab '" + path + "' is not a readable gzip or text file");
  return text;
}

}  // namespace

std::string CleanClipText(const std::string& text) {
  std::string s = CollapseWhitespace(UnescapeHtml(UnescapeHtml(text)));
  std::string lower;
  icu::UnicodeString::fromUTF8(s).toLower(icu::Locale::getRoot()).toUTF8String(lower);
  return lower;
}

std::vector<std::string> SplitClipText(const std::string& text) {
  static const std::vector<std::string> kContractions = {"'s", "'t", "'re", "'ve", "'m", "'ll", "'d"};
  std::vector<UChar32> cps = CodePoints(text);
  std::vector<std::string> out;
  auto at = [&](size_t i, const std::string& literal) {
    std::vector<UChar32> l = CodePoints(literal);
    if (i + l.size() > cps.size()) return false;
    return std::equal(l.begin(), l.end(), cps.begin() + i);
  };
  for (size_t i = 0; i < cps.size();) {
    size_t j = i;
    for (const std::string& literal : {kStart, kEnd}) {
      if (j == i && at(i, literal)) j = i + CodePoints(literal).size();
    }
    for (const std::string& c : kContractions) {
      if (j == i && at(i, c)) j = i + CodePoints(c).size();
    }
    if (j == i && IsLetter(cps[i])) {
      while (j < cps.size() && IsLetter(cps[j])) ++j;
    } else if (j == i && IsNumber(cps[i])) {
      j = i + 1;
    } else if (j == i && !IsSpace(cps[i])) {
      while (j < cps.size() && !IsSpace(cps[j]) && !IsLetter(cps[j]) && !IsNumber(cps[j])) ++j;
    }
    if (j == i) {
      ++i;  // white space between pieces
      continue;
    }
    out.push_back(FromCodePoints(cps, i, j));
    i = j;
  }
  return out;
}

ClipTokenizer ClipTokenizer::Load(const std::string& path) {
  try {
    return FromMerges(ReadVocabulary(path));
  } catch (const InputError& e) {
    std::string what = e.what();
    throw InputError(what.rfind("--clip-vocab", 0) == 0 ? what
                                                        : "--clip-vocab '" + path + "': " + what);
  }
}

ClipTokenizer ClipTokenizer::FromMerges(const std::string& text) {
  ClipTokenizer t;
  std::vector<std::string> vocab;
  for (const auto& [b, s] : ByteCharacters()) vocab.push_back(s);
  for (size_t i = 0, n = vocab.size(); i < n; ++i) vocab.push_back(vocab[i] + "</w>");
  size_t line_start = text.find('\n');  // the first line is a header
  int merges = 0;
  while (line_start != std::string::npos && merges < kMaxMerges) {
    size_t line_end = text.find('\n', line_start + 1);
    std::string line = text.substr(line_start + 1, line_end == std::string::npos
                                                       ? std::string::npos
                                                       : line_end - line_start - 1);
    line_start = line_end;
    if (line.empty()) continue;
    size_t space = line.find(' ');
    if (space == std::string::npos || space == 0 || space + 1 >= line.size() ||
        line.find(' ', space + 1) != std::string::npos) {
      throw InputError("not a CLIP merges file: line " + std::to_string(merges + 2) +
                       " is not two symbols ('" + line.substr(0, 40) + "')");
    }
    std::pair<std::string, std::string> pair{line.substr(0, space), line.substr(space + 1)};
    t.ranks_[pair] = merges++;  // a repeated merge takes its last rank, as in CLIP
    vocab.push_back(pair.first + pair.second);
  }
  if (merges == 0) throw InputError("not a CLIP merges file: it holds no merges");
  vocab.push_back(kStart);
  vocab.push_back(kEnd);
  for (size_t i = 0; i < vocab.size(); ++i) t.encoder_[vocab[i]] = static_cast<int64_t>(i);
  t.vocab_size_ = static_cast<int>(vocab.size());
  t.start_ = t.encoder_.at(kStart);
  t.end_ = t.encoder_.at(kEnd);
  return t;
}

std::vector<std::string> ClipTokenizer::Bpe(const std::string& piece) const {
  if (piece == kStart || piece == kEnd) return {piece};
  std::vector<UChar32> cps = CodePoints(piece);
  std::vector<std::string> word;
  for (UChar32 c : cps) word.push_back(Utf8(c));
  word.back() += "</w>";
  while (word.size() > 1) {
    // the pair of neighbours with the lowest rank
    int best = INT_MAX;
    std::pair<std::string, std::string> bigram;
    for (size_t i = 0; i + 1 < word.size(); ++i) {
      auto it = ranks_.find({word[i], word[i + 1]});
      if (it != ranks_.end() && it->second < best) {
        best = it->second;
        bigram = it->first;
      }
    }
    if (best == INT_MAX) break;
    std::vector<std::string> merged;
    for (size_t i = 0; i < word.size();) {
      if (i + 1 < word.size() && word[i] == bigram.first && word[i + 1] == bigram.second) {
        merged.push_back(word[i] + word[i + 1]);
        i += 2;
      } else {
        merged.push_back(word[i++]);
      }
    }
    word = std::move(merged);
  }
  return word;
}

std::vector<int64_t> ClipTokenizer::Tokens(const std::string& text) const {
  std::vector<int64_t> ids;
  for (const std::string& piece : SplitClipText(CleanClipText(text))) {
    std::string mapped;
    for (unsigned char b : piece) mapped += ByteEncoder()[b];
    for (const std::string& symbol : Bpe(mapped)) {
      auto it = encoder_.find(symbol);
      if (it == encoder_.end()) throw InputError("the CLIP vocabulary has no token '" + symbol + "'");
      ids.push_back(it->second);
    }
  }
  return ids;
}

std::vector<int64_t> ClipTokenizer::Encode(const std::string& text, int context) const {
  std::vector<int64_t> ids = {start_};
  for (int64_t id : Tokens(text)) ids.push_back(id);
  ids.push_back(end_);
  if (static_cast<int>(ids.size()) > context) {
    ids.resize(context);
    ids.back() = end_;
  }
  ids.resize(context, 0);
  return ids;
}

}  // namespace i2a::perception
