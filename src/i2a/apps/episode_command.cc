// `i2a episode`: one episode, its outcome on stdout and optionally its record as JSON; what its
// programs printed goes to stderr, each line after "program: ".
#include <cstdio>
#include <fstream>

#include "i2a/apps/commands.h"
#include "i2a/apps/episode_options.h"
#include "i2a/apps/output_file.h"
#include "i2a/trace/recorder.h"

namespace i2a::apps {
namespace {

struct Options {
  agent::EpisodeOptions episode;
  std::string json;
  std::string trace;
};

void PrintTranscript(const speech::Transcript& t) {
  std::string confidence = t.confidence ? std::to_string(*t.confidence).substr(0, 4) : "none";
  std::printf("heard (%s, confidence %s): \"%s\"\n", t.asr.c_str(), confidence.c_str(),
              t.text.c_str());
}

// on stderr, so that stdout stays the outcome line
void PrintPrinted(const std::vector<std::string>& lines) {
  for (const std::string& line : lines) std::fprintf(stderr, "program: %s\n", line.c_str());
}

void RunEpisodeCommand(Options& o) {
  std::ofstream out;
  if (!o.json.empty()) out = OpenOutput(o.json);
  ReadWriterEnvironment(o.episode.writer);
  ReadSpeechEnvironment(o.episode);
  if (!o.trace.empty()) {
    MakeFolder(o.trace);
    o.episode.observer = std::make_shared<trace::Recorder>(o.trace, trace::Keep::kAlways);
  }
  agent::EpisodeRecord r = agent::RunEpisode(o.episode);
  if (r.transcript) PrintTranscript(*r.transcript);
  PrintPrinted(r.printed);
  std::printf("%s %s seed %llu: %s in %d steps (%.0f ms)\n", r.task.c_str(), r.level.c_str(),
              static_cast<unsigned long long>(r.seed),
              r.success ? "success" : ("failure: " + r.failure.value_or("")).c_str(), r.steps,
              r.timings.total);
  if (!o.trace.empty()) std::printf("wrote the trace %s/index.html\n", o.trace.c_str());
  if (!o.json.empty()) WriteJson(out, o.json, r.ToJson());
}

}  // namespace

Run AddEpisodeCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("episode", "run one episode");
  AddSingleEpisodeOptions(cmd, o->episode);
  AddEpisodeOptions(cmd, o->episode);
  cmd->add_option("--json", o->json, "write the episode record to this file");
  cmd->add_option(
      "--trace", o->trace,
      "write the episode's trace page (index.html, images, animation) into this folder");
  return [o, cmd] {
    if (!o->episode.audio_file.empty()) UseSpokenModality(*cmd, o->episode);
    RunEpisodeCommand(*o);
  };
}

}  // namespace i2a::apps
