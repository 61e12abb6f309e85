#include "i2a/bench/run_config.h"

#include <cstdio>
#include <fstream>
#include <set>

#include "i2a/bench/results_file.h"

namespace i2a::bench {
namespace {

// FNV-1a, 64 bits: a stable fingerprint of a program's text (not a defence against anyone)
std::string Fingerprint(const std::string& text) {
  uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char hex[32];
  std::snprintf(hex, sizeof(hex), "fnv1a64:%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

// the one value of a field over the records, or the sorted list of its values
Json FieldOverRecords(const std::vector<Json>& records, const char* field) {
  std::set<std::string> values;
  for (const Json& r : records) values.insert(r.at(field).get<std::string>());
  if (values.size() == 1) return *values.begin();
  return Json(std::vector<std::string>(values.begin(), values.end()));
}

std::string ConfigPath(const std::string& dir) { return dir + "/config.json"; }

}  // namespace

Json RunConfig(const agent::EpisodeOptions& e) {
  std::string program = e.program_file.empty() ? "" : agent::ReadProgram(e.program_file);
  perception::ModelFiles models = perception::UsedModelFiles(e.segmenter, e.retriever, e.models);
  return {{"planner", e.program_file.empty() ? e.planner : "program"},
          {"modality", e.modality},
          {"instruction", e.instruction},
          {"program", e.program_file},
          {"program-text", program.empty() ? "" : Fingerprint(program)},
          {"segmenter", e.segmenter},
          {"retriever", e.retriever},
          {"sam-encoder", models.sam_encoder},
          {"sam-decoder", models.sam_decoder},
          {"clip-model", models.clip_model},
          {"clip-vocab", models.clip_vocab},
          {"no-preprocess", !e.processing.preprocess},
          {"no-postprocess", !e.processing.postprocess},
          {"prompt-style", e.prompt_style},
          {"prompt-examples", e.prompt_examples},
          {"attempts", e.attempts},
          {"no-verify", !e.verify},
          {"model", e.writer.model},
          {"temperature", e.writer.temperature},
          {"max-tokens", e.writer.max_tokens},
          {"replay", e.writer.replay_file},
          {"scale", e.world.scale}};
}

Json StoredConfig(const std::string& dir, const std::vector<Json>& records) {
  std::ifstream in(ConfigPath(dir));
  if (in) {
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return ParseJson(text, ConfigPath(dir));
  }
  if (records.empty()) return nullptr;
  return {{"planner", FieldOverRecords(records, "planner")},
          {"modality", FieldOverRecords(records, "modality")}};
}

void WriteConfig(const std::string& dir, const Json& config) {
  ReplaceFile(ConfigPath(dir), config.dump(2) + "\n");
}

std::string ConfigDifference::Describe(const std::string& a_name, const std::string& b_name) const {
  return key + " " + a.dump() + " in " + a_name + ", " + b.dump() + " in " + b_name;
}

std::optional<ConfigDifference> FindConfigDifference(const Json& a, const Json& b) {
  if (a.is_null() || b.is_null()) return std::nullopt;
  for (const auto& [key, value] : a.items()) {
    if (b.contains(key) && b[key] != value) return ConfigDifference{key, value, b[key]};
  }
  return std::nullopt;
}

}  // namespace i2a::bench
