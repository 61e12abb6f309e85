#include "i2a/agent/episode_runner.h"

#include "i2a/core/error.h"
#include "i2a/core/timer.h"
#include "i2a/tasks/episode.h"
#include "i2a/tasks/task.h"

namespace i2a::agent {
namespace {

const char* const kModalities[] = {"multi", "text", "pointing"};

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
  episode.Finish();
}

}  // namespace

void ValidateOptions(const EpisodeOptions& o) {
  tasks::FindTask(o.task);
  assets::ParseLevel(o.level);
  bool known = false;
  for (const char* m : kModalities) known = known || o.modality == m;
  if (!known) {
    throw InputError("unknown modality '" + o.modality + "'; accepted: multi, text, pointing");
  }
  if (o.planner != "oracle") {
    throw InputError("unknown planner '" + o.planner + "'; accepted: oracle");
  }
}

EpisodeRecord RunEpisode(const EpisodeOptions& o) {
  ValidateOptions(o);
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

  RunOracle(episode, r.timings);
  r.success = episode.status().success;
  if (!r.success) r.failure = episode.status().failure;
  r.steps = episode.steps();
  r.timings.total = total.ElapsedMs();
  return r;
}

}  // namespace i2a::agent
