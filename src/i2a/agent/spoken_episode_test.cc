// Spoken instructions end to end: the tasks' own pure-language instructions, synthesised by
// espeak-ng in two voices at two speeds, heard by the offline recogniser and followed by the
// offline writer, against the same episodes with the instructions typed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "i2a/agent/episode_runner.h"
#include "i2a/agent/spoken_instruction.h"
#include "i2a/core/fake_http_server.h"
#include "i2a/speech/espeak.h"
#include "i2a/speech/word_errors.h"
#include "i2a/tasks/task.h"

namespace i2a::agent {
namespace {

using ::testing::HasSubstr;

const char* const kTasks[] = {"visual_manipulation", "rotate", "pick_in_order_then_restore"};
constexpr int kSeedsPerTask = 10;
struct Voice {
  const char* name;
  int words_per_minute;
};
const Voice kVoices[] = {
    {"en-us", 140}, {"en-us", 175}, {"en-us+klatt", 140}, {"en-us+klatt", 175}};

struct Utterance {
  std::string task;
  uint64_t seed;
  std::string said;  // the task's instruction
  Voice voice;
  std::string heard;  // the transcript
};

EpisodeOptions Typed(const std::string& task, uint64_t seed) {
  return {.task = task, .level = "L1", .seed = seed, .modality = "text"};
}

// runs `count` jobs on both cores
template <typename Job>
void OnTwoThreads(size_t count, Job job) {
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < count; i = next++) job(i);
  };
  std::thread other(worker);
  worker();
  other.join();
}

TEST(SpokenEpisode, HeardInstructionsSucceedAsOftenAsTypedOnes) {
  std::shared_ptr<speech::Recogniser> asr = MakeEpisodeRecogniser({});
  std::vector<Utterance> utterances;
  for (const char* task : kTasks) {
    for (uint64_t seed = 0; seed < kSeedsPerTask; ++seed) {
      std::string said = tasks::FindTask(task).Sample(assets::Level::kL1, seed).language;
      for (const Voice& v : kVoices) utterances.push_back({task, seed, said, v, ""});
    }
  }
  OnTwoThreads(utterances.size(), [&](size_t i) {
    Utterance& u = utterances[i];
    u.heard = asr->Transcribe(speech::Speak(u.said, u.voice.name, u.voice.words_per_minute)).text;
  });

  // the same transcript of the same episode gives the same outcome: each runs once
  std::map<std::pair<std::string, uint64_t>, bool> typed;
  std::map<std::tuple<std::string, uint64_t, std::string>, bool> spoken;
  for (const Utterance& u : utterances) {
    typed[{u.task, u.seed}] = false;
    spoken[{u.task, u.seed, u.heard}] = false;
  }
  std::vector<std::pair<EpisodeOptions, bool*>> episodes;
  for (auto& [key, success] : typed) episodes.push_back({Typed(key.first, key.second), &success});
  for (auto& [key, success] : spoken) {
    EpisodeOptions o = Typed(std::get<0>(key), std::get<1>(key));
    o.instruction = std::get<2>(key);
    episodes.push_back({o, &success});
  }
  OnTwoThreads(episodes.size(), [&](size_t i) {
    // a transcript of nothing leaves the robot still: the episode fails without running
    bool heard_nothing = i >= typed.size() && episodes[i].first.instruction.empty();
    *episodes[i].second = !heard_nothing && RunEpisode(episodes[i].first).success;
  });

  // the word errors and successes of each voice and speed, then of all
  struct Tally {
    speech::WordErrors errors;
    int typed = 0, spoken = 0, n = 0;
  };
  std::map<std::string, Tally> tallies;
  for (const Utterance& u : utterances) {
    speech::WordErrors e = speech::CountWordErrors(u.said, u.heard);
    bool success = spoken[{u.task, u.seed, u.heard}];
    if (e.errors > 0 || !success) {
      std::printf("  %s %s %s@%d: said '%s', heard '%s'\n", success ? "success" : "FAILURE",
                  u.task.c_str(), u.voice.name, u.voice.words_per_minute, u.said.c_str(),
                  u.heard.c_str());
    }
    std::string voice = std::string(u.voice.name) + " at " +
                        std::to_string(u.voice.words_per_minute) + " words/min";
    for (const std::string& key : {voice, std::string("all")}) {
      Tally& t = tallies[key];
      t.errors += e;
      t.typed += typed[{u.task, u.seed}];
      t.spoken += success;
      ++t.n;
    }
  }
  std::printf(
      "%zu instructions x %zu voices and speeds (word error rate; success typed, "
      "spoken):\n",
      typed.size(), std::size(kVoices));
  for (const auto& [key, t] : tallies) {
    std::printf("  %-22s WER %4.1f%% (%d errors in %d words); success %5.1f%%, %5.1f%%\n",
                key.c_str(), 100 * t.errors.rate(), t.errors.errors, t.errors.words,
                100.0 * t.typed / t.n, 100.0 * t.spoken / t.n);
  }
  const Tally& all = tallies["all"];
  EXPECT_LT(all.errors.rate(), 0.10);
  EXPECT_GE(100.0 * all.spoken / all.n, 100.0 * all.typed / all.n - 5);
}

TEST(SpokenEpisode, KeepsTheTranscriptAndTheTasksOwnWordsInTheRecord) {
  std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "i2a_spoken_episode";
  std::filesystem::create_directories(dir);
  std::string said = tasks::FindTask("rotate").Sample(assets::Level::kL1, 6).language;
  std::string path = RecordingPath(dir.string(), "rotate", "L1", 6);
  std::ofstream(path, std::ios::binary) << speech::EncodeWav(speech::Speak(said, "en-us", 160));
  EpisodeOptions o = Typed("rotate", 6);
  o.audio_file = path;
  Json j = RunEpisode(o).ToJson();
  EXPECT_EQ(j["audio"], path);
  EXPECT_EQ(j["task_instruction"], said);
  EXPECT_EQ(j["instruction"], j["transcript"]["text"]);
  EXPECT_EQ(speech::CountWordErrors(said, j["instruction"]).errors, 0) << j["instruction"];
  EXPECT_EQ(j["transcript"]["asr"], "offline");
  EXPECT_GT(j["transcript"]["confidence"].get<double>(), 0.5);
  EXPECT_TRUE(j["success"]) << j["failure"];
  EXPECT_EQ(j["modality"], "text");

  // silence is heard as nothing, and the robot does nothing
  std::ofstream(path, std::ios::binary)
      << speech::EncodeWav({std::vector<int16_t>(speech::kSampleRate, 0)});
  EpisodeRecord quiet = RunEpisode(o);
  EXPECT_EQ(quiet.failure, "asr: nothing was recognised in " + path);
  EXPECT_EQ(quiet.steps, 0);
  EXPECT_EQ(quiet.attempts, 0);
  std::filesystem::remove_all(dir);
}

TEST(SpokenEpisode, ATranscriptionServersFailureIsTheEpisodesFailure) {
  FakeHttpServer server;
  server.Push({.status = 500, .body = R"({"error": {"message": "model not loaded"}})"});
  std::filesystem::path path = std::filesystem::path(testing::TempDir()) / "i2a_asr_failure.wav";
  std::ofstream(path, std::ios::binary)
      << speech::EncodeWav({std::vector<int16_t>(speech::kSampleRate / 2, 0)});
  EpisodeOptions o = Typed("visual_manipulation", 0);
  o.audio_file = path.string();
  o.asr = {.name = "openai", .url = server.url(), .max_retries = 0};
  EpisodeRecord r = RunEpisode(o);
  EXPECT_EQ(r.failure, "asr: HTTP 500 after 1 attempt: model not loaded");
  EXPECT_FALSE(r.transcript.has_value());
  EXPECT_EQ(r.instruction, "");
  EXPECT_EQ(r.task_instruction, "Put the red and green polka dot heart into the olive square.");
  EXPECT_EQ(r.steps, 0);
  EXPECT_TRUE(r.ToJson()["transcript"].is_null());
  std::filesystem::remove(path);
}

TEST(SpokenEpisode, RefusesSpokenInstructionsOutsideThePureLanguagePath) {
  EpisodeOptions o = Typed("rotate", 0);
  o.audio_file = "any.wav";
  auto error = [](const EpisodeOptions& e) {
    try {
      ValidateOptions(e);
    } catch (const InputError& x) {
      return std::string(x.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error(o), "(no error)");
  EpisodeOptions multi = o;
  multi.modality = "multi";
  EXPECT_THAT(error(multi), HasSubstr("its modality is text"));
  EpisodeOptions oracle = o;
  oracle.planner = "oracle";
  EXPECT_THAT(error(oracle), HasSubstr("needs a program writer"));
  EpisodeOptions both = o;
  both.instruction = "Rotate the heart 30 degrees.";
  EXPECT_THAT(error(both), HasSubstr("not both"));
  EXPECT_THAT([&] { RunEpisode(o); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("cannot read audio file 'any.wav'")));
}

}  // namespace
}  // namespace i2a::agent
