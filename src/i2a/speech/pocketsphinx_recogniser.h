// The offline recogniser: PocketSphinx (Debian's libpocketsphinx, 0.8+5prealpha) with the US
// English acoustic model of pocketsphinx-en-us. No network, no other files.
//
// - With a grammar (the default), the decoder searches only the sentences of
//   speech/grammar.h over the options' vocabulary, with a dictionary of just the grammar's
//   words (speech/pronunciation.h gives the ones cmudict lacks). When no sentence survives to
//   the end of the audio (the decoder's beams pruned the right one away, which some voices
//   cause), the audio is decoded once more with wider beams.
// - With `dictation`, it takes free dictation with the model's general language model
//   (en-us.lm.bin) and the whole dictionary: slower, and far less accurate on instructions.
//
// The audio gets a fixed least-significant-bit noise first (runs of exact zeros in synthesised
// or edited recordings otherwise make the decoder swallow words), and each utterance gets a
// fresh decoder (a decoder's noise estimate carries over from one utterance to the next), so the
// same audio always gives the same transcript, on any thread.
//
// Confidence: with a grammar, the path's score per 10 ms frame (acoustic fit against the best
// the model allows in that frame, with the grammar's choices) through a logistic calibrated on
// synthesised instructions: above 0.8 for most sentences heard right, under 0.3 for speech the
// grammar does not hold; a wrong word among right ones barely lowers it. With dictation, the
// mean posterior probability of its words in the decoder's lattice.
//
//   auto asr = speech::MakePocketSphinxRecogniser({.vocabulary = v});  // Error: no model
//   speech::Transcript t = asr->Transcribe(audio);
#pragma once

#include <memory>
#include <string>

#include "i2a/speech/recogniser.h"

namespace i2a::speech {

std::unique_ptr<Recogniser> MakePocketSphinxRecogniser(const RecogniserOptions& options);

// the folder the acoustic model, the dictionary and the language model are read from
std::string PocketSphinxModelDir();

}  // namespace i2a::speech
