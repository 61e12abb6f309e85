#include "i2a/llm/examples.h"

#include <sstream>

#include "i2a/core/error.h"

namespace i2a::llm {
namespace {

// ---- the templates ----
// Each reads like a program a careful person writes against the API: comments say why, and a
// failed pick saves the images for the trace. They are put together from the pieces below.

const std::string kDef = R"(def <<function>>() -> dict:
    """<<instruction>>"""
)";

// every object of the top view, cut out for retrieval
const std::string kLook = R"(    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
)";

// the masks of the user's clicks, in click order
const std::string kLookAtClicks =
    R"(    # SAM returns the mask under each of the user's clicks, in click order
    image = GetObsImage(obs)
    masks = SAM(image=image)
)";

// the goal scene's masks and its objects matched to the workspace's
const std::string kMatchScene = R"(    scene = <<scene>>
    scene_masks = SAM(image=scene)
    scene_objs, scene_masks = ImageCrop(image=scene, masks=scene_masks)
    row, col = get_objs_match(objs_list1=objs, objs_list2=scene_objs)
    # objects that are not in the goal scene go out of the way, then each matched one moves
    actions = DistractorActions(mask_obs=masks, obj_list=row)
    actions.extend(RearrangeActions(pick_masks=masks, place_masks=scene_masks, pick_ind=row,
                                    place_ind=col, bounds=BOUNDS))
)";

// executes `actions` and saves the images when a pick held nothing
std::string Execute(const std::string& actions) {
  return "    info = RobotExecution(action=" + actions + R"()
    if not info['success']:
        SaveFailureImage()
    return info
)";
}

const std::string kPutMove = R"(    pick_loc = Pixel2Loc(obj=dragged_obj, masks=masks)
    place_loc = Pixel2Loc(obj=base_obj, masks=masks)
    action = PickPlace(pick=pick_loc, place=place_loc, bounds=BOUNDS)
)";

const std::string kPut = kDef +
                         "    # see the workspace and cut every object out of the top view\n" +
                         kLook +
                         R"(    # the base first, then the object to move, which must be another one
    base_obj = CLIPRetrieval(objs=objs, query=<<base_obj>>)
    dragged_obj = CLIPRetrieval(objs=objs, query=<<dragged_obj>>, pre_obj1=base_obj)
)" + kPutMove + Execute("action");

const std::string kPutPointing = kDef + kLookAtClicks + R"(    dragged_obj = <<dragged_obj>>
    base_obj = <<base_obj>>
)" + kPutMove + Execute("action");

const std::string kPutFromScene =
    kDef + R"(    # the scene image shows the object by its texture: find it there first
    scene = <<scene>>
    scene_masks = SAM(image=scene)
    scene_objs, scene_masks = ImageCrop(image=scene, masks=scene_masks)
    in_scene = CLIPRetrieval(objs=scene_objs, query=<<dragged_texture>>)
    # then find the same object, and the base named by its texture, in the workspace
)" + kLook +
    R"(    dragged_obj = CLIPRetrieval(objs=objs, query=scene_objs[in_scene])
    base_obj = CLIPRetrieval(objs=objs, query=<<base_texture>>, pre_obj1=dragged_obj)
)" + kPutMove +
    Execute("action");

const std::string kRotateTurn =
    R"(    # a rotation picks and places at the same spot; the angle is clockwise seen from above
    action = PickPlace(pick=loc, place=loc, bounds=BOUNDS, yaw_angle_degree=<<angle>>)
)";

const std::string kRotate = "<<imports>>\n" + kDef + kLook +
                            R"(    dragged_obj = CLIPRetrieval(objs=objs, query=<<dragged_obj>>)
    loc = Pixel2Loc(obj=dragged_obj, masks=masks)
)" + kRotateTurn + Execute("action");

const std::string kRotatePointing = "<<imports>>\n" + kDef + kLookAtClicks +
                                    "    loc = Pixel2Loc(obj=<<dragged_obj>>, masks=masks)\n" +
                                    kRotateTurn + Execute("action");

const std::string kRearrange = kDef + kLook +
                               "    # the goal scene is seen by the same camera: its masks mark "
                               "the places\n" +
                               kMatchScene + Execute("actions");

const std::string kRearrangeRestore =
    kDef + kLook + kMatchScene + R"(    RobotExecution(action=actions)
    # restore: look again, and bring each moved object back to where it was at the start
    now = GetObsImage(obs)
    now_masks = SAM(image=now)
    now_objs, now_masks = ImageCrop(image=now, masks=now_masks)
    restore = []
    for i in row:
        j = CLIPRetrieval(objs=now_objs, query=objs[i])
        restore.append(PickPlace(pick=Pixel2Loc(obj=j, masks=now_masks),
                                 place=Pixel2Loc(obj=i, masks=masks), bounds=BOUNDS))
)" + Execute("restore");

// the visits of kPutInOrder, whichever way its objects were found
const std::string kVisits = R"(    # picking at a base's location takes the object lying in it
    actions = [PickPlace(pick=start, place=loc1, bounds=BOUNDS),
               PickPlace(pick=loc1, place=loc2, bounds=BOUNDS)]
<<restore>>
)" + Execute("actions");

const std::string kPutInOrder =
    kDef + kLook + R"(    dragged_obj = CLIPRetrieval(objs=objs, query=<<dragged_obj>>)
    first = CLIPRetrieval(objs=objs, query=<<base_obj_1>>, pre_obj1=dragged_obj)
    second = CLIPRetrieval(objs=objs, query=<<base_obj_2>>, pre_obj1=dragged_obj, pre_obj2=first)
    start = Pixel2Loc(obj=dragged_obj, masks=masks)
    loc1 = Pixel2Loc(obj=first, masks=masks)
    loc2 = Pixel2Loc(obj=second, masks=masks)
)" + kVisits;

const std::string kPutInOrderPointing =
    kDef + kLookAtClicks + R"(    start = Pixel2Loc(obj=<<dragged_obj>>, masks=masks)
    loc1 = Pixel2Loc(obj=<<base_obj_1>>, masks=masks)
    loc2 = Pixel2Loc(obj=<<base_obj_2>>, masks=masks)
)" + kVisits;

// the template of a family named that way; null when there is none
const std::string* Template(Family family, Naming naming) {
  bool pointing = naming == Naming::kPointing;
  switch (family) {
    case Family::kPut:
      return pointing ? &kPutPointing : &kPut;
    case Family::kPutFromScene:
      return pointing ? nullptr : &kPutFromScene;
    case Family::kRotate:
      return pointing ? &kRotatePointing : &kRotate;
    case Family::kRearrange:
      return pointing ? nullptr : &kRearrange;
    case Family::kRearrangeRestore:
      return pointing ? nullptr : &kRearrangeRestore;
    case Family::kPutInOrder:
      return pointing ? &kPutInOrderPointing : &kPutInOrder;
  }
  return nullptr;
}

// text inside a """docstring""": backslashes and triple quotes escaped
std::string DocstringText(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\\' || c == '"') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out;
}

std::string Fill(const std::string& templ, const Slots& slots) {
  std::string out;
  size_t at = 0;
  for (size_t open = templ.find("<<"); open != std::string::npos; open = templ.find("<<", at)) {
    size_t close = templ.find(">>", open);
    std::string name = templ.substr(open + 2, close - open - 2);
    auto it = slots.find(name);
    if (it == slots.end()) throw Error("program template slot <<" + name + ">> is not filled");
    out += templ.substr(at, open - at);
    out += name == "instruction" ? DocstringText(it->second) : it->second;
    at = close + 2;
  }
  out += templ.substr(at);
  return out;
}

// drops the lines a slot left empty
std::string WithoutEmptyLines(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out += line + "\n";
  }
  return out;
}

const char* const kRestoreLine =
    "    # finally back into the base it started in\n"
    "    actions.append(PickPlace(pick=loc2, place=start, bounds=BOUNDS))";

}  // namespace

bool HasProgram(Family family, Naming naming) { return Template(family, naming) != nullptr; }

std::string FillProgram(Family family, Naming naming, const Slots& slots) {
  const std::string* templ = Template(family, naming);
  if (!templ) throw Error(std::string("no pointing program for task family ") + FamilyTask(family));
  return WithoutEmptyLines(Fill(*templ, slots));
}

const char* FamilyTask(Family family) {
  switch (family) {
    case Family::kPut:
      return "visual_manipulation";
    case Family::kPutFromScene:
      return "scene_understanding";
    case Family::kRotate:
      return "rotate";
    case Family::kRearrange:
      return "rearrange";
    case Family::kRearrangeRestore:
      return "rearrange_then_restore";
    case Family::kPutInOrder:
      return "pick_in_order_then_restore";
  }
  return "";
}

std::string RestoreSlot(bool restore) { return restore ? kRestoreLine : ""; }

std::string ExampleProgram(const Example& example, const std::string& function) {
  Slots slots = example.slots;
  slots["function"] = function;
  slots["instruction"] = example.instruction;
  return FillProgram(example.family, example.naming, slots);
}

std::vector<Example> PromptExamples(const std::string& modality) {
  auto t = [](const char* name) { return std::string("templates['") + name + "']"; };
  if (modality == "text") {
    return {
        {Family::kPut,
         Naming::kQuery,
         "Put the red and yellow stripe heart into the blue bowl.",
         0,
         {{"dragged_obj", "'the red and yellow stripe heart'"}, {"base_obj", "'the blue bowl'"}}},
        {Family::kRotate,
         Naming::kQuery,
         "Rotate the green letter G 120 degrees.",
         0,
         {{"imports", ""}, {"dragged_obj", "'the green letter G'"}, {"angle", "120"}}},
        {Family::kRotate,
         Naming::kQuery,
         "Spin the tiger letter M 0.5 radians anticlockwise.",
         0,
         {{"imports", "import math\n"},
          {"dragged_obj", "'the tiger letter M'"},
          {"angle", "-math.degrees(0.5)"}}},
        {Family::kPutInOrder,
         Naming::kQuery,
         "Put the polka dot block into the cyan container then the wooden container. Finally "
         "restore it into its original container.",
         0,
         {{"dragged_obj", "'the polka dot block'"},
          {"base_obj_1", "'the cyan container'"},
          {"base_obj_2", "'the wooden container'"},
          {"restore", RestoreSlot(true)}}},
    };
  }
  if (modality == "pointing") {
    return {
        {Family::kPut,
         Naming::kPointing,
         "Put this object into that one.",
         2,
         {{"dragged_obj", "0"}, {"base_obj", "1"}}},
        {Family::kRotate,
         Naming::kPointing,
         "Rotate this object 150 degrees.",
         1,
         {{"imports", ""}, {"dragged_obj", "0"}, {"angle", "150"}}},
        {Family::kPutInOrder,
         Naming::kPointing,
         "Put this object into this one then that one. Finally restore it into its original "
         "container.",
         3,
         {{"dragged_obj", "0"},
          {"base_obj_1", "1"},
          {"base_obj_2", "2"},
          {"restore", RestoreSlot(true)}}},
    };
  }
  return {
      {Family::kPut,
       Naming::kQuery,
       "Put the {dragged_obj} into the {base_obj}.",
       0,
       {{"dragged_obj", t("dragged_obj")}, {"base_obj", t("base_obj")}}},
      {Family::kPutFromScene,
       Naming::kQuery,
       "Put the red swirl object in {scene} into the purple object.",
       0,
       {{"scene", t("scene")},
        {"dragged_texture", "'red swirl object'"},
        {"base_texture", "'purple object'"}}},
      {Family::kRotate,
       Naming::kQuery,
       "Rotate the {dragged_obj} 90 degrees.",
       0,
       {{"imports", ""}, {"dragged_obj", t("dragged_obj")}, {"angle", "90"}}},
      {Family::kRearrange,
       Naming::kQuery,
       "Rearrange to this {scene}.",
       0,
       {{"scene", t("scene")}}},
      {Family::kRearrangeRestore,
       Naming::kQuery,
       "Rearrange objects to this setup {scene} and then restore.",
       0,
       {{"scene", t("scene")}}},
      {Family::kPutInOrder,
       Naming::kQuery,
       "Put {dragged_obj} into {base_obj_1} then {base_obj_2}. Finally restore it into its "
       "original container.",
       0,
       {{"dragged_obj", t("dragged_obj")},
        {"base_obj_1", t("base_obj_1")},
        {"base_obj_2", t("base_obj_2")},
        {"restore", RestoreSlot(true)}}},
  };
}

}  // namespace i2a::llm
