// The interpreter against CPython (Debian's /usr/bin/python3): generated programs in the
// supported subset, and the fuzzer's corpus where CPython parses it, must print the same and end
// with the same exception type. tests/differential/programs.py writes the programs and what
// CPython did with them (one python3 process for a whole batch); this test runs each in the
// interpreter and compares.
//
//   I2A_DIFF_SEED=7 I2A_DIFF_COUNT=20000 build/tests/i2a_differential_tests   # a longer run
//
// A mismatch names the program's seed: `programs.py generate --seed 7 --only 123 --show`
// prints it again.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "i2a/core/json.h"
#include "i2a/script/interpreter.h"

namespace {

namespace fs = std::filesystem;
using i2a::script::Interpreter;
using i2a::script::RunResult;

constexpr const char* kPython = "/usr/bin/python3";

int64_t EnvInt(const char* name, int64_t fallback) {
  const char* text = std::getenv(name);
  return text && *text ? std::strtoll(text, nullptr, 10) : fallback;
}

std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// CPython's record of every program `arguments` asks programs.py for
std::vector<i2a::Json> CPythonRecords(const std::string& arguments) {
  std::string command = std::string("PYTHONHASHSEED=0 ") + kPython + " " +
                        Quote(std::string(I2A_SOURCE_DIR) + "/tests/differential/programs.py") +
                        " " + arguments;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  EXPECT_TRUE(pipe) << command;
  std::string text;
  char buffer[65536];
  while (pipe && !std::feof(pipe.get())) {
    size_t n = std::fread(buffer, 1, sizeof buffer, pipe.get());
    text.append(buffer, n);
    if (n == 0) break;
  }
  std::vector<i2a::Json> records;
  size_t start = 0;
  for (size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    records.push_back(i2a::ParseJson(text.substr(start, end - start), "programs.py output"));
  }
  return records;
}

// What the interpreter did with a program, in the terms of CPython's record.
struct Outcome {
  std::string output;
  std::string error;  // exception type, empty when none
  std::string message;
};

Outcome RunHere(const std::string& source, const i2a::script::Limits& limits) {
  Interpreter interp(limits);
  RunResult r = interp.Run(source, "<program>");
  return {r.output, r.ok ? "" : r.error_type, r.error};
}

constexpr const char* kIntsAre64Bit = "ints are 64-bit";

// Why a difference is no bug: a documented difference of the subset (README's list), or a limit
// the interpreter has and CPython does not. Empty when it is a bug.
std::string KnownDifference(const Outcome& here, const std::string& cpython_output,
                            const std::string& cpython_error) {
  if (here.error == "SandboxError") return "refused by the sandbox";
  if (here.error == "SyntaxError" && cpython_error != "SyntaxError" &&
      here.message.find("invalid character") != std::string::npos) {
    return "identifiers are ASCII";
  }
  if (here.error == "ResourceError") return "a limit of the interpreter";
  if (here.error == "OverflowError" && here.message.find("64-bit") != std::string::npos)
    return kIntsAre64Bit;
  // a caught OverflowError where CPython printed an int past 64 bits
  if (here.output.find("OverflowError") != std::string::npos &&
      std::regex_search(cpython_output, std::regex("[0-9]{19}"))) {
    return kIntsAre64Bit;
  }
  if (here.error == "RecursionError") return "recursion depth 100";
  if (here.error == "NameError") {
    for (const char* name :
         {"eval",    "exec",    "compile", "open",     "input", "getattr",   "setattr",
          "delattr", "globals", "locals",  "vars",     "dir",   "frozenset", "iter",
          "next",    "object",  "slice",   "callable", "id",    "bytes",     "super"}) {
      if (here.message.find("name '" + std::string(name) + "' is not defined") !=
          std::string::npos) {
        return "built-in left out";
      }
    }
  }
  for (const char* text :
       {" at 0x", "dict_keys(", "dict_values(", "dict_items(", "<map object", "<zip object",
        "<filter object", "<enumerate object", "<generator", "reverseiterator", "<function ",
        "<built-in", "<class 'function'>", "<class 'range'>", "<class 'module'>", "<module "}) {
    if (cpython_output.find(text) != std::string::npos) return "iterators, views and functions";
  }
  return "";
}

struct Tally {
  int compared = 0;
  int mismatched = 0;
  std::map<std::string, int> excluded;  // by reason
  std::vector<std::string> mismatches;  // the first few, in full
};

// which differences KnownDifference may excuse: all, or only 64-bit ints (which
// even generated programs reach, multiplying)
enum class Excuse { kAll, kIntsOnly };

void Compare(const i2a::Json& record, const i2a::script::Limits& limits, Excuse excuse,
             Tally& tally) {
  std::string source = record["source"].get<std::string>();
  std::string expected_output = record["output"].get<std::string>();
  std::string expected_error = record["error"].is_null() ? "" : record["error"].get<std::string>();
  Outcome here = RunHere(source, limits);
  if (here.output == expected_output && here.error == expected_error) {
    ++tally.compared;
    return;
  }
  std::string reason = KnownDifference(here, expected_output, expected_error);
  if (!reason.empty() && (excuse == Excuse::kAll || reason == kIntsAre64Bit)) {
    ++tally.excluded[reason];
    return;
  }
  ++tally.compared;
  ++tally.mismatched;
  if (tally.mismatches.size() < 10) {
    tally.mismatches.push_back(
        "program " + record["id"].get<std::string>() + ":\n" + source + "\n--- CPython printed:\n" +
        expected_output + "--- and ended with: " + (expected_error.empty() ? "-" : expected_error) +
        "\n--- the interpreter printed:\n" + here.output +
        "--- and ended with: " + (here.error.empty() ? "-" : here.message) + "\n");
  }
}

void Report(const Tally& tally, const std::string& what) {
  std::string excluded;
  for (const auto& [reason, n] : tally.excluded)
    excluded += " " + reason + ": " + std::to_string(n);
  std::printf("%s: %d compared, %d differ, excluded:%s\n", what.c_str(), tally.compared,
              tally.mismatched, excluded.empty() ? " none" : excluded.c_str());
  for (const std::string& m : tally.mismatches) ADD_FAILURE() << m;
}

bool HavePython() { return fs::exists(kPython); }

TEST(Differential, GeneratedProgramsPrintWhatCPythonPrints) {
  if (!HavePython()) GTEST_SKIP() << kPython << " is not installed";
  int64_t seed = EnvInt("I2A_DIFF_SEED", 1);
  int64_t count = EnvInt("I2A_DIFF_COUNT", 3000);
  Tally tally;
  // in batches, so that a long run does not hold every program at once
  constexpr int64_t kBatch = 5000;
  for (int64_t start = 0; start < count; start += kBatch) {
    int64_t n = std::min(kBatch, count - start);
    std::vector<i2a::Json> records =
        CPythonRecords("generate --seed " + std::to_string(seed) + " --start " +
                       std::to_string(start) + " --count " + std::to_string(n));
    ASSERT_GE(records.size(), static_cast<size_t>(n * 9 / 10)) << "programs.py failed";
    for (const i2a::Json& record : records) Compare(record, {}, Excuse::kIntsOnly, tally);
  }
  Report(tally, "seed " + std::to_string(seed));
}

// The fuzzer's seeds and, when a fuzz run left one, its corpus: random programs, of which those
// CPython parses and can run safely (programs.py replay) are compared. Differences the subset
// documents are counted, not failed.
TEST(Differential, FuzzCorpusRunsAsInCPython) {
  if (!HavePython()) GTEST_SKIP() << kPython << " is not installed";
  std::string dirs = Quote(std::string(I2A_SOURCE_DIR) + "/tests/programs/fuzz_seeds");
  fs::path corpus = fs::path(I2A_SOURCE_DIR) / "build-fuzz" / "corpus";
  if (fs::is_directory(corpus)) dirs += " " + Quote(corpus.string());
  int64_t limit = EnvInt("I2A_DIFF_CORPUS_LIMIT", 3000);
  std::vector<i2a::Json> records =
      CPythonRecords("replay --limit " + std::to_string(limit) + " " + dirs);
  ASSERT_FALSE(records.empty());
  // the fuzzer's limits: corpus programs were grown to reach them
  i2a::script::Limits limits;
  limits.max_steps = 200'000;
  limits.max_seconds = 2;
  Tally tally;
  for (const i2a::Json& record : records) Compare(record, limits, Excuse::kAll, tally);
  Report(tally, "corpus");
}

}  // namespace
