// Whole programs in the styles language models write for Instruct2Act, run against a stand-in
// of the api module (same names, signatures and kinds of values), checking what they call.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "i2a/script/interpreter.h"

namespace i2a::script {
namespace {

using ::testing::ElementsAre;

class FakeImage : public HostObject {
 public:
  static constexpr const char* kTypeName = "Image";
  explicit FakeImage(std::string name) : name_(std::move(name)) {}
  const std::string& name() const { return name_; }
  std::string TypeName() const override { return kTypeName; }
  std::string Repr() const override { return "<Image " + name_ + ">"; }

 private:
  std::string name_;
};

class FakeMask : public HostObject {
 public:
  static constexpr const char* kTypeName = "Mask";
  explicit FakeMask(int id) : id_(id) {}
  int id() const { return id_; }
  std::string TypeName() const override { return kTypeName; }
  std::string Repr() const override { return "<Mask " + std::to_string(id_) + ">"; }

 private:
  int id_;
};

// the api's functions, recording the actions a program executes
class FakeApi {
 public:
  explicit FakeApi(Interpreter& interp) {
    Value templates = Value::NewDict();
    for (const char* name : {"dragged_obj", "base_obj", "scene"}) {
      templates.AsDict().Set(Value::Str(name), Value::Object(std::make_shared<FakeImage>(name)));
    }
    interp.SetGlobal("templates", templates);
    interp.SetGlobal("obs", Value::NewDict());
    interp.SetGlobal("BOUNDS",
                     Value::NewList({Value::NewList({Value::Float(0.25), Value::Float(0.75)}),
                                     Value::NewList({Value::Float(-0.5), Value::Float(0.5)})}));
    interp.RegisterFunction(
        {.name = "GetObsImage", .params = {{"obs"}}, .callback = [](const Args&) {
           return Value::Object(std::make_shared<FakeImage>("top"));
         }});
    interp.RegisterFunction({.name = "SAM", .params = {{"image"}}, .callback = [](const Args&) {
                               std::vector<Value> masks;
                               for (int i = 0; i < 4; ++i)
                                 masks.push_back(Value::Object(std::make_shared<FakeMask>(i)));
                               return Value::NewList(std::move(masks));
                             }});
    interp.RegisterFunction(
        {.name = "ImageCrop", .params = {{"image"}, {"masks"}}, .callback = [](const Args& a) {
           std::vector<Value> crops;
           for (const Value& m : a.Get("masks").items()) {
             crops.push_back(Value::Object(std::make_shared<FakeImage>(
                 "crop" + std::to_string(m.ObjectAs<FakeMask>()->id()))));
           }
           return Value::NewTuple({Value::NewList(std::move(crops)), a.Get("masks")});
         }});
    interp.RegisterFunction(
        {.name = "CLIPRetrieval",
         .params = {{"objs"}, {"query"}, {"pre_obj1", Value()}, {"pre_obj2", Value()}},
         .callback = [](const Args& a) {
           // the template named dragged_obj matches crop 2, anything else the first free one
           int64_t pick = 0;
           auto image = a.Get("query").ObjectAs<FakeImage>();
           if (image && image->name() == "dragged_obj") pick = 2;
           while ((!a.IsNone("pre_obj1") && a.Int("pre_obj1") == pick) ||
                  (!a.IsNone("pre_obj2") && a.Int("pre_obj2") == pick)) {
             ++pick;
           }
           return Value::Int(pick);
         }});
    interp.RegisterFunction(
        {.name = "get_objs_match",
         .params = {{"objs_list1"}, {"objs_list2"}},
         .callback = [](const Args& a) {
           std::vector<Value> row, col;
           size_t n =
               std::min(a.Get("objs_list1").items().size(), a.Get("objs_list2").items().size());
           for (size_t i = 0; i < n; ++i) {
             row.push_back(Value::Int(static_cast<int64_t>(i)));
             col.push_back(Value::Int(static_cast<int64_t>(n - 1 - i)));
           }
           return Value::NewTuple({Value::NewList(std::move(row)), Value::NewList(std::move(col))});
         }});
    interp.RegisterFunction(
        {.name = "Pixel2Loc", .params = {{"obj"}, {"masks"}}, .callback = [](const Args& a) {
           return Value::NewList(
               {Value::Float(0.5), Value::Float(0.1 * static_cast<double>(a.Int("obj")))});
         }});
    interp.RegisterFunction({.name = "PickPlace",
                             .params = {{"pick"},
                                        {"place"},
                                        {"bounds"},
                                        {"yaw_angle_degree", Value()},
                                        {"tool", Value::Str("suction")}},
                             .callback = [](const Args& a) {
                               Value action = Value::NewDict();
                               action.AsDict().Set(Value::Str("pick"), a.Get("pick"));
                               action.AsDict().Set(Value::Str("place"), a.Get("place"));
                               action.AsDict().Set(Value::Str("yaw"), a.Get("yaw_angle_degree"));
                               return action;
                             }});
    interp.RegisterFunction(
        {.name = "DistractorActions",
         .params = {{"mask_obs"}, {"obj_list"}, {"tool", Value::Str("suction")}},
         .callback = [](const Args&) { return Value::NewList(); }});
    interp.RegisterFunction(
        {.name = "RearrangeActions",
         .params = {{"pick_masks"},
                    {"place_masks"},
                    {"pick_ind"},
                    {"place_ind"},
                    {"bounds"},
                    {"tool", Value::Str("suction")}},
         .callback = [](const Args& a) {
           std::vector<Value> actions;
           for (size_t i = 0; i < a.Get("pick_ind").items().size(); ++i) {
             Value action = Value::NewDict();
             action.AsDict().Set(Value::Str("pick"), a.Get("pick_ind").items()[i]);
             action.AsDict().Set(Value::Str("place"), a.Get("place_ind").items()[i]);
             actions.push_back(action);
           }
           return Value::NewList(std::move(actions));
         }});
    interp.RegisterFunction(
        {.name = "RobotExecution", .params = {{"action"}}, .callback = [this](const Args& a) {
           const Value& action = a.Get("action");
           std::vector<Value> all = action.is_list() ? action.items() : std::vector<Value>{action};
           for (const Value& one : all) executed.push_back(Repr(one));
           Value info = Value::NewDict();
           info.AsDict().Set(Value::Str("success"), Value::Bool(!all.empty()));
           return info;
         }});
    interp.RegisterFunction({.name = "SaveFailureImage", .callback = [this](const Args&) {
                               ++failure_images;
                               return Value::Str("failure.png");
                             }});
  }

  std::vector<std::string> executed;
  int failure_images = 0;
};

// an interpreter with the stand-in api bound
struct Session {
  RunResult Run(const std::string& program) { return interp.RunMain(program); }
  Interpreter interp;
  FakeApi api{interp};
};

std::string ErrorOf(const std::string& program) { return Session().Run(program).error; }

TEST(Programs, VisualManipulationInTheStyleOfThePaper) {
  Session session;
  FakeApi* api = &session.api;
  RunResult r = session.Run(R"(
def main() -> dict:
    """Put the {dragged_obj} into the {base_obj}."""
    # Step 1: get the observation and segment every object
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    # Step 2: find the objects the instruction names
    dragged_obj = templates['dragged_obj']
    base_obj = templates.get('base_obj')
    obj_0 = CLIPRetrieval(objs, dragged_obj)
    obj_1 = CLIPRetrieval(objs, base_obj, pre_obj1=obj_0)
    # Step 3: act
    loc_0 = Pixel2Loc(obj_0, masks)
    loc_1 = Pixel2Loc(obj_1, masks)
    action = PickPlace(pick=loc_0, place=loc_1, bounds=BOUNDS)
    info = RobotExecution(action)
    if not info['success']:
        SaveFailureImage()
    return info
)");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(Repr(r.value), "{'success': True}");
  EXPECT_THAT(api->executed, ElementsAre("{'pick': [0.5, 0.2], 'place': [0.5, 0.0], 'yaw': None}"));
  std::vector<std::string> calls;
  for (const TraceEntry& e : r.trace) calls.push_back(e.function);
  EXPECT_THAT(calls,
              ElementsAre("GetObsImage", "SAM", "ImageCrop", "CLIPRetrieval", "CLIPRetrieval",
                          "Pixel2Loc", "Pixel2Loc", "PickPlace", "RobotExecution"));
}

TEST(Programs, RotationInRadiansWithNumpy) {
  Session session;
  FakeApi* api = &session.api;
  RunResult r = session.Run(R"(
import numpy as np
import time

def main():
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    target = CLIPRetrieval(objs, templates['dragged_obj'])
    loc = Pixel2Loc(target, masks)
    yaw_angle = np.rad2deg(0.5)  # the instruction says 0.5 radians
    action = PickPlace(loc, loc, BOUNDS, yaw_angle_degree=round(yaw_angle, 1))
    time.sleep(0.5)
    result = RobotExecution(action)
    print(f"rotated by {yaw_angle:.1f} degrees: {result['success']}")
    return result
)");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.output, "rotated by 28.6 degrees: True\n");
  EXPECT_THAT(api->executed, ElementsAre("{'pick': [0.5, 0.2], 'place': [0.5, 0.2], 'yaw': 28.6}"));
}

TEST(Programs, RearrangeWithMatchingAndLoops) {
  Session session;
  FakeApi* api = &session.api;
  RunResult r = session.Run(R"(
from typing import List

def main() -> dict:
    """Rearrange to this {scene}."""
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    scene = templates['scene']
    scene_masks = SAM(scene)
    scene_objs, scene_masks = ImageCrop(scene, scene_masks)
    row, col = get_objs_match(objs, scene_objs)
    actions: List = []
    actions.extend(DistractorActions(masks, row))
    actions.extend(RearrangeActions(masks, scene_masks, row, col, BOUNDS))
    infos = []
    for i, action in enumerate(actions):
        info = RobotExecution(action)
        infos.append(info)
        if not info.get('success', False):
            SaveFailureImage()
            break
    return {'success': all(i['success'] for i in infos), 'steps': len(infos)}

if __name__ == "__main__":
    result = main()
    print(result)
)");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.entry_called_by_program);
  EXPECT_EQ(r.output, "{'success': True, 'steps': 4}\n");
  EXPECT_EQ(api->executed.size(), 4u);
  EXPECT_EQ(api->executed[0], "{'pick': 0, 'place': 3}");
}

TEST(Programs, MistakesComeBackAsPreciseErrors) {
  // a misspelled API name
  EXPECT_EQ(ErrorOf("def main():\n    image = GetObsImage(obs)\n    masks = SAM(image)\n"
                    "    return RerrangeActions(masks, masks, [0], [0], BOUNDS)\n"),
            "line 4: NameError: name 'RerrangeActions' is not defined");
  // a wrong argument name
  EXPECT_EQ(ErrorOf("def main():\n    loc = Pixel2Loc(0, [])\n    return PickPlace(loc, loc, "
                    "BOUNDS, yaw=90)\n"),
            "line 3: TypeError: PickPlace() got an unexpected keyword argument 'yaw'");
  // a method on None
  EXPECT_EQ(ErrorOf("def main():\n    actions = None\n    actions.extend([1])\n"),
            "line 3: AttributeError: 'NoneType' object has no attribute 'extend'");
  // a missing template
  EXPECT_EQ(ErrorOf("def main():\n    return templates['dragged_object']\n"),
            "line 2: KeyError: 'dragged_object'");
  // an argument of the wrong kind, caught by the host
  EXPECT_EQ(ErrorOf("def main():\n    return CLIPRetrieval([], 'red', pre_obj1='x')\n"),
            "line 2: TypeError: CLIPRetrieval() argument 'pre_obj1' must be int, not str");
  // a cancelled instruction: nothing executed
  Session session;
  RunResult r =
      session.Run("def main():\n    # the user cancelled the task\n    return {'success': True}\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(session.api.executed.empty());
}

TEST(Programs, FailureHandlingPaths) {
  Session session;
  FakeApi* api = &session.api;
  RunResult r = session.Run(R"(
def main():
    try:
        info = RobotExecution([])
    except Exception as e:
        print('error:', e)
        return {'success': False}
    if not info['success']:
        path = SaveFailureImage()
        print(f'saved {path}')
    return info
)");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.output, "saved failure.png\n");
  EXPECT_EQ(api->failure_images, 1);
  EXPECT_EQ(Repr(r.value), "{'success': False}");
}

}  // namespace
}  // namespace i2a::script
