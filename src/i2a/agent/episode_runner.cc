#include "i2a/agent/episode_runner.h"

#include <fstream>
#include <sstream>

#include "i2a/agent/episode_robot.h"
#include "i2a/core/error.h"
#include "i2a/core/timer.h"
#include "i2a/perception/retriever.h"
#include "i2a/script/interpreter.h"
#include "i2a/tasks/episode.h"
#include "i2a/tasks/prompt_assets.h"
#include "i2a/tasks/task.h"

namespace i2a::agent {
namespace {

const char* const kModalities[] = {"multi", "text", "pointing"};
const char* const kPlanners[] = {"oracle", "program"};
// program files are small; anything bigger is not a program
constexpr size_t kMaxProgramBytes = 1 << 20;

// the instruction the planner is given, in the chosen modality
std::string Instruction(const tasks::EpisodeSpec& spec, const EpisodeOptions& o) {
  if (!o.instruction.empty()) return o.instruction;
  if (o.modality == "text") {
    if (spec.language.empty()) {
      throw InputError("task " + spec.task +
                       " has no pure-language prompt (its placeholders are scenes); use "
                       "--modality multi");
    }
    return spec.language;
  }
  return spec.prompt;
}

std::string ReadProgram(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read program file '" + path + "'");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  if (text.size() > kMaxProgramBytes) {
    throw InputError("program file '" + path + "' is larger than 1 MiB");
  }
  return text;
}

// the oracle acts until the task is met or it sees nothing left to do
void RunOracle(tasks::Episode& episode, Timings& t) {
  while (!episode.status().done) {
    Stopwatch plan;
    std::optional<world::Action> a = episode.OracleAction();
    t.planning += plan.ElapsedMs();
    if (!a) break;
    Stopwatch act;
    episode.Act(*a);
    t.world += act.ElapsedMs();
  }
}

// runs the program against the API; returns the script error, if any
std::optional<std::string> RunProgram(const std::string& program, tasks::Episode& episode,
                                      const EpisodeOptions& o, EpisodeRecord& r) {
  Stopwatch render;
  std::vector<tasks::PromptImage> images =
      o.modality == "text"
          ? std::vector<tasks::PromptImage>{}
          : tasks::RenderPlaceholders(episode.spec(), o.world, tasks::PromptViews::kTop);
  r.timings.render += render.ElapsedMs();
  std::unique_ptr<perception::Segmenter> segmenter = perception::MakeSegmenter(o.segmenter);
  std::unique_ptr<perception::Retriever> retriever = perception::MakeRetriever(o.retriever);
  EpisodeRobot robot(episode, o.trace_dir);
  api::Api bindings(robot, *segmenter, *retriever, {.segment = o.processing});
  script::Interpreter interp;
  bindings.Bind(interp, MakeTemplates(episode.spec(), images));
  Stopwatch run;
  script::RunResult result = interp.RunMain(program, "<program>");
  double run_ms = run.ElapsedMs();
  r.timings.world += robot.world_ms();
  r.timings.render += robot.render_ms();
  r.timings.perception += bindings.perception_ms();
  r.timings.interpreter +=
      std::max(0.0, run_ms - robot.world_ms() - robot.render_ms() - bindings.perception_ms());
  r.attempts = 1;
  if (!result.ok) return "script: " + result.error;
  return std::nullopt;
}

}  // namespace

void ValidateOptions(const EpisodeOptions& o) {
  tasks::FindTask(o.task);
  assets::ParseLevel(o.level);
  auto one_of = [](const std::string& v, const auto& list) {
    for (const char* x : list) {
      if (v == x) return true;
    }
    return false;
  };
  if (!one_of(o.modality, kModalities)) {
    throw InputError("unknown modality '" + o.modality + "'; accepted: multi, text, pointing");
  }
  if (!one_of(o.planner, kPlanners)) {
    throw InputError("unknown planner '" + o.planner + "'; accepted: oracle, or --program FILE");
  }
  if (o.planner == "program" && o.program_file.empty()) {
    throw InputError("planner 'program' needs --program FILE");
  }
  perception::MakeSegmenter(o.segmenter);
  perception::MakeRetriever(o.retriever);
}

EpisodeRecord RunEpisode(const EpisodeOptions& options) {
  EpisodeOptions o = options;
  if (!o.program_file.empty()) o.planner = "program";
  ValidateOptions(o);
  std::string program = o.program_file.empty() ? "" : ReadProgram(o.program_file);
  Stopwatch total;
  EpisodeRecord r;
  r.task = o.task;
  r.level = o.level;
  r.seed = o.seed;
  r.modality = o.modality;
  r.planner = o.planner;

  Stopwatch build;
  tasks::EpisodeSpec spec = tasks::FindTask(o.task).Sample(assets::ParseLevel(o.level), o.seed);
  r.instruction = Instruction(spec, o);
  tasks::Episode episode(std::move(spec), o.world);
  r.timings.world = build.ElapsedMs();

  std::optional<std::string> script_error;
  if (o.planner == "oracle") {
    RunOracle(episode, r.timings);
  } else {
    r.program = program;
    script_error = RunProgram(program, episode, o, r);
  }
  episode.Finish();
  r.success = episode.status().success;
  if (!r.success) r.failure = script_error ? *script_error : episode.status().failure;
  r.steps = episode.steps();
  r.timings.total = total.ElapsedMs();
  return r;
}

}  // namespace i2a::agent
