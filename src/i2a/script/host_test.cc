// The host interface: registering functions with signatures, binding calls against them,
// host errors, opaque objects, modules, the trace and the registry used for documentation.

#include "i2a/script/host.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "i2a/core/error.h"
#include "i2a/script/interpreter.h"

namespace i2a::script {
namespace {

using ::testing::ElementsAre;

// an opaque host type, like the api module's masks and images
class Mask : public HostObject {
 public:
  static constexpr const char* kTypeName = "Mask";
  explicit Mask(int id, int* alive = nullptr) : id_(id), alive_(alive) {
    if (alive_) ++*alive_;
  }
  ~Mask() override {
    if (alive_) --*alive_;
  }
  int id() const { return id_; }
  std::string TypeName() const override { return kTypeName; }
  std::string Repr() const override { return "<Mask " + std::to_string(id_) + ">"; }
  std::string Summary() const override { return "mask#" + std::to_string(id_); }
  std::optional<Value> GetAttr(std::string_view name) const override {
    if (name == "area") return Value::Int(100 * id_);
    return std::nullopt;
  }

 private:
  int id_;
  int* alive_;
};

// a host sequence: len, indexing and iteration
class Points : public HostObject {
 public:
  std::string TypeName() const override { return "Points"; }
  std::optional<int64_t> Len() const override { return 3; }
  bool Iterable() const override { return true; }
  std::optional<Value> GetItem(const Value& key) const override {
    if (!key.is_int()) throw HostError("TypeError", "Points indices must be integers");
    if (key.AsInt() < 0 || key.AsInt() >= 3)
      throw HostError("IndexError", "point index out of range");
    return Value::Int(key.AsInt() * 10);
  }
};

HostFunction PickPlaceFunction(std::vector<std::string>* calls = nullptr) {
  return {.name = "PickPlace",
          .params = {{"pick"},
                     {"place"},
                     {"bounds"},
                     {"yaw_angle_degree", Value()},
                     {"tool", Value::Str("suction")}},
          .doc = "One pick-and-place action.",
          .callback = [calls](const Args& args) {
            auto pick = args.Object<Mask>("pick");
            double yaw = args.IsNone("yaw_angle_degree") ? 0 : args.Float("yaw_angle_degree");
            if (args.Str("tool") != "suction") {
              throw HostError("ValueError",
                              "tool must be 'suction', got '" + args.Str("tool") + "'");
            }
            if (calls)
              calls->push_back("pick " + std::to_string(pick->id()) + " yaw " +
                               std::to_string(int(yaw)));
            Value action = Value::NewDict();
            action.AsDict().Set(Value::Str("pick"), args.Get("pick"));
            action.AsDict().Set(Value::Str("yaw"), Value::Float(yaw));
            return action;
          }};
}

// SAM(image) -> masks; ImageCrop(image, masks) -> (objs, masks)
void RegisterPerception(Interpreter& interp, int* alive = nullptr) {
  interp.RegisterFunction({.name = "SAM",
                           .params = {{"image"}},
                           .doc = "Masks of every object.",
                           .callback = [alive](const Args&) {
                             std::vector<Value> masks;
                             for (int i = 1; i <= 3; ++i) {
                               masks.push_back(Value::Object(std::make_shared<Mask>(i, alive)));
                             }
                             return Value::NewList(std::move(masks));
                           }});
  interp.RegisterFunction(
      {.name = "ImageCrop",
       .params = {{"image"}, {"masks"}},
       .doc = "One crop per mask.",
       .callback = [](const Args& args) {
         std::vector<Value> crops;
         for (const Value& m : args.Get("masks").items()) {
           crops.push_back(Value::Str("crop" + std::to_string(m.ObjectAs<Mask>()->id())));
         }
         return Value::NewTuple({Value::NewList(std::move(crops)), args.Get("masks")});
       }});
}

TEST(HostFunction, SignatureReadsLikePython) {
  EXPECT_EQ(PickPlaceFunction().Signature(),
            "PickPlace(pick, place, bounds, yaw_angle_degree=None, tool='suction')");
  HostFunction f{.name = "f",
                 .params = {{"a"},
                            {"b", Value::Int(1)},
                            {"k", Value::Float(0.5), true},
                            {"m", std::nullopt, true}},
                 .callback = [](const Args&) { return Value(); },
                 .positional_only = 1,
                 .var_keyword = "kw"};
  EXPECT_EQ(f.Signature(), "f(a, /, b=1, *, k=0.5, m, **kw)");
  f.var_positional = "args";
  EXPECT_EQ(f.Signature(), "f(a, /, b=1, *args, k=0.5, m, **kw)");
  EXPECT_EQ((HostFunction{.name = "g", .var_positional = "rest"}).Signature(), "g(*rest)");
}

TEST(HostFunction, ValidationRefusesUnbindableSignatures) {
  auto cb = [](const Args&) { return Value(); };
  EXPECT_THROW(
      ValidateHostFunction({.name = "f", .params = {{"a", Value()}, {"b"}}, .callback = cb}),
      Error);
  EXPECT_THROW(ValidateHostFunction({.name = "f", .params = {{"a"}, {"a"}}, .callback = cb}),
               Error);
  EXPECT_THROW(
      ValidateHostFunction({.name = "f", .params = {{"k", Value(), true}, {"b"}}, .callback = cb}),
      Error);
  EXPECT_THROW(ValidateHostFunction({.name = "f"}), Error);
  EXPECT_THROW(ValidateHostFunction({.name = "not a name", .callback = cb}), Error);
  EXPECT_THROW(
      ValidateHostFunction({.name = "f", .params = {{"a"}}, .callback = cb, .positional_only = 2}),
      Error);
  Interpreter interp;
  EXPECT_THROW(interp.RegisterFunction({.name = "f", .params = {{"1x"}}, .callback = cb}), Error);
}

TEST(HostFunction, BindsPositionalKeywordAndDefaults) {
  std::vector<std::string> calls;
  Interpreter interp;
  interp.RegisterFunction(PickPlaceFunction(&calls));
  RegisterPerception(interp);
  RunResult r = interp.Run(
      "masks = SAM('img')\n"
      "a = PickPlace(masks[0], masks[1], None)\n"
      "b = PickPlace(pick=masks[1], place=masks[2], bounds=None, yaw_angle_degree=90)\n"
      "c = PickPlace(masks[2], masks[0], None, 45.5, 'suction')\n"
      "print(a['yaw'], b['yaw'], c['yaw'])\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.output, "0.0 90.0 45.5\n");
  EXPECT_THAT(calls, ElementsAre("pick 1 yaw 0", "pick 2 yaw 90", "pick 3 yaw 45"));
}

TEST(HostFunction, BindingErrorsNameTheFunctionAndLine) {
  Interpreter interp;
  interp.RegisterFunction(PickPlaceFunction());
  RegisterPerception(interp);
  const std::string setup = "masks = SAM('img')\n\n";
  EXPECT_EQ(interp.Run(setup + "PickPlace(masks[0], bounds=None)\n\n").error,
            "line 3: TypeError: PickPlace() missing 1 required positional argument: 'place'");
  EXPECT_EQ(interp.Run(setup + "PickPlace(masks[0], masks[1], None, yaw=3)\n").error,
            "line 3: TypeError: PickPlace() got an unexpected keyword argument 'yaw'");
  EXPECT_EQ(
      interp.Run(setup + "PickPlace(masks[0], masks[1], None, 1, 'suction', 3)\n").error,
      "line 3: TypeError: PickPlace() takes from 3 to 5 positional arguments but 6 were given");
  EXPECT_EQ(interp.Run(setup + "PickPlace(masks[0], masks[1], None, pick=1)\n").error,
            "line 3: TypeError: PickPlace() got multiple values for argument 'pick'");
  EXPECT_EQ(interp.Run("SAM()\n").error,
            "line 1: TypeError: SAM() missing 1 required positional argument: 'image'");
}

TEST(HostFunction, TypedArgumentsRaiseTypeErrors) {
  Interpreter interp;
  interp.RegisterFunction(PickPlaceFunction());
  RegisterPerception(interp);
  EXPECT_EQ(interp.Run("PickPlace('a', 'b', None)").error,
            "line 1: TypeError: PickPlace() argument 'pick' must be Mask, not str");
  EXPECT_EQ(
      interp.Run("m = SAM(0)\nPickPlace(m[0], m[1], None, 'ninety')").error,
      "line 2: TypeError: PickPlace() argument 'yaw_angle_degree' must be int or float, not str");
  EXPECT_EQ(interp.Run("m = SAM(0)\nPickPlace(m[0], m[1], None, tool=5)").error,
            "line 2: TypeError: PickPlace() argument 'tool' must be str, not int");
}

TEST(HostFunction, HostErrorsBecomePythonExceptionsAtTheCallLine) {
  Interpreter interp;
  interp.RegisterFunction(PickPlaceFunction());
  RegisterPerception(interp);
  EXPECT_EQ(interp.Run("m = SAM(0)\n\nPickPlace(m[0], m[1], None, tool='gripper')\n").error,
            "line 3: ValueError: tool must be 'suction', got 'gripper'");
  // inside a function, the line inside the function
  EXPECT_EQ(
      interp.Run("def act(m):\n    return PickPlace(m[0], m[1], None, tool='x')\nact(SAM(0))\n")
          .error,
      "line 2: ValueError: tool must be 'suction', got 'x'");
  // programs can catch them
  RunResult r = interp.Run(
      "m = SAM(0)\ntry:\n    PickPlace(m[0], m[1], None, tool='x')\n"
      "except ValueError as e:\n    print('recovered:', e)\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.output, "recovered: tool must be 'suction', got 'x'\n");
  // a host type of its own is an Exception to the program
  interp.RegisterFunction({.name = "Fail", .callback = [](const Args&) -> Value {
                             throw HostError("PerceptionError", "no objects");
                           }});
  EXPECT_EQ(interp.Run("Fail()").error, "line 1: PerceptionError: no objects");
  EXPECT_EQ(interp.Run("try:\n    Fail()\nexcept Exception as e:\n    print(repr(e))\n").output,
            "PerceptionError('no objects')\n");
  // a C++ failure inside the host
  interp.RegisterFunction({.name = "Broken", .callback = [](const Args&) -> Value {
                             throw std::runtime_error("renderer died");
                           }});
  EXPECT_EQ(interp.Run("Broken()").error, "line 1: RuntimeError: Broken() failed: renderer died");
  // a host may stop the run for good with an uncatchable ResourceError
  interp.RegisterFunction({.name = "Budget", .callback = [](const Args&) -> Value {
                             throw ResourceError("action budget 10 exceeded");
                           }});
  EXPECT_EQ(interp.Run("try:\n    Budget()\nexcept:\n    pass\n").error,
            "line 2: ResourceError: action budget 10 exceeded");
  // or end it on purpose: no except clause and no finally block runs after a Halt
  interp.RegisterFunction({.name = "Stop", .callback = [](const Args&) -> Value {
                             throw Halt("the episode is over");
                           }});
  RunResult halted = interp.Run(
      "try:\n    Stop()\nexcept BaseException:\n    print('caught')\nfinally:\n"
      "    print('finally')\n");
  EXPECT_EQ(halted.error_type, "Halt");
  EXPECT_EQ(halted.error, "line 2: Halt: the episode is over");
  EXPECT_EQ(halted.output, "");
}

TEST(HostObject, OpaqueObjectsOfferOnlyTheirHooks) {
  Interpreter interp;
  RegisterPerception(interp);
  interp.SetGlobal("points", Value::Object(std::make_shared<Points>()));
  RunResult r = interp.Run(
      "masks = SAM('img')\n"
      "objs, masks2 = ImageCrop('img', masks)\n"
      "print(masks, objs, masks2 is masks, masks[0].area, len(points), points[1], list(points))\n"
      "for p in points:\n    print(p)\n"
      "print(20 in points, masks[0] == masks[0], masks[0] == masks[1])\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.output,
            "[<Mask 1>, <Mask 2>, <Mask 3>] ['crop1', 'crop2', 'crop3'] True 100 3 10 [0, 10, 20]\n"
            "0\n10\n20\nTrue True False\n");
  EXPECT_EQ(interp.Run("SAM(0)[0].missing").error,
            "line 1: AttributeError: 'Mask' object has no attribute 'missing'");
  EXPECT_EQ(interp.Run("SAM(0)[0][1]").error,
            "line 1: TypeError: 'Mask' object is not subscriptable");
  EXPECT_EQ(interp.Run("len(SAM(0)[0])").error,
            "line 1: TypeError: object of type 'Mask' has no len()");
  EXPECT_EQ(interp.Run("for x in SAM(0)[0]:\n    pass\n").error,
            "line 1: TypeError: 'Mask' object is not iterable");
  EXPECT_EQ(interp.Run("points[7]").error, "line 1: IndexError: point index out of range");
  EXPECT_EQ(interp.Run("SAM(0)[0].__class__").error,
            "line 1: SandboxError: access to '__class__' is not allowed");
  EXPECT_EQ(interp.Run("SAM(0)[0] + 1").error,
            "line 1: TypeError: unsupported operand type(s) for +: 'Mask' and 'int'");
  EXPECT_EQ(interp.Run("SAM(0)[0].area = 1").error,
            "line 1: AttributeError: 'Mask' object attribute 'area' is read-only");
  EXPECT_EQ(interp.Run("d = {SAM(0)[0]: 1}\nprint(len(d))\n").output,
            "1\n");  // hashable by identity
}

TEST(HostObject, DictsOfObjectsAsTemplatesAndObservations) {
  Interpreter interp;
  Value templates = Value::NewDict();
  templates.AsDict().Set(Value::Str("dragged_obj"), Value::Object(std::make_shared<Mask>(7)));
  templates.AsDict().Set(Value::Str("base_obj"), Value::Object(std::make_shared<Mask>(8)));
  interp.SetGlobal("templates", templates);
  Value obs = Value::NewDict();
  obs.AsDict().Set(Value::Str("image"), Value::Object(std::make_shared<Mask>(1)));
  interp.SetGlobal("obs", obs);
  RunResult r = interp.Run(
      "a = templates.get('dragged_obj')\nb = templates['base_obj']\nc = templates.get('scene')\n"
      "print(a, b, c, sorted(templates.keys()), 'image' in obs)\n"
      "obs['note'] = 'seen'\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.output, "<Mask 7> <Mask 8> None ['base_obj', 'dragged_obj'] True\n");
  // the host's dict is the program's: changes show on both sides
  ASSERT_NE(obs.AsDict().Find(Value::Str("note")), nullptr);
  EXPECT_EQ(obs.AsDict().Find(Value::Str("note"))->AsStr(), "seen");
  EXPECT_EQ(interp.Run("templates['dragged_object']").error, "line 1: KeyError: 'dragged_object'");
}

TEST(HostFunction, CallbacksCanCallProgramFunctions) {
  Interpreter interp;
  interp.RegisterFunction(
      {.name = "apply", .params = {{"f"}, {"x"}}, .callback = [](const Args& args) {
         return args.Call(args.Get("f"), {args.Get("x")});
       }});
  RunResult r = interp.Run(
      "def double(v):\n    return v * 2\nprint(apply(double, 21), apply(lambda s: s + '!', "
      "'hi'))\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.output, "42 hi!\n");
  EXPECT_EQ(interp.Run("def bad(v):\n    return v / 0\napply(bad, 1)\n").error,
            "line 2: ZeroDivisionError: division by zero");
}

TEST(HostFunction, VarArgsAndKeywords) {
  Interpreter interp;
  interp.RegisterFunction({.name = "collect",
                           .params = {{"first"}, {"flag", Value::Bool(false), true}},
                           .callback =
                               [](const Args& args) {
                                 std::string text = ToString(args.Get("first"));
                                 for (const Value& v : args.rest()) text += ',' + ToString(v);
                                 for (const auto& [k, v] : args.keywords()) {
                                   text += ',';
                                   text += k;
                                   text += '=';
                                   text += ToString(v);
                                 }
                                 return Value::Str(text + (Truthy(args.Get("flag")) ? "!" : ""));
                               },
                           .var_positional = "more",
                           .var_keyword = "options"});
  RunResult r = interp.Run("print(collect(1, 2, 3, flag=True, a=4))\nprint(collect(first=0))\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.output, "1,2,3,a=4!\n0\n");
}

TEST(Trace, RecordsEveryTracedHostCall) {
  Interpreter interp;
  interp.RegisterFunction(PickPlaceFunction());
  RegisterPerception(interp);
  RunResult r = interp.RunMain(
      "import numpy as np\n"
      "def main():\n"
      "    masks = SAM('top view')\n"
      "    objs, masks = ImageCrop('top view', masks)\n"
      "    act = PickPlace(masks[0], masks[1], [0.25, 0.75], np.rad2deg(np.pi / 2))\n"
      "    try:\n"
      "        PickPlace(masks[0], masks[1], None, tool='gripper')\n"
      "    except ValueError:\n"
      "        pass\n"
      "    return act\n");
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.trace.size(), 4u);  // np.rad2deg is not traced
  EXPECT_EQ(r.trace[0].function, "SAM");
  EXPECT_THAT(r.trace[0].args, ElementsAre("image='top view'"));
  EXPECT_EQ(r.trace[0].result, "[mask#1, mask#2, mask#3]");
  EXPECT_EQ(r.trace[0].line, 3);
  EXPECT_EQ(r.trace[1].function, "ImageCrop");
  EXPECT_EQ(r.trace[1].result, "(['crop1', 'crop2', 'crop3'], [mask#1, mask#2, mask#3])");
  EXPECT_EQ(r.trace[2].function, "PickPlace");
  EXPECT_THAT(r.trace[2].args, ElementsAre("pick=mask#1", "place=mask#2", "bounds=[0.25, 0.75]",
                                           "yaw_angle_degree=90.0", "tool='suction'"));
  EXPECT_EQ(r.trace[2].result, "{'pick': mask#1, 'yaw': 90.0}");
  EXPECT_EQ(r.trace[2].line, 5);
  EXPECT_TRUE(r.trace[2].error.empty());
  EXPECT_GE(r.trace[2].ms, 0);
  EXPECT_EQ(r.trace[3].line, 7);
  EXPECT_EQ(r.trace[3].error, "ValueError: tool must be 'suction', got 'gripper'");
  EXPECT_TRUE(r.trace[3].result.empty());
}

TEST(Trace, LongValuesAreSummarised) {
  Interpreter interp;
  interp.RegisterFunction(
      {.name = "f", .params = {{"x"}}, .callback = [](const Args& a) { return a.Get("x"); }});
  RunResult r = interp.Run("f(list(range(1000)))\nf('x' * 500)\n");
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.trace.size(), 2u);
  EXPECT_LE(r.trace[0].args[0].size(), 90u);
  EXPECT_THAT(r.trace[0].args[0], ::testing::EndsWith("... (1000 items)]"));
  EXPECT_LE(r.trace[1].result.size(), 80u);
  EXPECT_THAT(r.trace[1].result, ::testing::StartsWith("'xxxx"));
}

TEST(Trace, SummarisesContainersInsideThemselves) {
  Interpreter interp;
  interp.RegisterFunction(
      {.name = "f", .params = {{"x"}}, .callback = [](const Args& a) { return a.Get("x"); }});
  RunResult r = interp.Run("a = [1]\na.append(a)\nd = {}\nd['d'] = d\nf(a)\nf(d)\n");
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.trace.size(), 2u);
  EXPECT_EQ(r.trace[0].args[0], "x=[1, [1, [...]]]");
  EXPECT_EQ(r.trace[1].result, "{'d': {'d': {...}}}");
}

TEST(Trace, IsBoundedByTheLimit) {
  Limits limits;
  limits.max_trace_entries = 5;
  Interpreter interp(limits);
  interp.RegisterFunction({.name = "f", .callback = [](const Args&) { return Value(); }});
  RunResult r = interp.Run("for i in range(12):\n    f()\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.trace.size(), 5u);
  EXPECT_EQ(r.trace_dropped, 7);
}

TEST(Registry, ListsFunctionsWithSignaturesAndDocs) {
  Interpreter interp;
  interp.RegisterFunction(PickPlaceFunction());
  RegisterPerception(interp);
  HostFunction replacement = PickPlaceFunction();
  replacement.doc = "Replaced.";
  interp.RegisterFunction(replacement);
  std::vector<std::string> listing;
  for (const auto& f : interp.functions()) listing.push_back(f->Signature() + ": " + f->doc);
  EXPECT_THAT(
      listing,
      ElementsAre(
          "PickPlace(pick, place, bounds, yaw_angle_degree=None, tool='suction'): Replaced.",
          "SAM(image): Masks of every object.", "ImageCrop(image, masks): One crop per mask."));
}

TEST(Registry, HostModulesAreImportable) {
  auto robot = std::make_shared<Module>("robot", "Hardware.");
  robot->Set("SPEED", Value::Float(0.5));
  robot->AddFunction({.name = "home", .doc = "Go home.", .callback = [](const Args&) {
                        return Value::Str("home");
                      }});
  Interpreter interp;
  interp.RegisterModule(robot);
  RunResult r = interp.Run(
      "import robot\nfrom robot import home as h\nprint(robot.SPEED, robot.home(), h(), robot)\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.output, "0.5 home home <module 'robot'>\n");
  EXPECT_EQ(interp.Run("import robot\nrobot.fly()").error,
            "line 2: AttributeError: module 'robot' has no attribute 'fly'");
}

TEST(Memory, CyclesAreCollectedWhenTheRunEnds) {
  int alive = 0;
  {
    Interpreter interp;
    RegisterPerception(interp, &alive);
    RunResult r = interp.Run(
        "m = SAM(0)\na = [m]\na.append(a)\nd = {'d': None}\nd['d'] = d\nd['m'] = m\n"
        "def f():\n    return f\ng = f\ndel a, d, m\n");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(alive, 0);  // the masks were only held by the cycles
    ASSERT_TRUE(interp.Run("keep = SAM(0)\nkeep.append(keep)\n").ok);
    EXPECT_EQ(alive, 3);  // a global still holds this cycle
  }
  EXPECT_EQ(alive, 0);  // gone with the interpreter
}

TEST(Memory, ValuesTheHostHoldsOutliveTheInterpreter) {
  Value kept;
  {
    Interpreter interp;
    RunResult r =
        interp.RunMain("def main():\n    x = {'list': [1, 2]}\n    x['self'] = x\n    return x\n");
    ASSERT_TRUE(r.ok) << r.error;
    kept = r.value;
  }
  EXPECT_EQ(Repr(kept), "{'list': [1, 2], 'self': {...}}");
  kept.AsDict().Clear();  // the host breaks the cycle it holds
}

TEST(Memory, ManyRunsDoNotAccumulate) {
  Interpreter interp;
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(interp.Run("a = []\nfor i in range(200):\n    b = [a]\n    b.append(b)\n").ok);
  }
  RunResult r = interp.Run("print(len(a))\n");
  EXPECT_EQ(r.output, "0\n");
}

}  // namespace
}  // namespace i2a::script
