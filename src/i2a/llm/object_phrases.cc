#include "i2a/llm/object_phrases.h"

#include <set>

#include "i2a/llm/frames.h"
#include "i2a/llm/lexicon.h"

namespace i2a::llm {

ObjectRef ObjectReader::Read(size_t from, size_t to, const std::string& role) {
  for (size_t i = from; i < to; ++i) {
    if (t_[i].kind == Token::Kind::kPlaceholder) return {ObjectRef::Kind::kPlaceholder, t_[i].text};
  }
  for (size_t i = from; i < to; ++i) {
    if (IsWordOf(t_[i], lexicon::kPointingWords) ||
        (t_[i].Is("it") && next_click_ == 0 && clicks_ > 0)) {
      if (next_click_ >= clicks_) {
        // without clicks, "that" may be no pointing at all ("so that it ends up in ..."):
        // the frames may read it
        std::string why = "it points at more objects than the user clicked (" +
                          std::to_string(clicks_) + (clicks_ == 1 ? " click)" : " clicks)");
        if (clicks_ == 0) CannotRead(why);
        Refuse(why);
      }
      return {ObjectRef::Kind::kClick, "", next_click_++};
    }
  }
  std::string words = Description(from, to);
  if (words.empty()) CannotRead("it does not say which object is the " + RoleName(role));
  return {ObjectRef::Kind::kText, "the " + words};
}

void ObjectReader::CheckEveryClickUsed() const {
  if (next_click_ != clicks_) {
    Refuse("it points at " + std::to_string(next_click_) + " objects but the user clicked " +
           std::to_string(clicks_) + " points");
  }
}

std::string ObjectReader::RoleName(const std::string& role) {
  return role == "dragged_obj" ? "one to move" : "target";
}

std::string ObjectReader::Description(size_t from, size_t to) const {
  RefuseUnknownThings(t_, from, to, /*phrase=*/true);
  static const std::set<std::string> kDrop = {"the", "a",      "an",        "please", "now",
                                              "up",  "kindly", "carefully", "gently", "one"};
  std::string out;
  bool named = false;
  for (size_t i = from; i < to; ++i) {
    const Token& x = t_[i];
    // "letter a" is a shape, not an article
    bool letter_name = i > from && t_[i - 1].Is("letter");
    if (x.kind != Token::Kind::kWord || (kDrop.count(x.text) && !letter_name)) continue;
    named |= CatalogueWords().count(x.text) > 0;
    out += (out.empty() ? "" : " ") + x.text;
  }
  return named ? out : "";
}

std::optional<size_t> PutPreposition(const Tokens& t, size_t from, size_t to) {
  for (size_t i = from; i < to; ++i) {
    if (!IsWordOf(t[i], lexicon::kPrepositions)) continue;
    size_t k = i + 1;
    if (k < to && t[k].Is("the")) ++k;
    bool before_scene = k < to && t[k].kind == Token::Kind::kPlaceholder &&
                        t[k].text.find("scene") != std::string::npos;
    if (!before_scene) return i;
  }
  return std::nullopt;
}

size_t PhraseEnd(const Tokens& t, size_t from, size_t to) {
  for (size_t i = from; i + 1 < to; ++i) {
    if (t[i].Is("and") && (IsWordOf(t[i + 1], lexicon::kPutVerbs) || t[i + 1].Is("it"))) return i;
  }
  return to;
}

size_t SkipJoiners(const Tokens& t, size_t from, size_t to) {
  while (from < to &&
         (t[from].kind == Token::Kind::kPunct || t[from].Is("and") ||
          IsWordOf(t[from], lexicon::kThenWords) || IsWordOf(t[from], lexicon::kPutVerbs) ||
          IsWordOf(t[from], lexicon::kPrepositions) || t[from].Is("it") || t[from].Is("by") ||
          t[from].Is("that") || t[from].Is("finally"))) {
    if (t[from].Is("that") && from + 1 < to && t[from + 1].Is("one")) break;
    ++from;
  }
  return from;
}

std::vector<TokenSpan> PlacePhrases(const Tokens& t, size_t from, size_t to) {
  std::vector<TokenSpan> out;
  size_t start = from;
  for (size_t i = from; i <= to; ++i) {
    if (i < to && !IsWordOf(t[i], lexicon::kThenWords) && !t[i].Is("finally")) continue;
    size_t end = i;
    while (end > start && (t[end - 1].IsPunct(',') || t[end - 1].Is("and"))) --end;
    if (end > start) out.push_back({start, end});
    start = i + 1;
  }
  return out;
}

}  // namespace i2a::llm
