// What reading an instruction costs: a VIMA sentence (its family's reading takes it), a
// person's phrasing (the frames read it after the family's reading could not), one whose
// verb only WordNet places, and 08's nouns and comparisons said in other words. WordNet is opened
// once per process, and its answers are remembered, so the first reading pays for opening it and
// later ones do not.
#include <benchmark/benchmark.h>

#include "i2a/llm/instruction.h"
#include "i2a/llm/writer.h"

namespace i2a::llm {
namespace {

void Read(benchmark::State& state, const char* text, int clicks) {
  ReadInstruction(text, clicks);  // opens WordNet and fills the reader's tables
  for (auto _ : state) benchmark::DoNotOptimize(ReadInstruction(text, clicks));
}

void BM_ReadVimaSentence(benchmark::State& state) {
  Read(state,
       "Put {dragged_obj} into {base_obj_1} then {base_obj_2}. Finally restore it into "
       "its original container.",
       0);
}
BENCHMARK(BM_ReadVimaSentence);

void BM_ReadByFrames(benchmark::State& state) {
  Read(state, "In {scene} there is a red swirl object; I'd like it placed into the green one.", 0);
}
BENCHMARK(BM_ReadByFrames);

void BM_ReadVerbPlacedByWordNet(benchmark::State& state) {
  Read(state, "Could you lodge the red heart in the green bowl, please?", 0);
}
BENCHMARK(BM_ReadVerbPlacedByWordNet);

void BM_ReadDefinitionsAndComparisons(benchmark::State& state) {
  Read(state,
       "We call {dragged_obj} a dax and {base_obj} a wug. Here's what kobar means: {b1} is less "
       "kobar than {a1}, same for {b2} and {a2}, and for {b3} and {a3}. Grab the kobar dax and "
       "drop it into the wug.",
       0);
}
BENCHMARK(BM_ReadDefinitionsAndComparisons);

void BM_ReadRefusal(benchmark::State& state) {
  for (auto _ : state) {
    try {
      ReadInstruction("Put the unicorn into the bowl.", 0);
    } catch (const WriteFailure&) {
    }
  }
}
BENCHMARK(BM_ReadRefusal);

}  // namespace
}  // namespace i2a::llm
