// CLIP's byte-pair tokenizer (openai/CLIP's simple_tokenizer), for the clip retriever's text
// queries. The vocabulary is the merges file shipped with the weights
// (bpe_simple_vocab_16e6.txt, gzip or plain): a header line, then one merge per line. Text is
// cleaned as CLIP cleans it without ftfy (HTML entities decoded twice; runs of whitespace made
// one space, ends trimmed), lowercased, split by CLIP's pattern (<|startoftext|>,
// <|endoftext|>, the contractions 's 't 're 've 'm 'll 'd, runs of letters, single digits, runs of
// other non-space characters), each piece's UTF-8 bytes mapped to printable characters and
// merged by rank. Encode wraps the tokens in <|startoftext|> ... <|endoftext|> and cuts them to
// the model's context (the last kept token becomes <|endoftext|>).
//
//   perception::ClipTokenizer t = perception::ClipTokenizer::Load("bpe_simple_vocab_16e6.txt.gz");
//   std::vector<int64_t> ids = t.Encode("the red heart", 77);   // 77 ids, zero-padded
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace i2a::perception {

class ClipTokenizer {
 public:
  // throws InputError when the file cannot be read or holds no merges
  static ClipTokenizer Load(const std::string& path);
  // from the file's text (lines: a header, then "first second" merges)
  static ClipTokenizer FromMerges(const std::string& text);

  // ids in all (the model's vocab_size): 512 byte symbols, one per merge, the two markers
  int vocab_size() const { return vocab_size_; }
  // the ids of `text`'s tokens, without start and end markers
  std::vector<int64_t> Tokens(const std::string& text) const;
  // <|startoftext|> tokens <|endoftext|>, cut and zero-padded to `context` ids
  std::vector<int64_t> Encode(const std::string& text, int context) const;

 private:
  std::vector<std::string> Bpe(const std::string& piece) const;

  std::unordered_map<std::string, int64_t> encoder_;
  std::map<std::pair<std::string, std::string>, int> ranks_;
  int64_t start_ = 0, end_ = 0;
  int vocab_size_ = 0;
};

// CLIP's text cleaning: HTML entities decoded twice, whitespace runs made one space, trimmed,
// lowercased
std::string CleanClipText(const std::string& text);

// CLIP's pattern applied to cleaned text: the pieces, in order
std::vector<std::string> SplitClipText(const std::string& text);

}  // namespace i2a::perception
