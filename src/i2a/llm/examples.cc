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

// each frame is seen by the workspace camera, so where it shows the object is a table place;
// the first frame shows the object where it stands, and only a change of place is a move
const std::string kFollowMotion = kDef + kLook +
                                  R"(    dragged_obj = CLIPRetrieval(objs=objs, query=<<dragged_obj>>)
    here = Pixel2Loc(obj=dragged_obj, masks=masks)
    actions = []
    for frame in <<frames>>:
        frame_masks = SAM(image=frame)
        frame_objs, frame_masks = ImageCrop(image=frame, masks=frame_masks)
        shown = CLIPRetrieval(objs=frame_objs, query=<<dragged_obj>>)
        there = Pixel2Loc(obj=shown, masks=frame_masks)
        if abs(there.x - here.x) + abs(there.y - here.y) > 0.05:
            # picking at a frame's place takes the object standing there by then
            actions.append(PickPlace(pick=here, place=there, bounds=BOUNDS))
            here = there
)" + Execute("actions");

// between two frames one object moved: matched one to one with the frame before, it is the
// pair of the same texture that stands farthest apart (a pair of different textures is an
// object the move covered and one it uncovered)
const std::string kFollowOrder = kDef + R"(    frames = <<frames>>
    before_masks = SAM(image=frames[0])
    before_objs, before_masks = ImageCrop(image=frames[0], masks=before_masks)
    actions = []
    for frame in frames[1:]:
        after_masks = SAM(image=frame)
        after_objs, after_masks = ImageCrop(image=frame, masks=after_masks)
        row, col = get_objs_match(objs_list1=before_objs, objs_list2=after_objs)
        before_textures = CLIPClassify(objs=before_objs, attribute='texture')
        after_textures = CLIPClassify(objs=after_objs, attribute='texture')
        moved, farthest = None, 0.05
        for i, j in zip(row, col):
            if before_textures[i] != after_textures[j]:
                continue
            was = Pixel2Loc(obj=i, masks=before_masks)
            now = Pixel2Loc(obj=j, masks=after_masks)
            distance = abs(now.x - was.x) + abs(now.y - was.y)
            if distance > farthest:
                moved, farthest = (was, now), distance
        if moved is None:
            raise ValueError('no object moves between two frames')
        # the frames are seen by the workspace camera: picking at a frame's place takes the
        # object on top there, and placing on a stack puts it on top
        actions.append(PickPlace(pick=moved[0], place=moved[1], bounds=BOUNDS))
        before_objs, before_masks = after_objs, after_masks
)" + Execute("actions");

// the old neighbour is the nearest other object ahead in the direction (within 45 degrees of
// it), from where the dragged object stood before anything moved
const std::string kOldNeighbour = kDef + kLook +
                                  R"(    base_obj = CLIPRetrieval(objs=objs, query=<<base_obj>>)
    dragged_obj = CLIPRetrieval(objs=objs, query=<<dragged_obj>>, pre_obj1=base_obj)
    start = Pixel2Loc(obj=dragged_obj, masks=masks)
    # directions on the table: north is towards smaller x, west towards smaller y
    dx, dy = {'north': (-1, 0), 'south': (1, 0), 'west': (0, -1), 'east': (0, 1)}[<<direction>>]
    neighbour, nearest = None, 1.0
    for i in range(len(masks)):
        if i == base_obj or i == dragged_obj:
            continue
        loc = Pixel2Loc(obj=i, masks=masks)
        along = (loc.x - start.x) * dx + (loc.y - start.y) * dy
        across = abs((loc.x - start.x) * dy - (loc.y - start.y) * dx)
        # ahead within 45 degrees, and the nearest: a diagonal cell is farther
        distance = (along ** 2 + across ** 2) ** 0.5
        if along > 0.05 and across < along and distance < nearest:
            neighbour, nearest = i, distance
    if neighbour is None:
        raise ValueError('no object stands ' + <<direction>> + ' of the object')
    base_loc = Pixel2Loc(obj=base_obj, masks=masks)
    actions = [PickPlace(pick=start, place=base_loc, bounds=BOUNDS),
               PickPlace(pick=Pixel2Loc(obj=neighbour, masks=masks), place=base_loc,
                         bounds=BOUNDS)]
)" + Execute("actions");

// the angle is shown by examples, not said: each example's object turned by it
const std::string kTwist =
    kDef + R"(    # the angle is shown, not said: how far the object of each example turned
    examples = <<demos>>
    turns = []
    for before, after in examples:
        before_masks = SAM(image=before)
        after_masks = SAM(image=after)
        turns.append(MaskRotation(mask_before=before_masks[0], mask_after=after_masks[0]))
    angle = sorted(turns)[len(turns) // 2]
)" + kLook +
    R"(    # every object of the texture named: the best match, and each one of its texture
    first = CLIPRetrieval(objs=objs, query=<<dragged_texture>>)
    textures = CLIPClassify(objs=objs, attribute='texture')
    actions = []
    for i in range(len(objs)):
        if textures[i] == textures[first]:
            loc = Pixel2Loc(obj=i, masks=masks)
            actions.append(PickPlace(pick=loc, place=loc, bounds=BOUNDS, yaw_angle_degree=angle))
)" + Execute("actions");

// the objects that share one attribute with the base, whatever else they look like
const std::string kSameAttribute = kDef + kLook +
                                   R"(    base_obj = CLIPRetrieval(objs=objs, query=<<base_obj>>)
    words = CLIPClassify(objs=objs, attribute=<<attribute>>)
    place = Pixel2Loc(obj=base_obj, masks=masks)
    actions = []
    for i in range(len(objs)):
        if i != base_obj and words[i] == words[base_obj]:
            actions.append(PickPlace(pick=Pixel2Loc(obj=i, masks=masks), place=place,
                                     bounds=BOUNDS))
)" + Execute("actions");

// Pushes objects of one texture into the three-sided rectangle (open towards the objects)
// without the pushed ones reaching the line: just inside the open side when the line crosses
// the rectangle (or, drawn over it, is one mask with it), else into its middle. A straight push that would carry an object
// over the line goes round the line's nearer end by a lane beside it. Objects whose ways meet
// fewer others go first; after each push the robot looks again, since a push moves the object
// away from the mask it was found by.
const std::string kSweep = R"(# whether the way from a to b, widened by `margin`, meets the box [[x0, x1], [y0, y1]]
def way_meets(a, b, box, margin):
    for k in range(21):
        x = a[0] + (b[0] - a[0]) * k / 20
        y = a[1] + (b[1] - a[1]) * k / 20
        if box[0][0] - margin < x and x < box[0][1] + margin:
            if box[1][0] - margin < y and y < box[1][1] + margin:
                return True
    return False


# the pushes from `at` to `place`: straight, or round the line's nearer end (straight when
# the line has no mask of its own)
def way_to(at, place, line_box):
    if line_box is None or not way_meets(at, place, line_box, 0.03):
        return [place]
    lane = line_box[1][1] + 0.05
    if at[1] < (line_box[1][0] + line_box[1][1]) / 2:
        lane = line_box[1][0] - 0.05
    return [(at[0], lane), (place[0], lane), place]


# the object of a mask no larger than `area` whose centre is nearest `place`
def nearest(masks, place, area):
    best, best_distance = None, 1.0
    for j in range(len(masks)):
        loc = Pixel2Loc(obj=j, masks=masks)
        distance = abs(loc.x - place[0]) + abs(loc.y - place[1])
        if masks[j].area <= area and distance < best_distance:
            best, best_distance = loc, distance
    return best


)" + kDef + kLook +
                           R"(    zone = CLIPRetrieval(objs=objs, query=<<bounds>>)
    # a line drawn across the rectangle can be one mask with it, and no mask of its own
    line, line_box = zone, None
    try:
        line = CLIPRetrieval(objs=objs, query=<<constraint>>, pre_obj1=zone)
        line_box = MaskExtent(obj=line, masks=masks)
    except ValueError:
        pass
    shown = <<swept_obj>>
    try:
        first = CLIPRetrieval(objs=objs, query=shown, pre_obj1=zone, pre_obj2=line)
    except ValueError:
        if isinstance(shown, str):
            raise
        # a small object's texture blurs in the top view: an object whose texture has the
        # image's name, else the other object looking most like the image
        shown_objs, shown_masks = ImageCrop(image=shown, masks=SAM(image=shown))
        shown_texture = CLIPClassify(objs=shown_objs[:1], attribute='texture')[0]
        named = CLIPClassify(objs=objs, attribute='texture')
        others = []
        for i in range(len(objs)):
            if i != zone and i != line:
                others.append(i)
        row, col = get_objs_match(objs_list1=shown_objs[:1], objs_list2=[objs[i] for i in others])
        first = others[col[0]]
        for i in others:
            if named[i] == shown_texture:
                first = i
    # the objects to sweep: every one of the named object's texture
    textures = CLIPClassify(objs=objs, attribute='texture')
    swept = []
    for i in range(len(objs)):
        if i != zone and i != line and textures[i] == textures[first]:
            swept.append(i)
    count = <<count>>
    if count == 0 or count > len(swept):
        count = len(swept)
    zx, zy = MaskExtent(obj=zone, masks=masks)
    middle = Pixel2Loc(obj=zone, masks=masks)
    # a line across the rectangle leaves its open side free: the objects go 4 cm inside it;
    # a line outside it leaves all of it free: they go to its middle, round the line
    target_x = zx[1] - 0.04
    if line_box is not None:
        line_x = (line_box[0][0] + line_box[0][1]) / 2
        if line_x < zx[0] or zx[1] < line_x:
            target_x = (zx[0] + zx[1]) / 2
    # places across the middle of the zone, 6 cm apart
    slots = [middle.y - 0.06, middle.y, middle.y + 0.06]
    # objects whose first push meets fewer others go first, then those with fewer pushes
    plans = []
    for i in swept:
        at = Pixel2Loc(obj=i, masks=masks)
        slot = slots[0]
        for s in slots:
            if abs(s - at.y) < abs(slot - at.y):
                slot = s
        way = way_to((at.x, at.y), (target_x, slot), line_box)
        others = 0
        for j in range(len(objs)):
            there = Pixel2Loc(obj=j, masks=masks)
            spot = [[there.x, there.x], [there.y, there.y]]
            if j != i and j != zone and j != line and way_meets((at.x, at.y), way[0], spot, 0.04):
                others += 1
        plans.append((others, len(way), abs(at.x - target_x), i))
    plans.sort()
    taken = []
    info = {'success': True}
    for others, pushes, distance, i in plans[:count]:
        at = Pixel2Loc(obj=i, masks=masks)
        slot = None
        for s in slots:
            if s not in taken and (slot is None or abs(s - at.y) < abs(slot - at.y)):
                slot = s
        if slot is None:
            break
        taken.append(slot)
        area = 2 * masks[i].area
        for place in way_to((at.x, at.y), (target_x, slot), line_box):
            # a block already standing there (on the lane) needs no push to it
            if abs(at.x - place[0]) + abs(at.y - place[1]) < 0.01:
                continue
            info = RobotExecution(action=Push(pick=at, place=place, bounds=BOUNDS))
            if not info['success']:
                SaveFailureImage()
                return info
            # look again: the object is near where the push took it
            now = SAM(image=GetObsImage(obs))
            at = nearest(now, place, area)
    return info
)";
// a made-up adjective is shown, not said: the first object of each example pair has it and the
// second lacks it. A colour word (lighter, darker) shows as a difference in lightness, each
// pair's as a share of its sum; a height word (taller, shorter) does not show in the example
// images, which are top views, and then which of the two objects it fits is a guess.
const std::string kNovelAdj =
    kDef + R"(    # what the word means: the examples differ in lightness, or (in height) not from above
    lighter = 0.0
    for having, lacking in <<demos>>:
        light_a = sum(MaskColor(mask=SAM(image=having)[0]))
        light_b = sum(MaskColor(mask=SAM(image=lacking)[0]))
        lighter += (light_a - light_b) / (light_a + light_b)
)" + kLook +
    R"(    # the base, then the two objects of the dragged object's shape: one has the word's
    # attribute and the other the opposite
    base_obj = CLIPRetrieval(objs=objs, query=<<base_obj>>)
    first = CLIPRetrieval(objs=objs, query=<<dragged_obj>>, pre_obj1=base_obj)
    second = CLIPRetrieval(objs=objs, query=<<dragged_obj>>, pre_obj1=base_obj, pre_obj2=first)
    light_first = sum(MaskColor(mask=masks[first]))
    light_second = sum(MaskColor(mask=masks[second]))
    first_has_it = (light_first > light_second) == (lighter > 0)
    # with 'less' the object to move is the one without it
    less = <<less>>
    dragged_obj = first if first_has_it != less else second
)" + kPutMove +
    Execute("action");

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
    case Family::kFollowMotion:
      return pointing ? nullptr : &kFollowMotion;
    case Family::kFollowOrder:
      return pointing ? nullptr : &kFollowOrder;
    case Family::kOldNeighbour:
      return pointing ? nullptr : &kOldNeighbour;
    case Family::kTwist:
      return pointing ? nullptr : &kTwist;
    case Family::kSameTexture:
    case Family::kSameProfile:
      return pointing ? nullptr : &kSameAttribute;
    case Family::kSweep:
      return pointing ? nullptr : &kSweep;
    case Family::kNovelAdj:
      return pointing ? nullptr : &kNovelAdj;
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
    case Family::kFollowMotion:
      return "follow_motion";
    case Family::kFollowOrder:
      return "follow_order";
    case Family::kOldNeighbour:
      return "manipulate_old_neighbor";
    case Family::kTwist:
      return "twist";
    case Family::kSameTexture:
      return "same_texture";
    case Family::kSameProfile:
      return "same_shape";
    case Family::kSweep:
      return "sweep_without_exceeding";
    case Family::kNovelAdj:
      return "novel_adj";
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

std::string FramesSlot(const std::vector<std::string>& names) {
  std::string out = "[";
  for (size_t i = 0; i < names.size(); ++i) {
    out += (i ? ", templates['" : "templates['") + names[i] + "']";
  }
  return out + "]";
}

std::string DemosSlot(const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::string out = "[";
  for (size_t i = 0; i < pairs.size(); ++i) {
    out += std::string(i ? ",\n                " : "") + "(templates['" + pairs[i].first +
           "'], templates['" + pairs[i].second + "'])";
  }
  return out + "]";
}

std::string AttributeSlot(Family family) {
  if (family == Family::kSameTexture) return "'texture'";
  if (family == Family::kSameProfile) return "'profile'";
  return "";
}

std::string CountSlot(int count) { return std::to_string(count); }

std::string ExampleTask(const Example& example) {
  return example.task.empty() ? FamilyTask(example.family) : example.task;
}

std::vector<Example> PromptExamples(const std::string& modality) {
  auto Frames = [](int n) {
    std::vector<std::string> names;
    for (int k = 0; k < n; ++k) names.push_back("frame_" + std::to_string(k));
    return FramesSlot(names);
  };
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
        {Family::kOldNeighbour,
         Naming::kQuery,
         "First put the red swirl block into the green bowl then put the object that was "
         "previously at its west into the same green bowl.",
         0,
         {{"dragged_obj", "'the red swirl block'"},
          {"base_obj", "'the green bowl'"},
          {"direction", "'west'"}}},
        {Family::kSameProfile,
         Naming::kQuery,
         "Put all objects with the same profile as the yellow pan into it.",
         0,
         {{"base_obj", "'the yellow pan'"}, {"attribute", AttributeSlot(Family::kSameProfile)}}},
        {Family::kSweep,
         Naming::kQuery,
         "Sweep all red small blocks into the blue three-sided rectangle without exceeding "
         "the green line.",
         0,
         {{"swept_obj", "'the red small block'"},
          {"bounds", "'the blue three-sided rectangle'"},
          {"constraint", "'the green line'"},
          {"count", CountSlot(0)}}},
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
      {Family::kPut,
       Naming::kQuery,
       "This is a dax {dragged_obj_1}. This is a wug {base_obj}. Put a dax into a wug.",
       0,
       {{"dragged_obj", t("dragged_obj_1")}, {"base_obj", t("base_obj")}},
       "novel_noun"},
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
      {Family::kFollowMotion,
       Naming::kQuery,
       "Follow this motion for {dragged_obj}: {frame_0} {frame_1} {frame_2}.",
       0,
       {{"dragged_obj", t("dragged_obj")}, {"frames", Frames(3)}}},
      {Family::kFollowOrder,
       Naming::kQuery,
       "Stack objects in this order {frame_0} {frame_1} {frame_2}.",
       0,
       {{"frames", Frames(3)}}},
      {Family::kOldNeighbour,
       Naming::kQuery,
       "First put {dragged_obj} into {base_obj} then put the object that was previously at its "
       "north into the same {base_obj}.",
       0,
       {{"dragged_obj", t("dragged_obj")}, {"base_obj", t("base_obj")}, {"direction", "'north'"}}},
      {Family::kTwist,
       Naming::kQuery,
       "\"Twist\" is defined as rotating object a specific angle. For examples: From "
       "{before_twist_1} to {after_twist_1}. From {before_twist_2} to {after_twist_2}. From "
       "{before_twist_3} to {after_twist_3}. Now twist all red objects.",
       0,
       {{"demos", DemosSlot({{"before_twist_1", "after_twist_1"},
                             {"before_twist_2", "after_twist_2"},
                             {"before_twist_3", "after_twist_3"}})},
        {"dragged_texture", "'red objects'"}}},
      {Family::kSameTexture,
       Naming::kQuery,
       "Put all objects with the same texture as {base_obj} into it.",
       0,
       {{"base_obj", t("base_obj")}, {"attribute", AttributeSlot(Family::kSameTexture)}}},
      {Family::kSameProfile,
       Naming::kQuery,
       "Put all objects with the same profile as {base_obj} into it.",
       0,
       {{"base_obj", t("base_obj")}, {"attribute", AttributeSlot(Family::kSameProfile)}}},
      {Family::kSweep,
       Naming::kQuery,
       "Sweep any {swept_obj} into {bounds} without exceeding {constraint}.",
       0,
       {{"swept_obj", t("swept_obj")},
        {"bounds", t("bounds")},
        {"constraint", t("constraint")},
        {"count", CountSlot(1)}}},
      {Family::kNovelAdj,
       Naming::kQuery,
       "This is a dax {dragged_obj}. This is a blicket {base_obj}. {demo_blicker_obj_1} is "
       "kobar than {demo_less_blicker_obj_1}. {demo_blicker_obj_2} is kobar than "
       "{demo_less_blicker_obj_2}. {demo_blicker_obj_3} is kobar than "
       "{demo_less_blicker_obj_3}. Put the less kobar dax into the blicket.",
       0,
       {{"dragged_obj", t("dragged_obj")},
        {"base_obj", t("base_obj")},
        {"demos", DemosSlot({{"demo_blicker_obj_1", "demo_less_blicker_obj_1"},
                             {"demo_blicker_obj_2", "demo_less_blicker_obj_2"},
                             {"demo_blicker_obj_3", "demo_less_blicker_obj_3"}})},
        {"less", "True"}},
       "novel_adj_and_noun"},
  };
}

}  // namespace i2a::llm
