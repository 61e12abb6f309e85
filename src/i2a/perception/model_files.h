// The files and device of the weight-backed backends (`--segmenter sam`, `--retriever clip`):
// what the command line gives and MakeSegmenter / MakeRetriever hand to them.
#pragma once

#include <string>

namespace i2a::perception {

struct ModelFiles {
  std::string clip_model;   // a CLIP TorchScript archive (--clip-model)
  std::string clip_vocab;   // its byte-pair merges, bpe_simple_vocab_16e6.txt(.gz) (--clip-vocab)
  std::string sam_encoder;  // SAM's image encoder, from scripts/export_sam.py (--sam-encoder)
  std::string sam_decoder;  // SAM's prompt decoder, from the same (--sam-decoder)
  std::string device = "cpu";  // cpu or cuda (--device)
};

// the files the chosen backends read (the others emptied): what a run's configuration records
inline ModelFiles UsedModelFiles(const std::string& segmenter, const std::string& retriever,
                                 ModelFiles files) {
  if (segmenter != "sam") files.sam_encoder = files.sam_decoder = "";
  if (retriever != "clip") files.clip_model = files.clip_vocab = "";
  return files;
}

}  // namespace i2a::perception
