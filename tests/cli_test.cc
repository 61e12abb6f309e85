// The command-line contract: outputs, JSON layouts, exit statuses and one-line errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "i2a/core/fake_http_server.h"
#include "i2a/core/json.h"
#include "i2a/llm/fake_chat_server.h"

namespace {

struct Result {
  int status = -1;
  std::string out, err;
};

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// runs a shell command line, its stdout and stderr caught
Result RunShell(const std::string& command) {
  std::string dir = testing::TempDir();
  std::string out = dir + "/cli_out_" + std::to_string(getpid()),
              err = dir + "/cli_err_" + std::to_string(getpid());
  int raw = std::system(("(" + command + ") >" + out + " 2>" + err).c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, Slurp(out), Slurp(err)};
}

// runs `i2a ARGS` under `env ENV` (variables to set or -u NAME to unset)
Result RunI2a(const std::string& args, const std::string& env = "") {
  return RunShell("env " + env + " " + std::string(I2A_BINARY) + " " + args);
}

std::string ReplaceFirst(std::string text, const std::string& what, const std::string& with) {
  size_t at = text.find(what);
  if (at != std::string::npos) text.replace(at, what.size(), with);
  return text;
}

std::string Dir(const std::string& name) {
  std::string d = testing::TempDir() + "/cli_" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

TEST(Cli, TasksListsEveryTaskWithItsLevels) {
  Result r = RunI2a("tasks --json");
  ASSERT_EQ(r.status, 0) << r.err;
  i2a::Json tasks = i2a::ParseJson(r.out, "i2a tasks --json");
  ASSERT_EQ(tasks.size(), 17u);
  EXPECT_EQ(tasks[0]["name"], "visual_manipulation");
  EXPECT_EQ(tasks[0]["max_steps"], 3);
  EXPECT_EQ(tasks[0]["levels"], i2a::Json::array({"L1", "L2", "L3"}));
  EXPECT_EQ(tasks.back()["name"], "pick_in_order_then_restore");
  for (const i2a::Json& t : tasks) {
    if (t["name"] == "same_texture" || t["name"] == "novel_adj_and_noun" ||
        t["name"] == "sweep_without_touching") {
      EXPECT_EQ(t["levels"], i2a::Json::array({"L4"}));
    }
    // L3 lacks task 12
    if (t["name"] == "sweep_without_exceeding") {
      EXPECT_EQ(t["levels"], i2a::Json::array({"L1", "L2"}));
    }
  }
}

TEST(Cli, EpisodeJsonHasTheContractFields) {
  std::string d = Dir("episode");
  // the defaults: the offline writer, classic perception
  Result r = RunI2a("episode --task rotate --level L2 --seed 4 --json " + d + "/e.json");
  ASSERT_EQ(r.status, 0) << r.err;
  i2a::Json e = i2a::ParseJson(Slurp(d + "/e.json"), "e.json");
  std::vector<std::string> keys;
  for (const auto& [k, v] : e.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"task", "level", "seed", "modality", "planner",
                                            "instruction", "program", "attempts", "success",
                                            "failure", "steps", "timings_ms", "tries", "actions",
                                            "printed", "verifications"}));
  EXPECT_EQ(e["planner"], "offline");
  EXPECT_EQ(e["attempts"], 1);
  ASSERT_EQ(e["tries"].size(), 1u);
  EXPECT_EQ(e["tries"][0]["program"], e["program"]);
  EXPECT_TRUE(e["tries"][0]["error"].is_null());
  EXPECT_EQ(e["tries"][0]["usage"]["prompt_tokens"], 0);
  EXPECT_TRUE(e["tries"][0].contains("ms"));
  EXPECT_EQ(e["actions"].size(), 1u);
  EXPECT_EQ(e["task"], "rotate");
  EXPECT_EQ(e["level"], "L2");
  EXPECT_EQ(e["seed"], 4);
  EXPECT_TRUE(e["success"].get<bool>());
  EXPECT_TRUE(e["failure"].is_null());
  for (const char* stage : {"world", "render", "perception", "planning", "interpreter", "total"}) {
    EXPECT_TRUE(e["timings_ms"].contains(stage)) << stage;
  }
}

TEST(Cli, PromptPrintsWhatTheWriterIsSent) {
  Result r = RunI2a("prompt --task rotate --seed 3");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* part :
       {"Python libraries you may import:", "First Level: File IO", "Perception Modules",
        "Action Modules", "Third Level: Connect to Robotic Hardware",
        "PickPlace(pick, place, bounds, yaw_angle_degree=None",
        "def main_1() -> dict:", "Think step by step to carry out the instruction.",
        "Instruction: Rotate the "
        "{dragged_obj}",
        "templates['dragged_obj']", "Implement only main()"}) {
    EXPECT_NE(r.out.find(part), std::string::npos) << part;
  }
  // the ablation's styles leave out the examples or the API
  Result api = RunI2a("prompt --task rotate --seed 3 --prompt-style api");
  EXPECT_EQ(api.out.find("def main_1"), std::string::npos);
  EXPECT_NE(api.out.find("Perception Modules"), std::string::npos);
  Result examples = RunI2a("prompt --task rotate --seed 3 --prompt-style examples");
  EXPECT_NE(examples.out.find("def main_1"), std::string::npos);
  EXPECT_EQ(examples.out.find("Perception Modules"), std::string::npos);
  Result pointing = RunI2a("prompt --task visual_manipulation --modality pointing");
  EXPECT_NE(pointing.out.find("Instruction: Put this object into that one.\nThe user clicked 2 "
                              "points"),
            std::string::npos);
}

TEST(Cli, WriterOptionsAreCheckedBeforeAnyEpisode) {
  struct Case {
    const char* args;
    const char* message;
  };
  for (const Case& c : std::vector<Case>{
           {"episode --task rotate --prompt-style fancy", "unknown prompt style 'fancy'"},
           {"episode --task rotate --attempts 0", "--attempts must be from 1 to 10"},
           {"episode --task rotate --planner gpt", "unknown planner 'gpt'"},
           {"episode --task rotate --planner replay", "planner 'replay' needs --replay FILE"},
           {"episode --task rotate --planner openai --model m",
            "give --llm-url URL or set OPENAI_BASE_URL"},
           {"episode --task rearrange --modality pointing", "cannot be pointed at"},
       }) {
    SCOPED_TRACE(c.args);
    Result r = RunI2a(c.args, "-u OPENAI_BASE_URL");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
}

TEST(Cli, TheApiKeyNeverReachesAnyOutput) {
  const std::string key = "sk-cli-8d1e5b2a90c4f7";
  i2a::llm::FakeChatServer server;
  server.Push({.status = 401, .body = "invalid key " + key});
  std::string d = Dir("key");
  Result r = RunI2a("episode --task visual_manipulation --planner openai --model m --llm-url " +
                        server.url() + " --json " + d + "/e.json --llm-cache " + d + "/cache.jsonl",
                    "OPENAI_API_KEY=" + key);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("failure: llm: HTTP 401"), std::string::npos) << r.out;
  ASSERT_EQ(server.received().size(), 1u);
  EXPECT_EQ(server.received()[0].headers.find("Authorization")->second, "Bearer " + key);
  for (const std::string& text : {r.out, r.err, Slurp(d + "/e.json"), Slurp(d + "/cache.jsonl")}) {
    EXPECT_EQ(text.find(key), std::string::npos) << text;
  }
}

TEST(Cli, BenchWritesResultsAndSummary) {
  std::string d = Dir("bench");
  Result r = RunI2a(
      "bench --tasks rotate,rearrange --levels L1,L3 --episodes 3 --planner oracle "
      "--jobs 2 --out " +
      d);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream lines(d + "/results.jsonl");
  int n = 0;
  for (std::string line; std::getline(lines, line);) ++n;
  EXPECT_EQ(n, 12);
  i2a::Json s = i2a::ParseJson(Slurp(d + "/summary.json"), "summary.json");
  EXPECT_EQ(s["episodes"], 12);
  EXPECT_EQ(s["by_task"]["rotate"]["L3"]["n"], 3);
  EXPECT_TRUE(s["timings_ms"]["total"].contains("p90"));
  // a rerun has nothing left to do
  Result again = RunI2a(
      "bench --tasks rotate,rearrange --levels L1,L3 --episodes 3 --planner "
      "oracle --out " +
      d);
  EXPECT_NE(again.out.find("ran 0 episodes, skipped 12"), std::string::npos) << again.out;
}

TEST(Cli, BenchKeepsTracesOfFailedEpisodesAndLinksThem) {
  std::string d = Dir("bench_traces");
  // a fixed wrong program: every episode fails on the task's check
  Result r = RunI2a("bench --tasks visual_manipulation --levels L1 --seeds 3,4 --program " +
                    std::string(I2A_SOURCE_DIR) + "/tests/browser/wrong_container.py " +
                    "--trace-failures --trace " + d + "/all --out " + d + "/out");
  ASSERT_EQ(r.status, 0) << r.err;
  std::string md = Slurp(d + "/out/summary.md");
  ASSERT_NE(md.find("# Traces of failed episodes"), std::string::npos) << md;
  for (const char* seed : {"3", "4"}) {
    std::string name = std::string("visual_manipulation_L1_") + seed + "_multi";
    EXPECT_TRUE(std::filesystem::is_regular_file(d + "/out/traces/" + name + "/index.html"));
    EXPECT_TRUE(std::filesystem::is_regular_file(d + "/all/" + name + "/index.html"));
    EXPECT_NE(md.find("[" + name + "](traces/" + name + "/index.html)"), std::string::npos) << md;
  }
  // both failed the same way: one row of the traces table, counting two
  EXPECT_NE(md.find(" | 2 | [visual_manipulation_L1_3_multi]"), std::string::npos) << md;
}

// bad input: exit 2 and one line on stderr starting "error:"
void ExpectUsageError(const std::string& args, const std::string& mention) {
  Result r = RunI2a(args);
  EXPECT_EQ(r.status, 2) << args;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
}

// --tasks all runs the pairs that exist and says which it skipped; a named pair must exist
TEST(Cli, BenchSkipsThePairsNoLevelDefines) {
  std::string d = Dir("bench_pairs");
  Result r = RunI2a("bench --tasks all --levels L4 --seeds 0 --planner oracle --out " + d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("ran 4 episodes"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("note: skipping the pairs no level defines: visual_manipulation L4"), 0u)
      << r.err;
  ExpectUsageError("bench --tasks same_texture --levels L1 --seeds 0 --out " + d + "/x",
                   "no such task and level: same_texture L1");
}

// `text` spoken by espeak-ng into `path`
void Speak(const std::string& text, const std::string& path) {
  std::string cmd = "espeak-ng -v en-us -s 150 -w " + path + " '" + text + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

// a file of `text` in the test's folder `dir`
std::string WriteFile(const std::string& dir, const std::string& name, const std::string& text) {
  std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Cli, AProgramFileThatDefinesNoMainFailsTheCheckNamingItsFunctions) {
  std::string d = Dir("no_main");
  // the paper's own typo: main_5 spelt mian_5, so nothing would run
  std::string program = WriteFile(d, "p.py",
                                  "def mian_5():\n"
                                  "    image = GetObsImage(obs)\n"
                                  "    return RobotExecution(DistractorActions(SAM(image), []))\n");
  Result r = RunI2a("episode --task visual_manipulation --program " + program + " --json " + d +
                    "/e.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string why =
      "check: the program defines no main() and does nothing at its top level; it defines "
      "mian_5(): name the one to run main()";
  EXPECT_NE(r.out.find("failure: " + why + " in 0 steps"), std::string::npos) << r.out;
  i2a::Json e = i2a::ParseJson(Slurp(d + "/e.json"), "e.json");
  EXPECT_EQ(e["failure"], why);
  EXPECT_EQ(e["tries"][0]["error"], why);
}

TEST(Cli, WhatAProgramPrintsGoesToStderrAndTheRecord) {
  std::string d = Dir("printed");
  std::string program = WriteFile(d, "p.py",
                                  "print('top level', 1)\n"
                                  "def main():\n"
                                  "    print('masks:', len(SAM(GetObsImage(obs))))\n"
                                  "    print('two\\nlines')\n");
  Result r = RunI2a("episode --task visual_manipulation --program " + program + " --json " + d +
                    "/e.json");
  ASSERT_EQ(r.status, 0) << r.err;
  // stdout stays the outcome line
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_EQ(r.out.rfind("visual_manipulation L1 seed 0: failure: ", 0), 0u) << r.out;
  i2a::Json e = i2a::ParseJson(Slurp(d + "/e.json"), "e.json");
  ASSERT_EQ(e["printed"].size(), 4u) << e["printed"];
  EXPECT_EQ(e["printed"][0], "top level 1");
  EXPECT_EQ(e["printed"][1].get<std::string>().rfind("masks: ", 0), 0u);
  EXPECT_EQ(e["printed"][2], "two");
  EXPECT_EQ(e["printed"][3], "lines");
  std::string expected;
  for (const i2a::Json& line : e["printed"])
    expected += "program: " + line.get<std::string>() + "\n";
  EXPECT_EQ(r.err, expected);
}

TEST(Cli, SeedsThatAreNotWholeNumbersInRangeAreRefused) {
  std::string d = Dir("seeds");
  // CLI11 alone would wrap -1 around to 2^64 - 1
  ExpectUsageError("episode --task rotate --seed -1",
                   "--seed: a seed is a whole number from 0 to 18446744073709551615, got '-1'");
  ExpectUsageError("episode --task rotate --seed 18446744073709551616", "--seed");
  ExpectUsageError("episode --task rotate --seed 0x10", "--seed");
  // every command that takes a seed
  ExpectUsageError("prompt --task rotate --seed -1", "--seed");
  ExpectUsageError("render --task rotate --seed -1 --out " + d, "--seed");
  ExpectUsageError("bench --tasks rotate --seeds 3--1 --out " + d + "/b", "--seeds");
  ExpectUsageError("perceive --tasks rotate --seeds -1 --json " + d + "/p.json", "--seeds");
  // the largest seed is a seed
  Result largest = RunI2a("prompt --task rotate --seed 18446744073709551615");
  EXPECT_EQ(largest.status, 0) << largest.err;
}

// the offline writer's program for an episode: the answer a fake chat model gives
std::string OfflineProgram(const std::string& episode_args) {
  // a folder of this process: tests run in parallel share the temporary folder
  std::string json = Dir("offline_program_" + std::to_string(getpid())) + "/e.json";
  Result r = RunI2a("episode " + episode_args + " --json " + json);
  EXPECT_EQ(r.status, 0) << r.err;
  return i2a::ParseJson(Slurp(json), json)["program"].get<std::string>();
}

std::string Fenced(const std::string& program) { return "```python\n" + program + "```\n"; }

TEST(Cli, AReplayAnswersAsTheModelItsFileWasRecordedWith) {
  std::string d = Dir("replay_model");
  std::string answers = d + "/answers.jsonl";
  i2a::llm::FakeChatServer server;
  server.Push({.body = i2a::llm::ChatReply(Fenced(OfflineProgram("--task rotate")))});
  Result live = RunI2a("episode --task rotate --planner openai --model mock --llm-url " +
                           server.url() + " --llm-cache " + answers,
                       "OPENAI_API_KEY=sk-test");
  ASSERT_EQ(live.status, 0) << live.err;
  ASSERT_NE(live.out.find(": success in"), std::string::npos) << live.out;
  // without --model the file's model is asked for, and the recorded answer replays
  Result replay = RunI2a("episode --task rotate --planner replay --replay " + answers);
  ASSERT_EQ(replay.status, 0) << replay.err;
  EXPECT_NE(replay.out.find(": success in"), std::string::npos) << replay.out;
  EXPECT_EQ(server.received().size(), 1u);
  // another model is refused before any episode, naming the recorded one
  const std::string other = "was recorded with model 'mock', not 'gpt-4o'";
  ExpectUsageError("episode --task rotate --planner replay --model gpt-4o --replay " + answers,
                   other);
  ExpectUsageError("bench --tasks rotate --episodes 2 --planner replay --model gpt-4o --replay " +
                       answers + " --out " + d + "/bench",
                   other);
}

// the commands of README's "First run" block, their continuation lines joined and the
// comments after them dropped
std::vector<std::string> FirstRunCommands() {
  std::string readme = Slurp(std::string(I2A_SOURCE_DIR) + "/README.md");
  size_t section = readme.find("\n## First run\n");
  size_t open = readme.find("```\n", section);
  size_t close = readme.find("\n```", open + 4);
  EXPECT_NE(section, std::string::npos);
  EXPECT_NE(close, std::string::npos);
  std::istringstream block(readme.substr(open + 4, close - open - 4));
  std::vector<std::string> commands;
  std::string command;
  bool continued = false;
  for (std::string line; std::getline(block, line);) {
    if (!continued) {
      if (line.rfind("$ ", 0) != 0) continue;  // what a command printed
      command.clear();
      line = line.substr(2);
    }
    line = line.substr(0, line.find("  #"));
    line.erase(line.find_last_not_of(' ') + 1);
    continued = !line.empty() && line.back() == '\\';
    if (continued) line.pop_back();
    command += line.substr(command.empty() ? 0 : line.find_first_not_of(' '));
    if (!continued) commands.push_back(command);
  }
  return commands;
}

// the command a Makefile target runs (its one recipe line) once the target's build is done, as
// `make` runs it with the default BUILD (make itself would configure and build first)
std::string MakeRecipe(const std::string& target) {
  std::string makefile = Slurp(std::string(I2A_SOURCE_DIR) + "/Makefile");
  size_t rule = makefile.find("\n" + target + ":");
  size_t tab = makefile.find("\n\t", rule);
  std::string recipe = makefile.substr(tab + 2, makefile.find('\n', tab + 2) - tab - 2);
  return ReplaceFirst(recipe, "$(BUILD)", "build");
}

// the value of `--option` in a command line, empty when it has none
std::string OptionValue(const std::string& command, const std::string& option) {
  size_t at = command.find(" " + option + " ");
  if (at == std::string::npos) return "";
  size_t start = at + option.size() + 2;
  return command.substr(start, command.find(' ', start) - start);
}

// Every command of README's first run, run from a fresh folder as from the repository's root
// (its tests/ linked there), does what the text beside it says: an episode succeeds (the
// openai one against a fake chat server answering as a model would, with the offline writer's
// program), the demo's episode too, and every file or folder a command names is written.
TEST(Cli, EveryCommandOfTheReadmesFirstRunDoesWhatItSays) {
  std::string root = Dir("first_run");
  std::filesystem::create_directory_symlink(std::string(I2A_SOURCE_DIR) + "/tests",
                                            root + "/tests");
  i2a::llm::FakeChatServer server;
  server.Push({.body = i2a::llm::ChatReply(Fenced(OfflineProgram("--task rotate")))});
  std::vector<std::string> commands = FirstRunCommands();
  ASSERT_GE(commands.size(), 12u);
  for (const std::string& command : commands) {
    SCOPED_TRACE(command);
    std::string shell = command == "make demo" ? MakeRecipe("demo") : command;
    shell = ReplaceFirst(shell, "OPENAI_API_KEY=...", "OPENAI_API_KEY=sk-first-run");
    shell = ReplaceFirst(shell, "build/i2a", I2A_BINARY);
    if (std::string url = OptionValue(shell, "--llm-url"); !url.empty()) {
      shell = ReplaceFirst(shell, url, server.url());
    }
    Result r = RunShell("cd " + root + " && " + shell);
    ASSERT_EQ(r.status, 0) << r.err;
    if (command == "make demo") {
      EXPECT_NE(r.out.find("\noutcome: success in"), std::string::npos) << r.out;
    }
    if (command.rfind("build/i2a episode", 0) == 0 ||
        command.find(" build/i2a episode") != std::string::npos) {
      EXPECT_NE(r.out.find(": success in"), std::string::npos) << r.out;
    }
    for (const char* option : {"--json", "--out", "--pictures", "--llm-cache"}) {
      std::string path = OptionValue(shell, option);
      if (!path.empty()) EXPECT_TRUE(std::filesystem::exists(root + "/" + path)) << path;
    }
  }
  EXPECT_EQ(server.received().size(), 1u);
}

TEST(Cli, ASpokenEpisodeFollowsWhatItHeard) {
  std::string d = Dir("spoken");
  Speak("Rotate the granite heart 60 degrees.", d + "/rotate_L1_6.wav");
  Result r = RunI2a("episode --task rotate --seed 6 --audio " + d + "/rotate_L1_6.wav --json " + d +
                    "/e.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("heard (offline, confidence 0.9"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"rotate the granite heart sixty degrees\""), std::string::npos) << r.out;
  i2a::Json e = i2a::ParseJson(Slurp(d + "/e.json"), "e.json");
  std::vector<std::string> keys;
  for (const auto& [k, v] : e.items()) keys.push_back(k);
  EXPECT_EQ(std::vector<std::string>(keys.begin() + 5, keys.begin() + 10),
            (std::vector<std::string>{"instruction", "audio", "transcript", "task_instruction",
                                      "program"}));
  EXPECT_EQ(e["modality"], "text");
  EXPECT_EQ(e["instruction"], "rotate the granite heart sixty degrees");
  EXPECT_EQ(e["transcript"]["asr"], "offline");
  EXPECT_EQ(e["task_instruction"], "Rotate the granite heart 60 degrees.");
  EXPECT_TRUE(e["success"].get<bool>()) << e["failure"];

  // a bench finds each episode's recording as DIR/TASK_LEVEL_SEED.wav
  Result bench = RunI2a("bench --tasks rotate --seeds 6 --audio-dir " + d + " --out " + d + "/b");
  ASSERT_EQ(bench.status, 0) << bench.err;
  i2a::Json line = i2a::ParseJson(Slurp(d + "/b/results.jsonl"), "results.jsonl");
  EXPECT_EQ(line["transcript"]["text"], e["instruction"]);
  ExpectUsageError("bench --tasks rotate --seeds 6,7 --audio-dir " + d + " --out " + d + "/b2",
                   "has no recording for 1 of the 2 episodes");
  ExpectUsageError("episode --task rotate --audio " + d + "/none.wav", "cannot read audio file");
  ExpectUsageError("episode --task rotate --modality multi --audio " + d + "/rotate_L1_6.wav",
                   "its modality is text");
  ExpectUsageError("episode --task rearrange --audio " + d + "/rotate_L1_6.wav",
                   "cannot be spoken");
}

TEST(Cli, ASpokenInstructionCanBeHeardByATranscriptionServer) {
  const std::string key = "sk-asr-5c9e1f0b7d";
  i2a::FakeHttpServer server;
  server.Push({.body = R"({"text": "Rotate the granite heart 60 degrees."})"});
  std::string d = Dir("asr");
  Speak("Rotate the granite heart 60 degrees.", d + "/r.wav");
  // the transcription server is the chat server's when --asr-url is not given
  Result r = RunI2a("episode --task rotate --seed 6 --audio " + d +
                        "/r.wav --asr openai --asr-model whisper-1 --json " + d + "/e.json",
                    "OPENAI_API_KEY=" + key + " OPENAI_BASE_URL=" + server.url());
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(server.received().size(), 1u);
  const i2a::ReceivedRequest sent = server.received()[0];
  EXPECT_EQ(sent.path, "/v1/audio/transcriptions");
  EXPECT_EQ(sent.headers.find("Authorization")->second, "Bearer " + key);
  EXPECT_EQ(sent.files.find("model")->second.content, "whisper-1");
  i2a::Json e = i2a::ParseJson(Slurp(d + "/e.json"), "e.json");
  EXPECT_EQ(e["transcript"]["asr"], "openai");
  EXPECT_TRUE(e["transcript"]["confidence"].is_null());
  EXPECT_TRUE(e["success"].get<bool>()) << e["failure"];
  for (const std::string& text : {r.out, r.err, Slurp(d + "/e.json")}) {
    EXPECT_EQ(text.find(key), std::string::npos) << text;
  }
}

TEST(Cli, RenderWritesViewsAndPromptAssets) {
  std::string d = Dir("render");
  Result r = RunI2a("render --task visual_manipulation --seed 2 --out " + d);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"top.png", "front.png", "overview.png", "dragged_obj_top.png",
                        "dragged_obj_front.png", "base_obj_top.png", "base_obj_front.png"}) {
    EXPECT_TRUE(std::filesystem::exists(d + "/" + f)) << f;
  }
}

TEST(Cli, BadInputExitsTwoWithOneLine) {
  ExpectUsageError("episode --task rotat", "unknown task 'rotat'");
  ExpectUsageError("episode --task rotate --level L9", "L9");
  ExpectUsageError("episode --task rotate --level L4", "has no level L4");
  ExpectUsageError("episode --task rotate --modality smell", "unknown modality 'smell'");
  ExpectUsageError("episode --task rearrange --modality text", "no pure-language prompt");
  ExpectUsageError("bench --tasks six --levels L1 --out /tmp/x", "--episodes or --seeds");
  ExpectUsageError("bench --tasks six --levels L1 --episodes 1 --shard 3/2 --out /tmp/x",
                   "--shard");
  ExpectUsageError("episode", "--task");
  ExpectUsageError("render --out /tmp/x", "exactly one of --task NAME or --catalogue");
  ExpectUsageError("render --catalogue --task rotate --out /tmp/x", "excludes");
  ExpectUsageError("perceive --tasks rotate --levels L1 --json /tmp/x.json",
                   "--episodes or --seeds");
  ExpectUsageError("perceive --tasks rotate --episodes 1 --segmenter sam --json /tmp/x.json",
                   "sam");
  ExpectUsageError("perceive --tasks rotate --episodes 1 --segmenter watershed --json /tmp/x.json",
                   "unknown segmenter 'watershed'; accepted: classic, oracle, sam");
}

#ifdef I2A_TORCH_REFERENCE_DIR
// the sam and clip backends with the tiny random models of the torch tests' reference (made by
// src/i2a/perception/torch/reference.py): their numbers mean nothing, the runs must complete
// (a file of the reference in place of the CLIP model or vocabulary when given)
std::string TinyModels(const std::string& clip_model = "clip.pt",
                       const std::string& clip_vocab = "vocab.txt.gz") {
  std::string r = I2A_TORCH_REFERENCE_DIR;
  return " --segmenter sam --sam-encoder " + r + "/sam_encoder.pt --sam-decoder " + r +
         "/sam_decoder.pt --retriever clip --clip-model " + r + "/" + clip_model +
         " --clip-vocab " + r + "/" + clip_vocab + " ";
}

TEST(Cli, SamAndClipRunPerceiveAndBenchEndToEnd) {
  std::string d = Dir("torch_models");
  Result p = RunI2a("perceive --tasks visual_manipulation --levels L1 --seeds 0" + TinyModels() +
                    "--json " + d + "/perceive.json");
  ASSERT_EQ(p.status, 0) << p.err;
  i2a::Json report = i2a::ParseJson(Slurp(d + "/perceive.json"), "perceive.json");
  EXPECT_EQ(report["settings"]["segmenter"], "sam");
  EXPECT_EQ(report["settings"]["retriever"], "clip");
  EXPECT_EQ(report["settings"]["models"]["clip_vocab"],
            std::string(I2A_TORCH_REFERENCE_DIR) + "/vocab.txt.gz");
  EXPECT_TRUE(report["segmentation"]["objects"].is_number());
  // a pointing episode: the clicks become point prompts
  Result b = RunI2a("bench --tasks visual_manipulation --levels L1 --seeds 0 --modality pointing" +
                    TinyModels() + "--out " + d + "/bench");
  ASSERT_EQ(b.status, 0) << b.err;
  i2a::Json record = i2a::ParseJson(Slurp(d + "/bench/results.jsonl"), "results.jsonl");
  EXPECT_EQ(record["task"], "visual_manipulation");
  i2a::Json config = i2a::ParseJson(Slurp(d + "/bench/config.json"), "config.json");
  EXPECT_EQ(config["sam-encoder"], std::string(I2A_TORCH_REFERENCE_DIR) + "/sam_encoder.pt");
}

TEST(Cli, BadModelFilesExitTwoBeforeAnyEpisode) {
  std::string d = Dir("torch_bad");
  ExpectUsageError("perceive --tasks rotate --levels L1 --seeds 0" +
                       TinyModels("not_torchscript.pt") + "--json " + d + "/p.json",
                   "is not a TorchScript archive");
  EXPECT_EQ(Slurp(d + "/p.json"), "");  // opened to be sure it can be written, nothing in it
  ExpectUsageError("bench --tasks rotate --levels L1 --seeds 0" + TinyModels() +
                       "--device cuda --out " + d + "/b",
                   "--device cuda");
  EXPECT_FALSE(std::filesystem::exists(d + "/b/results.jsonl"));
  ExpectUsageError("episode --task rotate" + TinyModels("clip.pt", "not_merges.txt"),
                   "not a CLIP merges file");
}
#endif

TEST(Cli, BenchRefusesBadInputBeforeAnyEpisode) {
  std::string d = Dir("bench_bad");
  const std::string grid = "bench --tasks rotate --levels L1 --planner oracle ";
  ExpectUsageError(grid + "--episodes 0 --out " + d + "/a", "--episodes");
  ExpectUsageError(grid + "--seeds '' --out " + d + "/a", "--seeds: no seed");
  ExpectUsageError(grid + "--seeds , --out " + d + "/a", "--seeds");
  ExpectUsageError(grid + "--episodes 2 --shard 3/2 --out " + d + "/a", "0 <= I < N");
  ExpectUsageError(grid + "--episodes 2 --shard 1 --out " + d + "/a", "expected I/N");
  ExpectUsageError(grid + "--episodes 2 --program " + d + "/missing.py --out " + d + "/a",
                   "cannot read program file");
  EXPECT_FALSE(std::filesystem::exists(d + "/a/results.jsonl"));
  std::ofstream(d + "/file") << "not a folder";
  ExpectUsageError(grid + "--episodes 2 --out " + d + "/file/run",
                   "cannot make the folder '" + d + "/file/run'");

  // a folder made with other options
  ASSERT_EQ(RunI2a(grid + "--episodes 2 --out " + d + "/run").status, 0);
  for (const char* other :
       {"--planner offline", "--planner oracle --modality pointing",
        "--planner oracle --segmenter oracle", "--planner oracle --retriever oracle",
        "--planner oracle --no-preprocess", "--planner oracle --prompt-style api",
        "--planner oracle --attempts 2",
        "--planner oracle --instruction 'Rotate the {dragged_obj} by 30 degrees.'"}) {
    ExpectUsageError("bench --tasks rotate --levels L1 --episodes 2 --out " + d + "/run " + other,
                     "holds results of a run with other options");
  }
  std::ifstream lines(d + "/run/results.jsonl");
  EXPECT_EQ(
      std::count(std::istreambuf_iterator<char>(lines), std::istreambuf_iterator<char>(), '\n'), 2);
}

TEST(Cli, BenchShowsItsProgressOnStderr) {
  std::string d = Dir("bench_progress");
  Result r = RunI2a("bench --tasks rotate --levels L1 --episodes 4 --planner oracle --out " + d);
  ASSERT_EQ(r.status, 0) << r.err;
  // not a terminal: plain lines, the last at the end
  EXPECT_NE(r.err.find("bench: 4/4 episodes, 100.0% success, "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("ran 4 episodes"), std::string::npos) << r.out;
}

// the commands of docs/cluster.md, with a small grid: shard I of 3 into shard-I, then the merge
TEST(Cli, ShardsRunAsTheClusterDocsSayMergeIntoOneRun) {
  std::string d = Dir("cluster");
  const std::string grid =
      "--tasks visual_manipulation,rotate --levels L1,L2 --episodes 4 "
      "--planner oracle";
  for (int index = 0; index < 3; ++index) {
    std::string i = std::to_string(index);
    Result r = RunI2a("bench " + grid + " --shard " + i + "/3 --out " + d + "/shard-" + i);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  Result merged = RunI2a("bench --merge " + d + "/shard-* --out " + d + "/merged");
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_NE(merged.out.find("merged 16 episodes from 3 folders"), std::string::npos) << merged.out;
  ASSERT_EQ(RunI2a("bench " + grid + " --out " + d + "/whole").status, 0);

  auto records = [](const std::string& dir) {
    std::map<std::string, std::string> out;
    std::ifstream in(dir + "/results.jsonl");
    for (std::string line; std::getline(in, line);) {
      i2a::Json r = i2a::ParseJson(line, dir);
      r.erase("timings_ms");
      std::string key = r["task"].get<std::string>() + "|" + r["level"].get<std::string>() + "|" +
                        r["seed"].dump();
      EXPECT_TRUE(out.emplace(key, r.dump()).second) << "twice: " << key;
    }
    return out;
  };
  EXPECT_EQ(records(d + "/merged").size(), 16u);
  EXPECT_EQ(records(d + "/merged"), records(d + "/whole"));
  i2a::Json a = i2a::ParseJson(Slurp(d + "/merged/summary.json"), "merged");
  i2a::Json b = i2a::ParseJson(Slurp(d + "/whole/summary.json"), "whole");
  a.erase("timings_ms");
  b.erase("timings_ms");
  EXPECT_EQ(a, b);
}

TEST(Cli, MergeTakesOnlyFoldersAndOut) {
  std::string d = Dir("merge_bad");
  ASSERT_EQ(RunI2a("bench --tasks rotate --episodes 2 --planner oracle --out " + d + "/a").status,
            0);
  ExpectUsageError("bench --merge " + d + "/a --tasks rotate --out " + d + "/m",
                   "--merge excludes --tasks");
  ExpectUsageError("bench --merge " + d + "/a --episodes 3 --out " + d + "/m",
                   "--merge excludes --episodes");
  ExpectUsageError("bench --merge " + d + "/a --shard 0/2 --out " + d + "/m",
                   "--merge excludes --shard");
  ExpectUsageError("bench --merge " + d + "/a --planner offline --out " + d + "/m",
                   "--merge excludes --planner");
  ExpectUsageError("bench --merge " + d + "/a " + d + "/none --out " + d + "/m",
                   "holds no results.jsonl");
  EXPECT_FALSE(std::filesystem::exists(d + "/m"));
}

TEST(Cli, AnOutputPathThatCannotBeWrittenIsRefusedBeforeTheRun) {
  std::string dir = Dir("unwritable");
  std::string file = dir + "/a_file";
  std::ofstream(file) << "not a folder";
  // the JSON would go into a folder that is a file
  ExpectUsageError(
      "perceive --tasks six --levels L1,L2,L3 --episodes 100 --json " + file + "/perceive.json",
      "cannot make the folder '" + file + "'");
  ExpectUsageError("episode --task rotate --json " + file + "/episode.json", file);
  ExpectUsageError("render --task rotate --out " + file + "/views", file);
  // a folder that does not exist yet is made
  Result ok = RunI2a("perceive --tasks rotate --levels L1 --seeds 0 --json " + dir +
                     "/new/folder/perceive.json");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/new/folder/perceive.json"));
}

}  // namespace
