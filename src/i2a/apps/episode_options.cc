#include "i2a/apps/episode_options.h"

#include <charconv>
#include <cstdlib>
#include <sstream>

#include "i2a/assets/partitions.h"
#include "i2a/bench/bench_runner.h"
#include "i2a/tasks/task.h"

namespace i2a::apps {

void AddWriterOptions(CLI::App* cmd, agent::EpisodeOptions& o) {
  llm::WriterOptions& w = o.writer;
  cmd->add_option("--prompt-style", o.prompt_style, "full, api or examples (the paper's ablation)")
      ->capture_default_str();
  cmd->add_option("--prompt-examples", o.prompt_examples,
                  "retrieved (the examples of the instruction's families) or all")
      ->capture_default_str();
  cmd->add_option("--attempts", o.attempts, "answers the writer may give (errors go back to it)")
      ->capture_default_str();
  cmd->add_option("--llm-url", w.url,
                  "OpenAI-compatible base URL, e.g. http://127.0.0.1:8080/v1 "
                  "(default: $OPENAI_BASE_URL)");
  cmd->add_option("--model", w.model, "model name for --planner openai");
  cmd->add_option("--temperature", w.temperature, "sampling temperature")->capture_default_str();
  cmd->add_option("--max-tokens", w.max_tokens, "longest answer, in tokens")
      ->check(CLI::Range(16, 32768))
      ->capture_default_str();
  cmd->add_option("--llm-timeout", w.timeout_seconds, "seconds to wait for one answer")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  cmd->add_option("--llm-concurrency", w.concurrency, "requests to the writer in flight at once")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--replay", w.replay_file, "JSONL of recorded answers for --planner replay");
  cmd->add_option("--llm-cache", w.cache_file,
                  "append every live answer to this JSONL file "
                  "(and answer from it when it has the request)");
}

void AddEpisodeOptions(CLI::App* cmd, agent::EpisodeOptions& o) {
  cmd->add_option("--modality", o.modality, "multi, text or pointing")->capture_default_str();
  cmd->add_option("--planner", o.planner, "offline, openai, replay or oracle (or --program FILE)")
      ->capture_default_str();
  cmd->add_option("--instruction", o.instruction,
                  "replaces the task's instruction; its {placeholders} name the task's assets");
  cmd->add_option("--program", o.program_file, "run this program file (planner 'program')");
  cmd->add_flag("!--no-verify", o.verify,
                "do not run a program's verify() after its main() (the ablation)");
  AddWriterOptions(cmd, o);
  AddPerceptionOptions(cmd, o.segmenter, o.retriever, o.processing, o.models);
  AddSpeechOptions(cmd, o.asr);
  cmd->add_option("--scale", o.world.scale, "image scale (128*scale x 256*scale)")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
}

CLI::Option* AddSeedOption(CLI::App* cmd, uint64_t& seed) {
  CLI::Validator whole_number(
      [](std::string& text) -> std::string {
        uint64_t value = 0;
        const char* end = text.data() + text.size();
        bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        // from_chars reads every digit of a number past the range, and says so in `ec`
        std::from_chars_result read = std::from_chars(text.data(), end, value);
        if (digits && read.ec == std::errc() && read.ptr == end) return "";
        return "a seed is a whole number from 0 to 18446744073709551615, got '" + text + "'";
      },
      "SEED");
  return cmd->add_option("--seed", seed, "episode seed")
      ->check(whole_number)
      ->capture_default_str();
}

void AddSingleEpisodeOptions(CLI::App* cmd, agent::EpisodeOptions& o) {
  cmd->add_option("--task", o.task, "task name (see i2a tasks)")->required();
  cmd->add_option("--level", o.level, "L1, L2, L3 or L4")->capture_default_str();
  AddSeedOption(cmd, o.seed);
  cmd->add_option("--audio", o.audio_file,
                  "a spoken instruction (WAV) to hear and follow instead of the task's words");
}

void AddSpeechOptions(CLI::App* cmd, speech::RecogniserOptions& asr) {
  cmd->add_option("--asr", asr.name, "speech recogniser for --audio: offline or openai")
      ->capture_default_str();
  cmd->add_flag("--asr-dictation", asr.dictation,
                "offline: free dictation instead of the grammar of instructions");
  cmd->add_option("--asr-url", asr.url,
                  "OpenAI-compatible transcription server's base URL, e.g. "
                  "http://127.0.0.1:8081/v1 (default: the --llm-url server)");
  cmd->add_option("--asr-model", asr.model, "transcription model for --asr openai")
      ->capture_default_str();
  cmd->add_option("--asr-timeout", asr.timeout_seconds, "seconds to wait for one transcript")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
}

void UseSpokenModality(const CLI::App& cmd, agent::EpisodeOptions& o) {
  if (cmd.get_option("--modality")->count() == 0) o.modality = "text";
}

void ReadSpeechEnvironment(agent::EpisodeOptions& o) {
  o.asr.api_key = o.writer.api_key;
  if (o.asr.url.empty()) o.asr.url = o.writer.url;
}

void AddPerceptionOptions(CLI::App* cmd, std::string& segmenter, std::string& retriever,
                          perception::SegmentOptions& processing, perception::ModelFiles& models) {
  cmd->add_option("--segmenter", segmenter, "segmentation backend: classic, oracle or sam")
      ->capture_default_str();
  cmd->add_option("--retriever", retriever, "retrieval backend: features, oracle or clip")
      ->capture_default_str();
  cmd->add_option("--sam-encoder", models.sam_encoder,
                  "--segmenter sam: SAM's image encoder (TorchScript, scripts/export_sam.py)");
  cmd->add_option("--sam-decoder", models.sam_decoder,
                  "--segmenter sam: SAM's prompt decoder (TorchScript, scripts/export_sam.py)");
  cmd->add_option("--clip-model", models.clip_model,
                  "--retriever clip: a CLIP TorchScript archive (OpenAI's, or "
                  "scripts/export_open_clip.py)");
  cmd->add_option("--clip-vocab", models.clip_vocab,
                  "--retriever clip: CLIP's byte-pair merges, bpe_simple_vocab_16e6.txt(.gz)");
  cmd->add_option("--device", models.device, "where sam and clip run: cpu or cuda")
      ->capture_default_str();
  cmd->add_flag("--no-preprocess{false}", processing.preprocess,
                "skip image pre-processing (shadow removal)");
  cmd->add_flag("--no-postprocess{false}", processing.postprocess,
                "skip mask post-processing (size filter, opening, NMS)");
}

void AddGridOptions(CLI::App* cmd, GridOptions& o, const CLI::Option* instead) {
  cmd->add_option("--tasks", o.tasks, "comma-separated task names, 'six' or 'all'")
      ->capture_default_str();
  cmd->add_option("--levels", o.levels, "comma-separated levels, e.g. L1,L2,L3")
      ->capture_default_str();
  CLI::Option* episodes =
      cmd->add_option("--episodes", o.episodes, "seeds 0..N-1 per task and level")
          ->check(CLI::Range(1, 1000000));
  CLI::Option* seeds =
      cmd->add_option("--seeds", o.seeds, "explicit seeds, e.g. 0,4,10-19")->excludes(episodes);
  cmd->callback([episodes, seeds, instead] {
    if (instead && instead->count() > 0) return;
    if (episodes->count() == 0 && seeds->count() == 0) {
      throw CLI::RequiredError("--episodes or --seeds");
    }
  });
}

void ReadWriterEnvironment(llm::WriterOptions& w) {
  if (w.url.empty()) {
    if (const char* url = std::getenv("OPENAI_BASE_URL")) w.url = url;
  }
  if (const char* key = std::getenv("OPENAI_API_KEY")) w.api_key = key;
}

std::vector<std::string> GridOptions::TaskList() const { return tasks::ParseTaskList(tasks); }

bool GridOptions::TasksNamed() const { return !tasks::IsTaskKeyword(tasks); }

std::vector<std::string> GridOptions::LevelList() const {
  std::vector<std::string> out;
  std::stringstream in(levels);
  for (std::string item; std::getline(in, item, ',');) {
    assets::ParseLevel(item);
    out.push_back(item);
  }
  return out;
}

std::vector<uint64_t> GridOptions::SeedList() const {
  // --episodes is at least 1 when given (its check), so 0 means --seeds was given, maybe empty
  if (episodes == 0) return bench::ParseSeeds(seeds);
  std::vector<uint64_t> out;
  for (int i = 0; i < episodes; ++i) out.push_back(static_cast<uint64_t>(i));
  return out;
}

}  // namespace i2a::apps
