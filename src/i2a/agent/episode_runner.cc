#include "i2a/agent/episode_runner.h"

#include <fstream>
#include <sstream>

#include "i2a/agent/episode_robot.h"
#include "i2a/agent/pointing.h"
#include "i2a/agent/program_check.h"
#include "i2a/agent/spoken_instruction.h"
#include "i2a/agent/verify.h"
#include "i2a/core/error.h"
#include "i2a/core/rng.h"
#include "i2a/core/timer.h"
#include "i2a/llm/prompt.h"
#include "i2a/perception/retriever.h"
#include "i2a/script/interpreter.h"
#include "i2a/tasks/episode.h"
#include "i2a/tasks/prompt_assets.h"
#include "i2a/tasks/task.h"

namespace i2a::agent {
namespace {

const char* const kModalities[] = {"multi", "text", "pointing"};
const char* const kPlanners[] = {"offline", "openai", "replay", "oracle", "program"};
// program files are small; anything bigger is not a program
constexpr size_t kMaxProgramBytes = 1 << 20;

template <size_t N>
bool OneOf(const std::string& v, const char* const (&list)[N]) {
  for (const char* x : list) {
    if (v == x) return true;
  }
  return false;
}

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
  if (o.modality == "pointing") return PointingInstruction(spec);
  return spec.prompt;
}

// the placeholders an instruction names whose images come with it (multimodal only)
std::vector<std::string> InstructionImages(const std::string& instruction,
                                           const tasks::EpisodeSpec& spec,
                                           const std::string& modality) {
  std::vector<std::string> out;
  if (modality != "multi") return out;
  for (const tasks::Placeholder& p : spec.placeholders) {
    if (instruction.find("{" + p.name + "}") != std::string::npos) out.push_back(p.name);
  }
  return out;
}

// the oracle acts until the task is met or it sees nothing left to do
void RunOracle(tasks::Episode& episode, EpisodeObserver* observer, EpisodeRecord& r) {
  while (!episode.status().done) {
    Stopwatch plan;
    std::optional<world::Action> a = episode.OracleAction();
    r.timings.planning += plan.ElapsedMs();
    if (!a) break;
    Stopwatch act;
    world::ActionResult result = ActShown(episode, *a, observer);
    r.timings.world += act.ElapsedMs();
    r.actions.push_back(DescribeAction(*a, result));
  }
}

// what one run of a program left behind
struct RunOutcome {
  std::optional<std::string> error;   // the check's or the interpreter's; none when it ran
  std::vector<std::string> executed;  // the actions it ran, as the robot knows them
  std::string printed;                // what its print() calls wrote
  // its verify()'s run, when it had one; `unmet` when it said not done (then `error` is
  // "verify: not done: WHY")
  std::optional<Verification> verification = {};
  bool unmet = false;
};

// appends what a program printed to the record, line by line
void AddPrinted(const std::string& printed, EpisodeRecord& r) {
  std::stringstream in(printed);
  for (std::string line; std::getline(in, line);) r.printed.push_back(line);
}

// Runs programs against one episode: each in a fresh interpreter with the API bound, against
// the world as earlier programs left it.
class ProgramRunner {
 public:
  ProgramRunner(tasks::Episode& episode, const EpisodeOptions& o, Timings& timings)
      : episode_(episode),
        o_(o),
        timings_(timings),
        segmenter_(perception::MakeSegmenter(o.segmenter, o.models)),
        retriever_(perception::MakeRetriever(o.retriever, o.models, o.retriever_vocabulary)) {
    Stopwatch render;
    if (o.modality == "pointing") {
      // the user clicks on the first top view, before anything moves: a person's clicks when
      // given, else the simulated user's
      world::View top = episode.world().Observe(world::ViewName::kTop);
      if (o.clicks.empty()) {
        clicks_ = SimulatedClicks(episode.spec(), top, o.seed);
      } else {
        CheckClicks(o.clicks, PointedPlaceholders(episode.spec()).size(), top.rgb.size());
        clicks_ = o.clicks;
      }
    } else if (o.modality == "multi") {
      // a program reads the prompt images' top views; a front view is drawn when it asks
      // their segmentation is drawn only for a backend that reads ground truth
      tasks::PromptTruth truth =
          ReadsTruth() ? tasks::PromptTruth::kSegmented : tasks::PromptTruth::kPicturesOnly;
      templates_ = MakeTemplates(
          episode.spec(),
          tasks::RenderPlaceholders(episode.spec(), o.world, tasks::PromptViews::kTop, truth),
          o.world, truth, template_render_ms_);
    }
    timings_.render += render.ElapsedMs();
    ShowStart(episode, o.observer.get(), templates_, clicks_);
  }

  int clicks() const { return static_cast<int>(clicks_.size()); }

  // runs `program`, the writer's answer `attempt`; checks it first, fully when `images` is
  // given (writer programs), else only that it acts (a program given to run)
  RunOutcome Run(const std::string& program, const std::vector<std::string>* images, int attempt) {
    EpisodeObserver* observer = o_.observer.get();
    if (observer) observer->ProgramStarted(attempt);
    EpisodeRobot robot(episode_, observer, ReadsTruth());
    api::Api bindings(robot, *segmenter_, *retriever_,
                      {.segment = o_.processing,
                       .clicks = clicks_,
                       .observer = observer,
                       .missed_picks = &missed_picks_});
    script::Interpreter interp;
    bindings.Bind(interp, templates_);
    std::optional<std::string> why =
        images ? CheckProgram(program, interp, *images) : CheckActs(program);
    if (why) return {why, {}, {}};
    Stopwatch run;
    double templates_before = *template_render_ms_;
    script::RunResult result = interp.RunMain(program, "<program>");
    if (observer) observer->ProgramRan(result);
    RunOutcome out{std::nullopt, {}, result.output};
    // a halt is the robot stopped at the end of the episode, not a fault of the program
    if (!result.ok && result.error_type != "Halt") out.error = "script: " + result.error;
    if (result.ok && o_.verify) Verify(interp, bindings, attempt, out);
    double run_ms = run.ElapsedMs();
    double render_ms = robot.render_ms() + *template_render_ms_ - templates_before;
    timings_.world += robot.world_ms();
    timings_.render += render_ms;
    timings_.perception += bindings.perception_ms();
    timings_.interpreter +=
        std::max(0.0, run_ms - robot.world_ms() - render_ms - bindings.perception_ms());
    out.executed = robot.executed();
    return out;
  }

 private:
  // whether a perception backend reads the frames' ground truth (an oracle's)
  bool ReadsTruth() const { return segmenter_->reads_truth() || retriever_->reads_truth(); }

  // runs the program's verify() after its main() returned, into `out`
  void Verify(script::Interpreter& interp, api::Api& bindings, int attempt, RunOutcome& out) {
    VerifyRun v = RunVerify(interp, bindings, attempt);
    if (!v.ran) return;
    out.printed += v.run.output;
    const Verification& verdict = v.verification;
    if (verdict.error) {
      out.error = verdict.error;
    } else if (!*verdict.done) {
      out.unmet = true;
      out.error = "verify: not done: " + verdict.why;
    }
    out.verification = verdict;
    if (o_.observer) o_.observer->Verified({verdict, std::move(v.run)});
  }

  tasks::Episode& episode_;
  const EpisodeOptions& o_;
  Timings& timings_;
  std::unique_ptr<perception::Segmenter> segmenter_;
  std::unique_ptr<perception::Retriever> retriever_;
  std::vector<api::Template> templates_;
  // time spent drawing the templates' front views a program asked for
  std::shared_ptr<double> template_render_ms_ = std::make_shared<double>(0);
  std::vector<perception::Point> clicks_;
  // where this episode's picks held nothing, for every program that runs in it
  std::vector<std::array<double, 2>> missed_picks_;
};

// the writer's sampling seed for this episode: from its task, level and seed, 31 bits (what
// servers accept)
int64_t SampleSeed(const EpisodeOptions& o) {
  return static_cast<int64_t>(Rng(o.seed).Fork(o.task + "/" + o.level).seed() & 0x7fffffff);
}

std::shared_ptr<llm::ProgramWriter> Writer(const EpisodeOptions& o) {
  if (o.shared_writer) return o.shared_writer;
  llm::WriterOptions w = o.writer;
  w.name = o.planner;
  return llm::MakeWriter(w);
}

// one answer of the writer, timed into `t` and the planning stage, the CPU slot given back
// while waiting; nothing when the writer failed (`t.error` says why)
std::optional<llm::Answer> Ask(llm::ProgramWriter& writer, const llm::Request& request,
                               CpuGate::Slot& slot, Try& t, Timings& timings) {
  Stopwatch write;
  std::optional<llm::Answer> answer;
  try {
    CpuGate::Away waiting(slot);
    answer = writer.Write(request);
  } catch (const llm::WriteFailure& e) {
    t.error = e.what();
  }
  t.ms = write.ElapsedMs();
  timings.planning += t.ms;
  if (answer) {
    t.prompt_tokens = answer->usage.prompt_tokens;
    t.completion_tokens = answer->usage.completion_tokens;
  }
  return answer;
}

// The Instruct2Act loop: prompt, write, check, run; errors go back to the writer until a
// program runs, the episode is over or the attempts are used up. Returns the error that ended
// it, if any.
// the writer's first request of an episode: the prompt alone
llm::Request FirstRequest(const llm::PromptInput& prompt, const EpisodeOptions& o) {
  llm::Request request;
  request.model = o.writer.model;
  request.temperature = o.writer.temperature;
  request.max_tokens = o.writer.max_tokens;
  request.seed = SampleSeed(o);
  request.instruction = prompt.instruction;
  request.clicks = prompt.clicks;
  request.messages = {{"user", llm::BuildPrompt(prompt)}};
  return request;
}

std::optional<std::string> RunWriterLoop(tasks::Episode& episode, ProgramRunner& runner,
                                         const EpisodeOptions& o, CpuGate::Slot& slot,
                                         EpisodeRecord& r) {
  llm::PromptInput prompt = PromptFor(episode.spec(), o);
  llm::Request request = FirstRequest(prompt, o);
  std::shared_ptr<llm::ProgramWriter> writer = Writer(o);
  std::optional<std::string> error;
  // the world moved on since the last answer, whose verify() said not done: the same program
  // may do what is left, so a repeat is run again
  bool may_repeat = false;
  for (request.attempt = 1; request.attempt <= o.attempts; ++request.attempt) {
    Try& t = r.tries.emplace_back();
    std::optional<llm::Answer> answer = Ask(*writer, request, slot, t, r.timings);
    if (!answer) return t.error;
    if (!answer->declined.empty()) return t.error = answer->declined;
    bool repeated = false;
    for (const Try& earlier : r.tries) repeated |= earlier.program == answer->program;
    t.program = r.program = answer->program;
    if (repeated && !may_repeat) {
      // a writer that answers the same program to its error would fail the same way again
      t.error = "agent: the writer wrote the same program again after: " + *error;
      return error;
    }
    RunOutcome run = runner.Run(answer->program, &prompt.images, request.attempt);
    r.actions.insert(r.actions.end(), run.executed.begin(), run.executed.end());
    AddPrinted(run.printed, r);
    if (run.verification) r.verifications.push_back(*run.verification);
    t.error = error = run.error;
    if (!error || episode.status().done || request.attempt == o.attempts) return error;
    int left = episode.action_budget() - episode.steps();
    std::string follow_up = run.unmet ? llm::UnmetFollowUp(run.verification->why,
                                                           run.verification->seen, r.actions, left)
                                      : llm::FollowUp(*error, r.actions, left);
    may_repeat = run.unmet && !run.executed.empty();
    if (o.observer) o.observer->Replanned(request.attempt, follow_up);
    request.messages.push_back({"assistant", answer->text});
    request.messages.push_back({"user", follow_up});
    request.last_error = *error;
  }
  return error;
}

// gets the actions of the episode's planner and executes them; returns the error that ended it
std::optional<std::string> Act(tasks::Episode& episode, const EpisodeOptions& o,
                               const std::string& program, CpuGate::Slot& slot, EpisodeRecord& r) {
  if (o.planner == "oracle") {
    ShowStart(episode, o.observer.get(), {}, {});
    RunOracle(episode, o.observer.get(), r);
    return std::nullopt;
  }
  ProgramRunner runner(episode, o, r.timings);
  if (o.planner != "program") return RunWriterLoop(episode, runner, o, slot, r);
  r.program = program;
  RunOutcome run = runner.Run(program, nullptr, 1);
  r.actions = run.executed;
  AddPrinted(run.printed, r);
  if (run.verification) r.verifications.push_back(*run.verification);
  r.tries.push_back({program, run.error, 0, 0, 0});
  return run.error;
}

// Hears the episode's recording: its transcript becomes the instruction (`o.instruction`) and
// goes into the record with the task's own words. Returns why the episode cannot go on: the
// recogniser failed or heard nothing. A recording that cannot be read is an InputError.
std::optional<std::string> HearInstruction(const tasks::EpisodeSpec& spec, EpisodeOptions& o,
                                           EpisodeRecord& r) {
  if (spec.language.empty()) {
    throw InputError("task " + spec.task +
                     " has no pure-language prompt (its placeholders are scenes), so it cannot "
                     "be spoken; use --modality multi without --audio");
  }
  speech::Audio audio = speech::ReadWav(o.audio_file);
  std::shared_ptr<speech::Recogniser> asr =
      o.shared_recogniser ? o.shared_recogniser : MakeEpisodeRecogniser(o.asr);
  r.audio = o.audio_file;
  r.task_instruction = spec.language;
  try {
    r.transcript = asr->Transcribe(audio);
  } catch (const speech::TranscriptionFailure& e) {
    return e.what();
  }
  o.instruction = r.transcript->text;
  if (o.instruction.empty()) return "asr: nothing was recognised in " + o.audio_file;
  return std::nullopt;
}

// a spoken instruction is pure language, for a program writer, in place of a written one
void ValidateSpoken(const EpisodeOptions& o) {
  if (o.modality != "text") {
    throw InputError(
        "a spoken instruction (--audio) is pure language: its modality is text, got '" +
        o.modality + "'");
  }
  if (!IsWriter(o.planner)) {
    throw InputError(
        "a spoken instruction (--audio) needs a program writer (--planner offline, "
        "openai or replay), got '" +
        o.planner + "'");
  }
  if (!o.instruction.empty()) {
    throw InputError("give either --instruction or --audio, not both");
  }
}

}  // namespace

Draft DraftProgram(const EpisodeOptions& o) {
  ValidateOptions(o);
  if (!IsWriter(o.planner)) {
    throw InputError("only a program writer (offline, openai, replay) drafts a program, not '" +
                     o.planner + "'");
  }
  tasks::EpisodeSpec spec = tasks::FindTask(o.task).Sample(assets::ParseLevel(o.level), o.seed);
  llm::Request request = FirstRequest(PromptFor(spec, o), o);
  Draft d;
  try {
    llm::Answer answer = Writer(o)->Write(request);
    d.program = answer.program;
    if (!answer.declined.empty()) d.error = answer.declined;
  } catch (const llm::WriteFailure& e) {
    d.error = e.what();
  }
  return d;
}

std::string EpisodePrompt(const EpisodeOptions& o) {
  ValidateOptions(o);
  tasks::EpisodeSpec spec = tasks::FindTask(o.task).Sample(assets::ParseLevel(o.level), o.seed);
  return llm::BuildPrompt(PromptFor(spec, o));
}

llm::PromptInput PromptFor(const tasks::EpisodeSpec& spec, const EpisodeOptions& o) {
  std::string instruction = Instruction(spec, o);
  int clicks = o.modality == "pointing" ? static_cast<int>(PointedPlaceholders(spec).size()) : 0;
  return {.instruction = instruction,
          .modality = o.modality,
          .style = o.prompt_style,
          .examples = o.prompt_examples,
          .images = InstructionImages(instruction, spec, o.modality),
          .clicks = clicks};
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

bool IsWriter(const std::string& planner) {
  return planner == "offline" || planner == "openai" || planner == "replay";
}

void ValidateOptions(const EpisodeOptions& o) {
  tasks::CheckLevel(tasks::FindTask(o.task).info(), assets::ParseLevel(o.level));
  if (!OneOf(o.modality, kModalities)) {
    throw InputError("unknown modality '" + o.modality + "'; accepted: multi, text, pointing");
  }
  if (!OneOf(o.planner, kPlanners)) {
    throw InputError("unknown planner '" + o.planner +
                     "'; accepted: offline, openai, replay, oracle, or --program FILE");
  }
  if (o.planner == "program" && o.program_file.empty() && o.program.empty()) {
    throw InputError("planner 'program' needs --program FILE");
  }
  if (o.attempts < 1 || o.attempts > 10) {
    throw InputError("--attempts must be from 1 to 10, got " + std::to_string(o.attempts));
  }
  if (!o.audio_file.empty()) ValidateSpoken(o);
  llm::CheckPromptOptions(
      {.modality = o.modality, .style = o.prompt_style, .examples = o.prompt_examples});
  // loads and checks the model files of sam and clip (once per process)
  perception::MakeSegmenter(o.segmenter, o.models);
  perception::MakeRetriever(o.retriever, o.models, o.retriever_vocabulary);
}

EpisodeRecord RunEpisode(const EpisodeOptions& options) {
  EpisodeOptions o = options;
  if (!o.program_file.empty() || !o.program.empty()) o.planner = "program";
  ValidateOptions(o);
  std::string program = o.program_file.empty() ? o.program : ReadProgram(o.program_file);
  CpuGate::Slot slot(o.cpu_gate.get());
  Stopwatch total;
  EpisodeRecord r;
  r.task = o.task;
  r.level = o.level;
  r.seed = o.seed;
  r.modality = o.modality;
  r.planner = o.planner;

  Stopwatch build;
  tasks::EpisodeSpec spec = tasks::FindTask(o.task).Sample(assets::ParseLevel(o.level), o.seed);
  if (o.turn_sweep_layout) tasks::TurnSweepLayout(spec);
  r.timings.world = build.ElapsedMs();
  std::optional<std::string> error;
  if (!o.audio_file.empty()) error = HearInstruction(spec, o, r);
  r.instruction = error ? o.instruction : Instruction(spec, o);
  build.Reset();
  tasks::Episode episode(std::move(spec), o.world);
  r.timings.world += build.ElapsedMs();

  // without an instruction to act on (nothing heard) the robot stays still
  if (!error) error = Act(episode, o, program, slot, r);
  r.attempts = static_cast<int>(r.tries.size());
  episode.Finish();
  r.success = episode.status().success;
  if (!r.success) r.failure = error ? *error : episode.status().failure;
  r.steps = episode.steps();
  r.timings.total = total.ElapsedMs();
  if (o.observer) o.observer->Finished(r);
  return r;
}

}  // namespace i2a::agent
