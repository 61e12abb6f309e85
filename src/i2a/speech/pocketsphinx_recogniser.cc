#include "i2a/speech/pocketsphinx_recogniser.h"

#include <pocketsphinx.h>
#include <sphinxbase/err.h>
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <vector>

#include "i2a/core/timer.h"
#include "i2a/speech/pronunciation.h"

namespace i2a::speech {
namespace {

// the decoder's pruning: its defaults, then the wider beams of the second pass
struct Beams {
  const char* beam;
  const char* word_beam;
  const char* phone_beam;
};
constexpr Beams kDefaultBeams{"1e-48", "7e-29", "1e-48"};
constexpr Beams kWideBeams{"1e-80", "1e-60", "1e-80"};

// the logistic that turns a grammar path's score per frame into a confidence: on synthesised
// speech, sentences heard right score above about -46 per frame, sentences the grammar forces
// onto other speech below about -52
constexpr double kConfidenceMidpoint = -50;
constexpr double kConfidenceSpread = 3;

// sphinxbase logs every step of a decoder's start to stderr; one process-wide switch turns it off
void SilenceLog() {
  static std::once_flag once;
  std::call_once(once, [] { err_set_logfp(nullptr); });
}

// A temporary folder for the files the decoder reads at its start (the grammar and its
// dictionary), removed with the recogniser.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "i2a-asr-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw Error("cannot make a temporary folder for the recogniser");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // writes `text` to the file `name` in the folder and returns its path
  std::string Write(const std::string& name, const std::string& text) const {
    std::string path = (path_ / name).string();
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw Error("cannot write the recogniser's file '" + path + "'");
    return path;
  }

 private:
  std::filesystem::path path_;
};

// what every decoder of one recogniser is started with
struct Setup {
  std::string acoustic_model;
  std::string dictionary;
  std::string search_flag = {};  // -jsgf or -lm
  std::string search_file = {};
};

struct Hypothesis {
  std::optional<std::string> text;  // none when no sentence reached the end
  int32 score = 0;
  int frames = 0;
  double posterior = 0;  // the mean posterior of its words (dictation only)
};

// One PocketSphinx decoder, for one utterance: a decoder carries its noise estimate from one
// utterance to the next, so a fresh one for each keeps transcripts the same whatever was heard
// before (with a grammar's small dictionary it starts in under a tenth of a second).
class Decoder {
 public:
  Decoder(const Setup& setup, const Beams& beams) {
    cmd_ln_t* config = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", setup.acoustic_model.c_str(),
                                   "-dict", setup.dictionary.c_str(), setup.search_flag.c_str(),
                                   setup.search_file.c_str(), "-beam", beams.beam, "-wbeam",
                                   beams.word_beam, "-pbeam", beams.phone_beam, nullptr);
    if (config) decoder_ = ps_init(config);
    cmd_ln_free_r(config);  // the decoder holds its own reference
    if (!decoder_) throw Error("the offline recogniser (PocketSphinx) failed to start");
  }
  ~Decoder() { ps_free(decoder_); }
  Decoder(const Decoder&) = delete;
  Decoder& operator=(const Decoder&) = delete;

  Hypothesis Decode(const Audio& audio) {
    if (ps_start_utt(decoder_) < 0 ||
        ps_process_raw(decoder_, audio.samples.data(), audio.samples.size(), FALSE, TRUE) < 0 ||
        ps_end_utt(decoder_) < 0) {
      throw TranscriptionFailure("asr: the offline recogniser failed to decode the audio");
    }
    Hypothesis h;
    const char* text = ps_get_hyp(decoder_, &h.score);
    if (text) h.text = text;
    h.frames = ps_get_n_frames(decoder_);
    h.posterior = MeanWordPosterior();
    return h;
  }

 private:
  // the mean posterior probability of the hypothesis's words in the decoder's lattice (silences
  // and noises left out); 0 without words
  double MeanWordPosterior() {
    ps_get_prob(decoder_);  // computes the lattice's posteriors
    logmath_t* log_math = ps_get_logmath(decoder_);
    double sum = 0;
    int words = 0;
    for (ps_seg_t* seg = ps_seg_iter(decoder_); seg; seg = ps_seg_next(seg)) {
      const char* word = ps_seg_word(seg);
      if (!word || word[0] == '<' || word[0] == '[') continue;
      int32 acoustic, language, backoff;
      sum += logmath_exp(log_math, ps_seg_prob(seg, &acoustic, &language, &backoff));
      ++words;
    }
    return words == 0 ? 0 : sum / words;
  }

  ps_decoder_t* decoder_ = nullptr;
};

// `audio` with a least-significant-bit noise added: synthesised and edited recordings hold runs
// of exact zeros, whose log energy the decoder's front end cannot take (their frames then fit
// the silence model better than speech does, and it swallows words). The noise is the same for
// every decoding, so that transcripts stay deterministic.
Audio Dithered(const Audio& audio) {
  Audio out = audio;
  uint32_t state = 12345;
  for (int16_t& s : out.samples) {
    state = state * 1664525u + 1013904223u;         // a linear congruential generator
    int noise = static_cast<int>(state >> 30) - 2;  // -2 to 1
    s = static_cast<int16_t>(std::clamp(s + noise, -32768, 32767));
  }
  return out;
}

double GrammarConfidence(const Hypothesis& h) {
  if (h.frames == 0) return 0;
  double per_frame = static_cast<double>(h.score) / h.frames;
  return 1 / (1 + std::exp((kConfidenceMidpoint - per_frame) / kConfidenceSpread));
}

std::string ModelPath(const std::string& name) {
  std::string path = PocketSphinxModelDir() + "/en-us/" + name;
  if (!std::filesystem::exists(path)) {
    throw Error("the offline recogniser's model file " + path +
                " is missing (install pocketsphinx-en-us, or run scripts/install-deps.sh)");
  }
  return path;
}

class PocketSphinxRecogniser : public Recogniser {
 public:
  explicit PocketSphinxRecogniser(const RecogniserOptions& o)
      : dictation_(o.dictation), setup_(MakeSetup(o)) {
    // start a decoder now: a broken model fails here rather than in the first episode
    Decoder check(setup_, kDefaultBeams);
  }

  std::string name() const override { return "offline"; }

  Transcript Transcribe(const Audio& audio) override {
    Stopwatch watch;
    Audio dithered = Dithered(audio);
    Hypothesis h = Decoder(setup_, kDefaultBeams).Decode(dithered);
    if (!h.text && !dictation_) h = Decoder(setup_, kWideBeams).Decode(dithered);
    Transcript t{.text = h.text.value_or(""), .confidence = 0, .asr = name()};
    if (!t.text.empty()) t.confidence = dictation_ ? h.posterior : GrammarConfidence(h);
    t.ms = watch.ElapsedMs();
    return t;
  }

 private:
  Setup MakeSetup(const RecogniserOptions& o) {
    SilenceLog();
    Setup s{.acoustic_model = ModelPath("en-us"), .dictionary = ModelPath("cmudict-en-us.dict")};
    if (o.dictation) {
      s.search_flag = "-lm";
      s.search_file = ModelPath("en-us.lm.bin");
      return s;
    }
    Grammar grammar = InstructionGrammar(o.vocabulary);
    s.dictionary = files_.Write("instruction.dict",
                                DictionaryFor(grammar.words, Dictionary::Load(s.dictionary)));
    s.search_flag = "-jsgf";
    s.search_file = files_.Write("instruction.jsgf", grammar.jsgf);
    return s;
  }

  const bool dictation_;
  TempDir files_;
  const Setup setup_;
};

}  // namespace

std::string PocketSphinxModelDir() { return I2A_POCKETSPHINX_MODELDIR; }

std::unique_ptr<Recogniser> MakePocketSphinxRecogniser(const RecogniserOptions& options) {
  return std::make_unique<PocketSphinxRecogniser>(options);
}

}  // namespace i2a::speech
