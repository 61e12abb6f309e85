// How fast programs parse and run: a typical Instruct2Act program with stub host functions,
// and a loop-heavy one.

#include <benchmark/benchmark.h>

#include "i2a/script/interpreter.h"

namespace i2a::script {
namespace {

constexpr const char* kTypicalProgram = R"(
import numpy as np
from typing import List, Dict

def main() -> dict:
    """Rearrange the objects to match the scene."""
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    scene = templates['scene']
    actions = []
    for i, mask in enumerate(masks):
        yaw = np.rad2deg(np.pi / 4) if i % 2 else None
        place = Pixel2Loc(masks[(i + 1) % len(masks)], masks)
        actions.append(PickPlace(pick=Pixel2Loc(mask, masks), place=place, bounds=BOUNDS,
                                 yaw_angle_degree=yaw))
    info = RobotExecution(actions)
    if not info['success']:
        print(f"failed after {len(actions)} actions")
    return info
)";

void RegisterStubs(Interpreter& interp) {
  auto identity = [](const Args& a) { return a[0]; };
  interp.RegisterFunction({.name = "GetObsImage", .params = {{"obs"}}, .callback = identity});
  interp.RegisterFunction({.name = "SAM", .params = {{"image"}}, .callback = [](const Args&) {
                             std::vector<Value> masks;
                             for (int i = 0; i < 8; ++i) masks.push_back(Value::Int(i));
                             return Value::NewList(std::move(masks));
                           }});
  interp.RegisterFunction(
      {.name = "ImageCrop", .params = {{"image"}, {"masks"}}, .callback = [](const Args& a) {
         return Value::NewTuple({a.Get("masks"), a.Get("masks")});
       }});
  interp.RegisterFunction(
      {.name = "Pixel2Loc", .params = {{"obj"}, {"masks"}}, .callback = identity});
  interp.RegisterFunction({.name = "PickPlace",
                           .params = {{"pick"},
                                      {"place"},
                                      {"bounds"},
                                      {"yaw_angle_degree", Value()},
                                      {"tool", Value::Str("suction")}},
                           .callback = identity});
  interp.RegisterFunction(
      {.name = "RobotExecution", .params = {{"action"}}, .callback = [](const Args&) {
         Value info = Value::NewDict();
         info.AsDict().Set(Value::Str("success"), Value::Bool(true));
         return info;
       }});
  Value templates = Value::NewDict();
  templates.AsDict().Set(Value::Str("scene"), Value::Str("scene image"));
  interp.SetGlobal("templates", templates);
  interp.SetGlobal("obs", Value::NewDict());
  interp.SetGlobal("BOUNDS", Value::NewList({Value::Float(0.25), Value::Float(0.75)}));
}

void BM_TypicalProgram(benchmark::State& state) {
  for (auto _ : state) {
    Interpreter interp;
    RegisterStubs(interp);
    RunResult r = interp.RunMain(kTypicalProgram);
    if (!r.ok) state.SkipWithError(r.error.c_str());
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_TypicalProgram);

void BM_LoopSteps(benchmark::State& state) {
  Interpreter interp;
  for (auto _ : state) {
    RunResult r = interp.Run("total = 0\nfor i in range(10000):\n    total += i * i % 7\n");
    if (!r.ok) state.SkipWithError(r.error.c_str());
    state.counters["steps"] = static_cast<double>(r.steps);
  }
  state.SetItemsProcessed(state.iterations() * 10000);
}
BENCHMARK(BM_LoopSteps);

}  // namespace
}  // namespace i2a::script
