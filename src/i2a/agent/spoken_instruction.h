// Spoken instructions in episodes: the recogniser an episode hears its recording with, the
// vocabulary of the offline recogniser's grammar, and where a bench finds each episode's
// recording.
//
// The grammar's vocabulary is every shape and texture name of the catalogue (assets/) and the
// verbs and prepositions the instruction reader takes (llm/instruction.h), so that the offline
// recogniser hears only instructions the robot can carry out, in the words the reader reads.
//
//   std::shared_ptr<speech::Recogniser> asr = agent::MakeEpisodeRecogniser({});  // offline
//   agent::RecordingPath("spoken", "rotate", "L1", 3)   // "spoken/rotate_L1_3.wav"
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "i2a/speech/recogniser.h"

namespace i2a::agent {

// the shapes, textures, verbs and prepositions of instructions
speech::Vocabulary InstructionVocabulary();

// the recogniser of `options`, the offline one with InstructionVocabulary() when it is given
// none; throws InputError for bad options
std::shared_ptr<speech::Recogniser> MakeEpisodeRecogniser(speech::RecogniserOptions options);

// the recording of one episode in a folder of recordings: DIR/TASK_LEVEL_SEED.wav
std::string RecordingPath(const std::string& dir, const std::string& task, const std::string& level,
                          uint64_t seed);

}  // namespace i2a::agent
