#include "i2a/api/api.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "i2a/api/action_resolver.h"
#include "i2a/api/checks.h"
#include "i2a/api/front_view.h"
#include "i2a/api/mask_geometry.h"
#include "i2a/api/objects.h"
#include "i2a/assets/catalogue.h"
#include "i2a/core/timer.h"
#include "i2a/perception/hungarian.h"
#include "i2a/perception/presence.h"
#include "i2a/perception/vocabulary.h"
#include "i2a/script/error.h"
#include "i2a/script/value.h"
#include "i2a/world/workspace.h"

namespace i2a::api {

using script::Args;
using script::HostError;
using script::HostFunction;
using script::Value;

namespace {

// the group headers of the paper's prompt, in order
const char* const kGroups[] = {"First Level: File IO", "Perception Modules", "Action Modules",
                               "Check Modules (look again after acting)",
                               "Third Level: Connect to Robotic Hardware"};
constexpr int kGroupCount = sizeof(kGroups) / sizeof(kGroups[0]);

struct Entry {
  int group;
  HostFunction function;
};

// the workspace bounds as programs see them: [[x_min, x_max], [y_min, y_max], [z_min, z_max]]
Value BoundsValue() {
  const world::Bounds& b = world::kBounds;
  auto pair = [](double lo, double hi) {
    return Value::NewList({Value::Float(lo), Value::Float(hi)});
  };
  return Value::NewList({pair(b.x_min, b.x_max), pair(b.y_min, b.y_max), pair(b.z_min, b.z_max)});
}

ActionObject::Bounds ParseBounds(const Args& args, std::string_view name) {
  const Value& v = args.Get(name);
  auto bad = [&] {
    return HostError("ValueError", std::string(args.function().name) + "() argument '" +
                                       std::string(name) +
                                       "' must be [[x_min, x_max], [y_min, y_max], ...]");
  };
  if (!v.is_list() && !v.is_tuple()) throw bad();
  const std::vector<Value>& rows = v.items();
  if (rows.size() < 2) throw bad();
  double lim[2][2];
  for (int i = 0; i < 2; ++i) {
    if (!rows[i].is_list() && !rows[i].is_tuple()) throw bad();
    const std::vector<Value>& pair = rows[i].items();
    if (pair.size() != 2 || !pair[0].is_number() || !pair[1].is_number()) throw bad();
    lim[i][0] = pair[0].AsFloat();
    lim[i][1] = pair[1].AsFloat();
    if (!(lim[i][0] <= lim[i][1])) throw bad();
  }
  return {lim[0][0], lim[0][1], lim[1][0], lim[1][1]};
}

// the list (or tuple) argument `name` as objects of class T
template <typename T>
std::vector<std::shared_ptr<T>> ObjectList(const Args& args, std::string_view name) {
  const Value& v = args.Get(name);
  std::string expected = std::string("a list of ") + T::kTypeName + "s";
  if (!v.is_list() && !v.is_tuple()) throw args.WrongType(name, expected, v);
  std::vector<std::shared_ptr<T>> out;
  for (const Value& item : v.items()) {
    std::shared_ptr<T> object = item.ObjectAs<T>();
    if (!object) {
      throw HostError("TypeError", args.function().name + "() argument '" + std::string(name) +
                                       "' must hold " + T::kTypeName + " objects, not " +
                                       script::TypeName(item));
    }
    out.push_back(std::move(object));
  }
  return out;
}

std::vector<int> IndexList(const Args& args, std::string_view name) {
  const Value& v = args.Get(name);
  if (!v.is_list() && !v.is_tuple()) throw args.WrongType(name, "a list of ints", v);
  std::vector<int> out;
  for (const Value& item : v.items()) {
    if (!item.is_integer()) {
      throw HostError("TypeError", args.function().name + "() argument '" + std::string(name) +
                                       "' must hold ints, not " + script::TypeName(item));
    }
    out.push_back(static_cast<int>(item.AsInt()));
  }
  return out;
}

// a camera's pixel of an object seen smaller covers this many of its larger picture's pixels
// (as the standard deviation of a Gaussian, times how many times smaller it is seen): what the
// top camera's texture filtering mixes, measured on the sweeps' stripes
constexpr double kPixelMix = 0.5;

// `rgb` and `mask` (the object's picture) become the object seen at `size` (its bounding box's):
// the picture blurred as a smaller pixel mixes it, within the mask only (so the table around it
// mixes in nowhere), then resampled
void ScaleObjectTo(cv::Size size, Image& rgb, Mask& mask) {
  cv::Rect from = MaskBox(mask);
  double shrink = std::sqrt(static_cast<double>(from.area()) / (size.width * size.height));
  cv::Mat colour, weight;
  rgb.convertTo(colour, CV_32FC3);
  mask.convertTo(weight, CV_32F, 1.0 / 255);
  cv::Mat weights;
  cv::merge(std::vector<cv::Mat>(3, weight), weights);
  colour = colour.mul(weights);
  if (shrink > 1) {
    cv::GaussianBlur(colour, colour, cv::Size(), kPixelMix * shrink);
    cv::GaussianBlur(weights, weights, cv::Size(), kPixelMix * shrink);
  }
  cv::divide(colour, cv::max(weights, 1e-3), colour);
  cv::Mat small;
  cv::resize(colour(from), small, size, 0, 0, cv::INTER_LINEAR);
  small.convertTo(rgb, CV_8UC3);
  cv::resize(mask(from), mask, size, 0, 0, cv::INTER_AREA);
  mask = mask >= 128;
}

void CheckTool(const Args& args) {
  if (args.Str("tool") != "suction") {
    throw HostError("ValueError", "tool must be 'suction' (the only end effector), got '" +
                                      args.Str("tool") + "'");
  }
}

}  // namespace

struct Api::Impl {
  Robot& robot;
  const perception::Segmenter& segmenter;
  const perception::Retriever& retriever;
  ApiOptions options;
  double perception_ms = 0;
  // API calls so far: the index of the current one is calls - 1 (for the observer)
  int calls = 0;
  // the prompt's scene images, and where their objects stand on the table once segmented
  std::vector<std::shared_ptr<const perception::Frame>> prompt_scenes = {};
  std::optional<std::vector<std::array<double, 2>>> prompt_scene_places = {};
  // the last front view MaskHeight segmented, and the union of its masks
  std::pair<std::shared_ptr<const perception::Frame>, Mask> front_objects = {};
  // verify(): the program only looks
  bool looking_only = false;
  std::vector<CheckNote> check_log = {};
  // where picks held nothing, when the options keep no list for the episode
  std::vector<std::array<double, 2>> own_missed_picks = {};

  std::vector<std::array<double, 2>>& MissedPicks() {
    return options.missed_picks ? *options.missed_picks : own_missed_picks;
  }

  // ---- images and masks ----

  std::shared_ptr<ImageObject> CurrentImage() {
    return std::make_shared<ImageObject>(std::make_shared<const perception::Frame>(robot.Observe()),
                                         Source::kWorkspace, "top view", WorkspaceFront());
  }

  // the front view of the workspace as a top view taken now shows it: observed when first
  // asked for, which is the same moment as long as the robot has not acted since
  FrontSource WorkspaceFront() {
    int steps = robot.steps();
    return [this, steps] {
      if (robot.steps() != steps) {
        throw HostError("ValueError",
                        "the robot has acted since this top view was taken, so its front view is "
                        "gone; take a new one with GetObsImage(obs)");
      }
      return std::make_shared<const perception::Frame>(robot.ObserveFront());
    };
  }

  std::shared_ptr<ImageObject> CurrentFront() {
    return std::make_shared<ImageObject>(
        std::make_shared<const perception::Frame>(robot.ObserveFront()), Source::kFront,
        "front view");
  }

  std::vector<Mask> Segment(const perception::Frame& frame,
                            const std::vector<perception::Point>* at) {
    Stopwatch t;
    std::vector<Mask> masks = at ? segmenter.SegmentAt(frame, *at, options.segment)
                                 : segmenter.Segment(frame, options.segment);
    perception_ms += t.ElapsedMs();
    return masks;
  }

  std::array<double, 2> ToTable(PixelXY p) const {
    return robot.top_camera().TablePoint({p.row, p.col});
  }

  std::shared_ptr<LocationObject> LocationOf(std::shared_ptr<const MaskObject> mask) {
    std::array<double, 2> xy = ToTable(MaskCentre(mask->mask()));
    return std::make_shared<LocationObject>(xy[0], xy[1], std::move(mask));
  }

  // a template as an image query: the largest object the segmenter finds in it
  perception::Crop TemplateCrop(const ImageObject& image, const std::string& fn) {
    if (image.source() == Source::kTemplateScene) {
      throw HostError("ValueError", fn + "() query is a scene image; segment it with SAM and "
                                         "crop it with ImageCrop, then match the crops");
    }
    std::vector<Mask> masks = Segment(image.frame(), nullptr);
    if (masks.empty()) throw HostError("ValueError", fn + "() found no object in the query image");
    size_t largest = 0;
    for (size_t i = 1; i < masks.size(); ++i) {
      if (cv::countNonZero(masks[i]) > cv::countNonZero(masks[largest])) largest = i;
    }
    return perception::MakeCrops(image.frame(), {masks[largest]})[0];
  }

  // ---- executing actions ----

  // where the objects of the prompt's scenes stand on the table (a scene is seen by the
  // workspace camera): a distractor moved there would block a goal of a program that moves
  // distractors in a batch of their own
  const std::vector<std::array<double, 2>>& PromptScenePlaces() {
    if (!prompt_scene_places) {
      prompt_scene_places.emplace();
      for (const auto& scene : prompt_scenes) {
        for (const Mask& m : Segment(*scene, nullptr)) {
          prompt_scene_places->push_back(ToTable(MaskCentre(m)));
        }
      }
    }
    return *prompt_scene_places;
  }

  // the robot does what its end effector does: a program that asks the other fails clearly
  void CheckActionFitsTool(const ActionObject& a) const {
    bool spatula = robot.tool() == world::EndEffector::kSpatula;
    if (spatula && !a.push()) {
      throw HostError("ValueError",
                      "the robot holds the spatula in this task: it pushes (Push), it cannot pick");
    }
    if (!spatula && a.push()) {
      throw HostError("ValueError",
                      "the robot holds the suction cup in this task: it picks and "
                      "places (PickPlace), it cannot push");
    }
  }

  world::Action Resolve(const ActionObject& a, const std::vector<std::array<double, 2>>& targets) {
    CheckActionFitsTool(a);
    const MaskObject* pick_mask = a.pick().mask();
    if (!pick_mask) throw HostError("ValueError", "the pick location has no object mask");
    // a goal scene is seen by the workspace camera, so its masks mark workspace places too; an
    // object template is not a place
    if (pick_mask->image().source() == Source::kTemplateObject) {
      throw HostError("ValueError",
                      "the pick location is in an object template, not in the workspace");
    }
    if (pick_mask->image().source() == Source::kFront) {
      throw HostError("ValueError",
                      "the pick location is in a front view, which shows heights, "
                      "not table places; pick at a top view's mask");
    }
    perception::Frame view = robot.Observe();
    std::vector<Mask> now = Segment(view, nullptr);
    // what changed since the pick's mask was seen tells only of a mask of the workspace
    const Image* seen = pick_mask->image().source() == Source::kWorkspace
                            ? &pick_mask->image().frame().rgb
                            : nullptr;
    Mask object = PickMaskNow(pick_mask->mask(), seen, now, view.rgb);
    const world::CameraModel& cam = robot.top_camera();
    if (a.push()) {
      // a planned push's later pushes find the object where the push before left it
      double gap = pick_mask->image().source() == Source::kPlanned ? kPlannedBladeGap : kBladeGap;
      return ResolvePush(object, {a.place()->x(), a.place()->y()}, a.bounds(), cam, gap);
    }
    std::array<double, 2> target;
    if (a.place()) {
      target = {a.place()->x(), a.place()->y()};
    } else {
      // out of the way, clear of the batch's targets and of the prompt's scenes' objects
      std::vector<std::array<double, 2>> keep_clear = targets;
      for (const auto& p : PromptScenePlaces()) keep_clear.push_back(p);
      target = FreeSpot(object, now, keep_clear, cam);
    }
    return ResolvePickPlace(object, MaterialSeen(object, view.rgb), target, a.turn(), a.bounds(),
                            cam, MissedPicks());
  }

  // the dict RobotExecution returns: what the robot knows, never the task's verdict
  static Value Report(bool all_held, int executed, int steps) {
    Value d = Value::NewDict();
    d.AsDict().Set(Value::Str("success"), Value::Bool(all_held));
    d.AsDict().Set(Value::Str("executed"), Value::Int(executed));
    d.AsDict().Set(Value::Str("steps"), Value::Int(steps));
    return d;
  }

  // ---- the functions ----

  Value GetObsImage(const Args&) { return Value::Object(CurrentImage()); }

  Value SaveFailureImage(const Args&) { return Value::Str(robot.SaveFailureImage()); }

  Value SAM(const Args& args) {
    std::shared_ptr<ImageObject> image = args.Object<ImageObject>("image");
    std::vector<perception::Point> points;
    const Value& p = args.Get("points");
    if (!p.is_none()) {
      if (!p.is_list() && !p.is_tuple()) throw args.WrongType("points", "a list of (row, col)", p);
      for (const Value& item : p.items()) {
        bool pair = (item.is_list() || item.is_tuple()) && item.items().size() == 2 &&
                    item.items()[0].is_number() && item.items()[1].is_number();
        if (!pair) throw HostError("ValueError", "SAM() points must be (row, col) pairs");
        points.push_back({static_cast<int>(item.items()[0].AsFloat()),
                          static_cast<int>(item.items()[1].AsFloat())});
      }
    } else if (!options.clicks.empty() && image->source() == Source::kWorkspace) {
      points = options.clicks;
    }
    std::vector<Mask> masks = Segment(image->frame(), points.empty() ? nullptr : &points);
    if (options.observer)
      options.observer->Segmented(calls - 1, {image->frame().rgb, masks, points});
    std::vector<Value> out;
    for (Mask& m : masks)
      out.push_back(Value::Object(std::make_shared<MaskObject>(std::move(m), image)));
    return Value::NewList(std::move(out));
  }

  Value ImageCrop(const Args& args) {
    std::shared_ptr<ImageObject> image = args.Object<ImageObject>("image");
    std::vector<std::shared_ptr<MaskObject>> masks = ObjectList<MaskObject>(args, "masks");
    std::vector<Mask> raw;
    for (const auto& m : masks) raw.push_back(m->mask());
    Stopwatch t;
    std::vector<perception::Crop> crops = perception::MakeCrops(image->frame(), raw);
    perception_ms += t.ElapsedMs();
    std::vector<Value> objs, kept;
    for (size_t i = 0; i < crops.size(); ++i) {
      objs.push_back(Value::Object(std::make_shared<CropObject>(std::move(crops[i]))));
      kept.push_back(Value::Object(masks[i]));
    }
    return Value::NewTuple({Value::NewList(std::move(objs)), Value::NewList(std::move(kept))});
  }

  Value CLIPRetrieval(const Args& args) {
    std::vector<std::shared_ptr<CropObject>> objs = ObjectList<CropObject>(args, "objs");
    std::vector<perception::Crop> crops;
    for (const auto& o : objs) crops.push_back(o->crop());
    std::vector<int> excluded;
    for (const char* name : {"pre_obj1", "pre_obj2"}) {
      const Value& v = args.Get(name);
      if (v.is_none()) continue;
      if (!v.is_integer()) throw args.WrongType(name, "int or None", v);
      excluded.push_back(static_cast<int>(v.AsInt()));
    }
    const Value& q = args.Get("query");
    perception::Crop query_crop;
    perception::Query query;
    if (q.is_str()) {
      query = perception::Query::Text(q.AsStr());
    } else if (auto image = q.ObjectAs<ImageObject>()) {
      query_crop = TemplateCrop(*image, "CLIPRetrieval");
      query = perception::Query::Image(query_crop);
    } else if (auto crop = q.ObjectAs<CropObject>()) {
      query = perception::Query::Image(crop->crop());
    } else {
      throw args.WrongType("query", "str, Image or Crop", q);
    }
    Stopwatch t;
    std::vector<double> scores;
    std::string why;
    try {
      if (!crops.empty()) scores = retriever.Scores(crops, query);
    } catch (const perception::NoMatch& e) {
      // a text naming nothing the retriever knows: no crop can be it, the same ValueError
      why = e.what();
      scores.assign(crops.size(), 0);
    }
    perception_ms += t.ElapsedMs();
    // words naming an object no crop looks like are refused, not read as the nearest guess
    if (why.empty() && query.is_text() && !crops.empty()) {
      why = Absent(crops, query.text, excluded).value_or("");
    }
    std::optional<int> chosen;
    if (why.empty()) {
      try {
        chosen = perception::BestMatch(scores, query, excluded);
      } catch (const perception::NoMatch& e) {
        why = e.what();
      }
    }
    if (options.observer) ShowRetrieval(crops, query, scores, excluded, chosen);
    if (!chosen) throw HostError("ValueError", why);
    return Value::Int(*chosen);
  }

  void ShowRetrieval(const std::vector<perception::Crop>& crops, const perception::Query& query,
                     const std::vector<double>& scores, const std::vector<int>& excluded,
                     std::optional<int> chosen) {
    Retrieval r{.text_query = query.text, .scores = scores, .excluded = excluded, .chosen = chosen};
    for (const perception::Crop& c : crops) r.crops.push_back(c.image);
    if (!query.is_text()) r.image_query = query.image->image;
    options.observer->Retrieved(calls - 1, r);
  }

  Value GetObjsMatch(const Args& args) {
    auto a = ObjectList<CropObject>(args, "objs_list1");
    auto b = ObjectList<CropObject>(args, "objs_list2");
    std::vector<perception::Crop> ca, cb;
    for (const auto& o : a) ca.push_back(o->crop());
    for (const auto& o : b) cb.push_back(o->crop());
    Stopwatch t;
    auto [rows, cols] = perception::MatchMaxScore(retriever.Similarity(ca, cb));
    perception_ms += t.ElapsedMs();
    std::vector<Value> r, c;
    for (int i : rows) r.push_back(Value::Int(i));
    for (int j : cols) c.push_back(Value::Int(j));
    return Value::NewTuple({Value::NewList(std::move(r)), Value::NewList(std::move(c))});
  }

  // the name among `names` that scores highest for each crop (the vocabulary's names as text
  // queries: zero-shot classification, on every backend)
  std::vector<std::string> BestNames(const std::vector<perception::Crop>& crops,
                                     const std::vector<std::string>& names) {
    Stopwatch t;
    std::vector<std::string> out;
    for (const std::vector<int>& best : perception::RankNames(retriever, crops, names, 1)) {
      out.push_back(names[best[0]]);
    }
    perception_ms += t.ElapsedMs();
    return out;
  }

  // why words name an object that is not on the table (perception/presence.h), or nothing
  std::optional<std::string> Absent(const std::vector<perception::Crop>& crops,
                                    const std::string& text, const std::vector<int>& excluded) {
    Stopwatch t;
    std::optional<std::string> why = perception::WhyAbsent(retriever, crops, text, excluded);
    perception_ms += t.ElapsedMs();
    return why;
  }

  // VIMA's profiles: the outline's family a shape belongs to
  static std::string ProfileWord(const std::string& kind) {
    switch (assets::FindKind(kind).profile) {
      case assets::Profile::kSquareLike:
        return "square";
      case assets::Profile::kCircleLike:
        return "round";
      case assets::Profile::kNone:
        break;
    }
    return "other";
  }

  Value CLIPClassify(const Args& args) {
    std::vector<perception::Crop> crops;
    for (const auto& o : ObjectList<CropObject>(args, "objs")) crops.push_back(o->crop());
    std::string attribute = args.Str("attribute");
    const perception::Vocabulary& v = retriever.vocabulary();
    std::vector<std::string> names;
    if (attribute == "texture") {
      names = perception::TextureNames(v);
    } else if (attribute == "shape" || attribute == "profile") {
      names = perception::KindNames(v);
    } else {
      throw HostError("ValueError",
                      "CLIPClassify() attribute must be 'texture', 'shape' or "
                      "'profile', got '" +
                          attribute + "'");
    }
    std::vector<Value> out;
    for (const std::string& name : BestNames(crops, names)) {
      out.push_back(Value::Str(attribute == "profile" ? ProfileWord(name) : name));
    }
    return Value::NewList(std::move(out));
  }

  // clockwise degrees seen from above for a turn counter-clockwise as an image shows it (rows
  // down): the same sense unless the camera's image is a mirror of the table seen from above
  double ClockwiseFromAbove(double image_degrees) const {
    std::array<double, 2> o = ToTable({0, 0}), right = ToTable({0, 1}), down = ToTable({1, 0});
    double cross = (right[0] - o[0]) * (down[1] - o[1]) - (right[1] - o[1]) * (down[0] - o[0]);
    // image counter-clockwise turns +col towards -row; on the table that is counter-clockwise
    // when (right, down) is a clockwise pair
    return cross < 0 ? -image_degrees : image_degrees;
  }

  Value MaskRotation(const Args& args) {
    auto before = args.Object<MaskObject>("mask_before");
    auto after = args.Object<MaskObject>("mask_after");
    if (before->mask().size() != after->mask().size()) {
      throw HostError("ValueError", "MaskRotation() masks come from images of different sizes");
    }
    Stopwatch t;
    double degrees = ClockwiseFromAbove(MaskTurnDegrees(before->mask(), after->mask()));
    perception_ms += t.ElapsedMs();
    if (degrees >= 180) degrees -= 360;
    return Value::Float(degrees);
  }

  // the mean RGB of the pixels of the mask's own image under it: what a camera can say of an
  // object's colour (and so of how light or dark it is) without naming it
  Value MaskColor(const Args& args) {
    auto m = args.Object<MaskObject>("mask");
    const Mask& mask = m->mask();
    const Image& rgb = m->image().frame().rgb;
    if (mask.size() != rgb.size()) {
      throw HostError("ValueError", "MaskColor() mask is not the size of its image");
    }
    if (cv::countNonZero(mask) == 0) throw HostError("ValueError", "MaskColor() mask is empty");
    cv::Scalar mean = cv::mean(rgb, mask);
    return Value::NewTuple({Value::Float(mean[0]), Value::Float(mean[1]), Value::Float(mean[2])});
  }

  // How much the colours of an object's picture vary: the standard deviation of r, g and b over
  // the mask's inside (its edge pixels mix with what lies around it). A plain object's is near 0,
  // a textured one's grows with how far apart its colours lie, where two textures of one mean
  // colour differ. With `seen_as` the picture is first scaled to that mask's size, as a camera
  // that sees the object that large mixes its texture's colours in each pixel.
  Value MaskTexture(const Args& args) {
    auto m = args.Object<MaskObject>("mask");
    Mask mask = m->mask();
    Image rgb = m->image().frame().rgb;
    if (mask.size() != rgb.size()) {
      throw HostError("ValueError", "MaskTexture() mask is not the size of its image");
    }
    if (cv::countNonZero(mask) == 0) throw HostError("ValueError", "MaskTexture() mask is empty");
    if (!args.IsNone("seen_as")) {
      const Mask& other = args.Object<MaskObject>("seen_as")->mask();
      if (cv::countNonZero(other) == 0) {
        throw HostError("ValueError", "MaskTexture() seen_as is empty");
      }
      ScaleObjectTo(MaskBox(other).size(), rgb, mask);
    }
    Mask inside;
    cv::erode(mask, inside, cv::Mat());
    if (cv::countNonZero(inside) == 0) inside = mask;
    if (cv::countNonZero(inside) == 0) {
      throw HostError("ValueError", "MaskTexture() mask is too small at the size of seen_as");
    }
    cv::Scalar mean, spread;
    cv::meanStdDev(rgb, mean, spread, inside);
    return Value::NewTuple(
        {Value::Float(spread[0]), Value::Float(spread[1]), Value::Float(spread[2])});
  }

  // ---- heights, from the front camera ----

  // the front view of what `image` shows, or a precise refusal
  std::shared_ptr<const perception::Frame> FrontOf(const ImageObject& image,
                                                   const std::string& fn) {
    if (image.source() == Source::kFront) {
      throw HostError("ValueError", fn + "() image is a front view already; give the top view "
                                         "or template it belongs to");
    }
    std::shared_ptr<const perception::Frame> front = image.Front();
    if (!front) throw HostError("ValueError", fn + "() has no front view of the " + image.name());
    return front;
  }

  Value FrontView(const Args& args) {
    auto image = args.Object<ImageObject>("image");
    return Value::Object(std::make_shared<ImageObject>(FrontOf(*image, "FrontView"), Source::kFront,
                                                       "front view of the " + image->name()));
  }

  // what the segmenter finds in a front view (the union of its masks), once per front view
  const Mask& FrontObjects(const std::shared_ptr<const perception::Frame>& front) {
    if (front_objects.first != front) {
      std::vector<Mask> masks = Segment(*front, nullptr);
      if (options.observer) options.observer->Segmented(calls - 1, {front->rgb, masks, {}});
      Mask all = Mask::zeros(front->rgb.size(), CV_8UC1);
      for (const Mask& m : masks) all |= m;
      front_objects = {front, all};
    }
    return front_objects.second;
  }

  Value MaskHeight(const Args& args) {
    auto masks = ObjectList<MaskObject>(args, "masks");
    std::shared_ptr<const MaskObject> target = MaskAt(args, args.Get("obj"), masks);
    const ImageObject& image = target->image();
    if (cv::countNonZero(target->mask()) == 0) {
      throw HostError("ValueError", "MaskHeight() mask is empty");
    }
    std::shared_ptr<const perception::Frame> front = FrontOf(image, "MaskHeight");
    const Mask& objects = FrontObjects(front);
    const world::CameraModel& top_camera = robot.top_camera();
    world::CameraModel front_camera =
        world::FrontCamera(std::max(1, top_camera.height / world::kImageHeight));
    Stopwatch t;
    std::optional<double> height = HeightAboveTable(
        {image.frame().rgb, target->mask()}, {front->rgb, objects}, top_camera, front_camera);
    perception_ms += t.ElapsedMs();
    if (!height) {
      throw HostError("ValueError",
                      "MaskHeight() does not see the object in the front view of the " +
                          image.name() + ": something nearer hides it");
    }
    return Value::Float(*height);
  }

  std::shared_ptr<const MaskObject> MaskAt(const Args& args, const Value& obj,
                                           const std::vector<std::shared_ptr<MaskObject>>& masks,
                                           std::string_view name = "obj") {
    if (auto m = obj.ObjectAs<MaskObject>()) return m;
    if (!obj.is_integer()) throw args.WrongType(name, "int or Mask", obj);
    int64_t i = obj.AsInt();
    int64_t n = static_cast<int64_t>(masks.size());
    if (i < -n || i >= n) {
      throw HostError("IndexError", "mask index " + std::to_string(i) + " out of range (" +
                                        std::to_string(n) + " masks)");
    }
    return masks[i < 0 ? i + n : i];
  }

  Value Pixel2Loc(const Args& args) {
    auto masks = ObjectList<MaskObject>(args, "masks");
    return Value::Object(LocationOf(MaskAt(args, args.Get("obj"), masks)));
  }

  // the turn PickPlace asks for, radians counter-clockwise; angles in programs are clockwise
  static double Turn(const Args& args) {
    if (!args.IsNone("yaw_angle_degree")) return -DegToRad(args.Float("yaw_angle_degree"));
    if (args.IsNone("yaw_angle")) return 0;
    const Value& degrees = args.Get("degrees");
    if (!degrees.is_bool()) throw args.WrongType("degrees", "bool", degrees);
    double a = args.Float("yaw_angle");
    return -(degrees.AsBool() ? DegToRad(a) : a);
  }

  // a mask's extent on the table, as [[x_min, x_max], [y_min, y_max]] like BOUNDS: where its
  // pixels' corners fall in robot coordinates
  Value MaskExtent(const Args& args) {
    auto masks = ObjectList<MaskObject>(args, "masks");
    ActionObject::Bounds e = ExtentOf(MaskAt(args, args.Get("obj"), masks)->mask(), "MaskExtent");
    auto pair = [](double u, double v) {
      return Value::NewList({Value::Float(u), Value::Float(v)});
    };
    return Value::NewList({pair(e.x_min, e.x_max), pair(e.y_min, e.y_max)});
  }

  ActionObject::Bounds ExtentOf(const Mask& mask, const std::string& fn) const {
    cv::Rect box = MaskBox(mask);
    if (box.empty()) throw HostError("ValueError", fn + "() mask is empty");
    std::array<double, 2> a = ToTable({static_cast<double>(box.y), static_cast<double>(box.x)});
    std::array<double, 2> b =
        ToTable({static_cast<double>(box.y + box.height), static_cast<double>(box.x + box.width)});
    return {std::min(a[0], b[0]), std::max(a[0], b[0]), std::min(a[1], b[1]), std::max(a[1], b[1])};
  }

  // a place: a location, or an (x, y) pair of robot coordinates computed by the program
  static std::shared_ptr<LocationObject> PlaceArg(const Args& args) {
    const Value& v = args.Get("place");
    if (auto loc = v.ObjectAs<LocationObject>()) return loc;
    bool pair = (v.is_list() || v.is_tuple()) && v.items().size() == 2 &&
                v.items()[0].is_number() && v.items()[1].is_number();
    if (!pair) throw args.WrongType("place", "Location or an (x, y) pair of numbers", v);
    return std::make_shared<LocationObject>(v.items()[0].AsFloat(), v.items()[1].AsFloat(),
                                            nullptr);
  }

  Value PickPlace(const Args& args) {
    CheckTool(args);
    auto pick = args.Object<LocationObject>("pick");
    auto place = PlaceArg(args);
    if (!args.IsNone("yaw_angle_degree") && !args.IsNone("yaw_angle")) {
      throw HostError("TypeError", "PickPlace() takes yaw_angle_degree or yaw_angle, not both");
    }
    return Value::Object(
        std::make_shared<ActionObject>(pick, place, Turn(args), ParseBounds(args, "bounds")));
  }

  Value Push(const Args& args) {
    auto pick = args.Object<LocationObject>("pick");
    auto place = PlaceArg(args);
    return Value::Object(
        std::make_shared<ActionObject>(pick, place, 0.0, ParseBounds(args, "bounds"), true));
  }

  // a planned push: one Push per push of the way PlanPushWay finds from the masks given, each
  // picking the object by its mask moved to where the push before is to leave it
  Value PlanPush(const Args& args) {
    auto pick = args.Object<LocationObject>("pick");
    auto place = PlaceArg(args);
    ActionObject::Bounds bounds = ParseBounds(args, "bounds");
    if (!pick->mask()) throw HostError("ValueError", "PlanPush() pick has no object mask");
    const Mask& object = pick->mask()->mask();
    Mask line = args.IsNone("line") ? Mask() : args.Object<MaskObject>("line")->mask();
    Mask avoid = Mask::zeros(object.size(), CV_8UC1);
    if (!args.IsNone("avoid")) {
      for (const auto& m : ObjectList<MaskObject>(args, "avoid")) {
        if (m->mask().size() != object.size()) {
          throw HostError("ValueError", "PlanPush() masks come from images of different sizes");
        }
        avoid |= FilledMask(m->mask());
      }
    }
    const world::CameraModel& cam = robot.top_camera();
    auto planned = std::make_shared<ImageObject>(pick->mask()->image().frame_ptr(),
                                                 Source::kPlanned, "planned push");
    std::vector<Value> pushes;
    // every push of the way comes down kPlannedBladeGap behind the object, the first too
    std::shared_ptr<const LocationObject> at = std::make_shared<LocationObject>(
        pick->x(), pick->y(), std::make_shared<MaskObject>(object, planned));
    for (const auto& p : PlanPushWay(object, {place->x(), place->y()}, line, avoid, bounds, cam)) {
      auto there = std::make_shared<MaskObject>(MaskMovedTo(object, p, cam), planned);
      auto next = std::make_shared<LocationObject>(p[0], p[1], there);
      pushes.push_back(Value::Object(std::make_shared<ActionObject>(at, next, 0.0, bounds, true)));
      at = next;
    }
    return Value::NewList(std::move(pushes));
  }

  Value DistractorActions(const Args& args) {
    CheckTool(args);
    auto masks = ObjectList<MaskObject>(args, "mask_obs");
    std::vector<int> keep = IndexList(args, "obj_list");
    std::vector<Value> actions;
    const world::Bounds& b = world::kBounds;
    for (size_t i = 0; i < masks.size(); ++i) {
      if (std::find(keep.begin(), keep.end(), static_cast<int>(i)) != keep.end()) continue;
      actions.push_back(Value::Object(std::make_shared<ActionObject>(
          LocationOf(masks[i]), nullptr, 0.0,
          ActionObject::Bounds{b.x_min, b.x_max, b.y_min, b.y_max})));
    }
    return Value::NewList(std::move(actions));
  }

  Value RearrangeActions(const Args& args) {
    CheckTool(args);
    auto picks = ObjectList<MaskObject>(args, "pick_masks");
    auto places = ObjectList<MaskObject>(args, "place_masks");
    std::vector<int> pi = IndexList(args, "pick_ind"), qi = IndexList(args, "place_ind");
    if (pi.size() != qi.size()) {
      throw HostError("ValueError", "RearrangeActions() pick_ind and place_ind differ in length (" +
                                        std::to_string(pi.size()) + " and " +
                                        std::to_string(qi.size()) + ")");
    }
    ActionObject::Bounds bounds = ParseBounds(args, "bounds");
    std::vector<Value> actions;
    for (size_t k = 0; k < pi.size(); ++k) {
      auto pick = MaskAt(args, Value::Int(pi[k]), picks);
      auto place = MaskAt(args, Value::Int(qi[k]), places);
      actions.push_back(Value::Object(
          std::make_shared<ActionObject>(LocationOf(pick), LocationOf(place), 0.0, bounds)));
    }
    return Value::NewList(std::move(actions));
  }

  Value RobotExecution(const Args& args) {
    if (looking_only) {
      throw HostError("RuntimeError",
                      "verify() only looks: RobotExecution() is refused while it runs; act in "
                      "main(), which runs again when verify() says the instruction is not done");
    }
    const Value& v = args.Get("action");
    std::vector<std::shared_ptr<ActionObject>> batch;
    if (auto one = v.ObjectAs<ActionObject>()) {
      batch.push_back(one);
    } else if (v.is_list() || v.is_tuple()) {
      batch = ObjectList<ActionObject>(args, "action");
    } else {
      throw args.WrongType("action", "Action or a list of Actions", v);
    }
    // every place target of the batch, so that moving a distractor never blocks one
    std::vector<std::array<double, 2>> targets;
    for (const auto& a : batch) {
      if (a->place()) targets.push_back({a->place()->x(), a->place()->y()});
    }
    bool all_held = true;
    int executed = 0;
    for (const auto& a : batch) {
      if (!robot.accepting()) {
        throw script::Halt("the episode is over after " + std::to_string(robot.steps()) +
                           " actions; the robot takes no more");
      }
      world::Action action = Resolve(*a, targets);
      bool held = robot.Execute(action).held;
      // the cup came down where the object's material was not: the next pick tries elsewhere
      if (!held && !a->push()) MissedPicks().push_back(action.pose0_position);
      all_held = held && all_held;
      ++executed;
    }
    return Report(all_held, executed, robot.steps());
  }

  // ---- the checks a program makes on a fresh view ----

  // the masks of the optional list argument `name` (None: no list)
  std::vector<std::shared_ptr<MaskObject>> OptionalMasks(const Args& args, std::string_view name) {
    if (args.IsNone(name)) return {};
    return ObjectList<MaskObject>(args, name);
  }

  // a check compares places on the table: a mask of an object template is not one
  static void RequireTableView(const Args& args, const MaskObject& m, std::string_view name) {
    if (m.image().source() == Source::kTemplateObject) {
      throw HostError("ValueError", args.function().name + "() argument '" + std::string(name) +
                                        "' is a mask of an object template, not of the "
                                        "workspace or a scene it shows");
    }
  }

  std::vector<int> IndicesOf(const std::vector<std::shared_ptr<MaskObject>>& masks,
                             const MaskObject& m) const {
    std::vector<int> out;
    for (size_t i = 0; i < masks.size(); ++i) {
      if (masks[i].get() == &m) out.push_back(static_cast<int>(i));
    }
    return out;
  }

  // what a check looked at and decided goes to the record and the observer; the view drawn is
  // the image of the first mask it names
  void NoteCheck(const std::string& function, const std::vector<const MaskObject*>& looked_at,
                 std::string looked, std::string decided) {
    check_log.push_back({function, looked, decided});
    if (!options.observer) return;
    Check c{.function = function, .looked = std::move(looked), .decided = std::move(decided)};
    if (!looked_at.empty()) c.image = looked_at[0]->image().frame().rgb;
    for (const MaskObject* m : looked_at) c.masks.push_back(m->mask());
    options.observer->Checked(calls - 1, c);
  }

  static std::string Format(const char* format, double a, double b = 0, double c = 0,
                            double d = 0) {
    char text[160];
    std::snprintf(text, sizeof text, format, a, b, c, d);
    return text;
  }

  static std::string IndexWords(const std::vector<int>& indices) {
    std::string out = "[";
    for (size_t i = 0; i < indices.size(); ++i) {
      out += (i ? ", " : "") + std::to_string(indices[i]);
    }
    return out + "]";
  }

  static Value IndexValue(const std::vector<int>& indices) {
    std::vector<Value> out;
    for (int i : indices) out.push_back(Value::Int(i));
    return Value::NewList(std::move(out));
  }

  std::string PlaceWords(const MaskObject& m) const {
    std::array<double, 2> xy = ToTable(MaskCentre(m.mask()));
    return Format("(%.3f, %.3f)", xy[0], xy[1]);
  }

  Value IsInside(const Args& args) {
    auto masks = OptionalMasks(args, "masks");
    auto obj = MaskAt(args, args.Get("obj"), masks, "obj");
    auto base = MaskAt(args, args.Get("base"), masks, "base");
    RequireTableView(args, *obj, "obj");
    RequireTableView(args, *base, "base");
    Inside in = InsideOf(obj->mask(), base->mask());
    NoteCheck("IsInside", {obj.get(), base.get()},
              "the object at " + PlaceWords(*obj) + " against the base at " + PlaceWords(*base),
              Format("%.0f%% of the object lies in the base's outline: ", 100 * in.fraction) +
                  (in.inside ? "inside" : "not inside"));
    return Value::Bool(in.inside);
  }

  Value IsRotated(const Args& args) {
    auto before = args.Object<MaskObject>("mask_before");
    auto after = args.Object<MaskObject>("mask_after");
    double asked = args.Float("yaw_angle_degree");
    double tolerance = args.Float("tolerance");
    if (!(tolerance >= 0 && tolerance <= 180)) {
      throw HostError("ValueError", "IsRotated() tolerance must be from 0 to 180 degrees");
    }
    if (before->mask().size() != after->mask().size()) {
      throw HostError("ValueError", "IsRotated() masks come from images of different sizes");
    }
    Stopwatch t;
    // the image's sense and the program's are the same or mirrored: the map is its own inverse
    api::Turn turn =
        TurnAgainst(before->mask(), after->mask(), ClockwiseFromAbove(asked), tolerance);
    perception_ms += t.ElapsedMs();
    NoteCheck("IsRotated", {after.get(), before.get()},
              Format("the object's mask now against its mask before, turned %.0f degrees "
                     "clockwise (within %.0f)",
                     asked, tolerance),
              Format("overlap %.2f at the asked turn, %.2f at the best: ", turn.asked_overlap,
                     turn.best_overlap) +
                  (turn.matches ? "turned as asked" : "not turned as asked"));
    return Value::Bool(turn.matches);
  }

  Value OutOfPlace(const Args& args) {
    auto objs = ObjectList<CropObject>(args, "objs");
    auto masks = ObjectList<MaskObject>(args, "masks");
    auto goal_objs = ObjectList<CropObject>(args, "goal_objs");
    auto goal_masks = ObjectList<MaskObject>(args, "goal_masks");
    double tolerance = args.Float("tolerance");
    if (objs.size() != masks.size() || goal_objs.size() != goal_masks.size()) {
      throw HostError("ValueError", "OutOfPlace() needs one mask per crop: objs and masks (" +
                                        std::to_string(objs.size()) + ", " +
                                        std::to_string(masks.size()) +
                                        "), goal_objs and "
                                        "goal_masks (" +
                                        std::to_string(goal_objs.size()) + ", " +
                                        std::to_string(goal_masks.size()) + ")");
    }
    if (!(tolerance > 0)) throw HostError("ValueError", "OutOfPlace() tolerance must be positive");
    for (const auto& m : masks) RequireTableView(args, *m, "masks");
    for (const auto& m : goal_masks) RequireTableView(args, *m, "goal_masks");
    std::vector<perception::Crop> now, goal;
    for (const auto& o : objs) now.push_back(o->crop());
    for (const auto& o : goal_objs) goal.push_back(o->crop());
    Stopwatch t;
    auto [rows, cols] = perception::MatchMaxScore(retriever.Similarity(now, goal));
    perception_ms += t.ElapsedMs();
    std::vector<int> out;
    std::vector<const MaskObject*> looked_at;
    for (size_t k = 0; k < rows.size(); ++k) {
      std::array<double, 2> a = ToTable(MaskCentre(masks[rows[k]]->mask()));
      std::array<double, 2> b = ToTable(MaskCentre(goal_masks[cols[k]]->mask()));
      if (std::hypot(a[0] - b[0], a[1] - b[1]) > tolerance) {
        out.push_back(rows[k]);
        looked_at.push_back(masks[rows[k]].get());
      }
    }
    std::sort(out.begin(), out.end());
    NoteCheck("OutOfPlace", looked_at,
              std::to_string(rows.size()) + " objects matched to the goal's " +
                  std::to_string(goal.size()) +
                  Format(", each within %.3f m of its goal place", tolerance),
              out.empty() ? "every matched object is in its goal place"
                          : "out of place: " + IndexWords(out));
    return IndexValue(out);
  }

  // the zone argument as a box on the table: a mask's extent, or [[x_min, x_max], [y_min, y_max]]
  ActionObject::Bounds ZoneBox(const Args& args,
                               const std::vector<std::shared_ptr<MaskObject>>& masks,
                               std::shared_ptr<const MaskObject>& zone_mask) {
    const Value& v = args.Get("zone");
    if (v.is_list() || v.is_tuple()) return ParseBounds(args, "zone");
    zone_mask = MaskAt(args, v, masks, "zone");
    RequireTableView(args, *zone_mask, "zone");
    return ExtentOf(zone_mask->mask(), "InZone");
  }

  Value InZone(const Args& args) {
    auto masks = ObjectList<MaskObject>(args, "masks");
    std::shared_ptr<const MaskObject> zone_mask;
    ActionObject::Bounds z = ZoneBox(args, masks, zone_mask);
    std::vector<int> skip = zone_mask ? IndicesOf(masks, *zone_mask) : std::vector<int>{};
    if (args.Get("zone").is_integer()) skip.push_back(static_cast<int>(args.Get("zone").AsInt()));
    std::vector<int> out;
    std::vector<const MaskObject*> looked_at;
    if (zone_mask) looked_at.push_back(zone_mask.get());
    for (size_t i = 0; i < masks.size(); ++i) {
      if (std::find(skip.begin(), skip.end(), static_cast<int>(i)) != skip.end()) continue;
      RequireTableView(args, *masks[i], "masks");
      // the zone seen again in this view is not in itself
      if (zone_mask && masks[i]->mask().size() == zone_mask->mask().size() &&
          MaskIou(masks[i]->mask(), zone_mask->mask()) >= kSameMaskIoU) {
        continue;
      }
      std::array<double, 2> centre = ToTable(MaskCentre(masks[i]->mask()));
      if (InBox(centre, {{{z.x_min, z.x_max}, {z.y_min, z.y_max}}})) {
        out.push_back(static_cast<int>(i));
        looked_at.push_back(masks[i].get());
      }
    }
    NoteCheck("InZone", looked_at,
              std::to_string(masks.size()) +
                  Format(" masks' centres against the zone x %.3f to %.3f, y %.3f to %.3f", z.x_min,
                         z.x_max, z.y_min, z.y_max),
              "in the zone: " + IndexWords(out));
    return IndexValue(out);
  }

  Value TouchesLine(const Args& args) {
    auto masks = ObjectList<MaskObject>(args, "masks");
    auto line = MaskAt(args, args.Get("line"), masks, "line");
    RequireTableView(args, *line, "line");
    std::vector<int> ignore =
        args.IsNone("ignore") ? std::vector<int>{} : IndexList(args, "ignore");
    if (args.Get("line").is_integer()) ignore.push_back(static_cast<int>(args.Get("line").AsInt()));
    std::vector<Mask> raw;
    for (const auto& m : masks) {
      RequireTableView(args, *m, "masks");
      if (m->mask().size() != line->mask().size()) {
        throw HostError("ValueError", "TouchesLine() masks come from images of different sizes");
      }
      raw.push_back(m->mask());
    }
    std::vector<int> out = TouchingLine(raw, line->mask(), ignore);
    std::vector<const MaskObject*> looked_at = {line.get()};
    for (int i : out) looked_at.push_back(masks[i].get());
    NoteCheck("TouchesLine", looked_at,
              std::to_string(masks.size()) + " masks against the line at " + PlaceWords(*line),
              out.empty() ? "nothing touches the line" : "touching the line: " + IndexWords(out));
    return IndexValue(out);
  }

  // ---- what the robot sees, for the writer's follow-up ----

  std::vector<SeenObject> DescribeScene() {
    std::shared_ptr<ImageObject> view = CurrentImage();
    std::vector<Mask> masks = Segment(view->frame(), nullptr);
    Stopwatch t;
    std::vector<perception::Crop> crops = perception::MakeCrops(view->frame(), masks);
    perception_ms += t.ElapsedMs();
    const perception::Vocabulary& v = retriever.vocabulary();
    std::vector<std::string> texture = BestNames(crops, perception::TextureNames(v)),
                             shape = BestNames(crops, perception::KindNames(v));
    std::vector<SeenObject> out;
    for (size_t i = 0; i < masks.size(); ++i) {
      std::array<double, 2> xy = ToTable(MaskCentre(masks[i]));
      out.push_back({xy[0], xy[1], texture[i], shape[i]});
    }
    return out;
  }
};

namespace {

using Method = Value (Api::Impl::*)(const Args&);

HostFunction Fn(Api::Impl* impl, std::string name, std::vector<script::Param> params,
                std::string doc, Method method) {
  HostFunction f;
  f.name = std::move(name);
  f.params = std::move(params);
  f.doc = std::move(doc);
  f.callback = [impl, method](const Args& args) {
    ++impl->calls;
    return (impl->*method)(args);
  };
  return f;
}

// every API function, in prompt order; `impl` may be null when only the docs are wanted
std::vector<Entry> Entries(Api::Impl* impl) {
  using P = script::Param;
  Value none;
  Value suction = Value::Str("suction");
  using I = Api::Impl;
  return {
      {0, Fn(impl, "GetObsImage", {P{"obs"}},
             "Returns the current top-view image of the workspace from the observation `obs`.",
             &I::GetObsImage)},
      {0, Fn(impl, "SaveFailureImage", {},
             "Saves the current top and front images when execution fails; returns where they "
             "were saved.",
             &I::SaveFailureImage)},
      {1, Fn(impl, "SAM", {P{"image"}, P{"points", none}},
             "Segments every object in `image` and returns a list of masks, largest first. With "
             "`points` (a list of (row, col) clicks), the mask under each click, in click order; "
             "in pointing mode `points` defaults to the user's clicks, and points=[] segments "
             "every object.",
             &I::SAM)},
      {1, Fn(impl, "ImageCrop", {P{"image"}, P{"masks"}},
             "Cuts one crop per mask out of `image` (the masked pixels on black, cut to the "
             "mask's box). Returns (objs, masks).",
             &I::ImageCrop)},
      {1,
       Fn(impl, "CLIPRetrieval", {P{"objs"}, P{"query"}, P{"pre_obj1", none}, P{"pre_obj2", none}},
          "Returns the index of the crop in `objs` that best matches `query`: a text "
          "description such as 'the red heart', a template image such as "
          "templates['dragged_obj'], or a crop. Indices `pre_obj1` and `pre_obj2` are already "
          "taken and never returned. Raises ValueError when nothing matches (for a text: when "
          "no object looks like all it names).",
          &I::CLIPRetrieval)},
      {1, Fn(impl, "get_objs_match", {P{"objs_list1"}, P{"objs_list2"}},
             "Matches two lists of crops one to one by similarity (Hungarian algorithm). Returns "
             "(row, col): objs_list1[row[k]] corresponds to objs_list2[col[k]].",
             &I::GetObjsMatch)},
      {1, Fn(impl, "CLIPClassify", {P{"objs"}, P{"attribute"}},
             "Names one attribute of every crop in `objs`, as a list of words in their order: "
             "attribute='texture' gives its texture ('red', 'red and blue stripe', ...), "
             "'shape' its shape ('heart', 'letter R', 'bowl', ...) and 'profile' its outline's "
             "family ('square' for blocks, frames, squares, containers and pallets, 'round' for "
             "rings, rounds, bowls and pans, 'other'). Crops with equal words share that "
             "attribute.",
             &I::CLIPClassify)},
      {1, Fn(impl, "MaskRotation", {P{"mask_before"}, P{"mask_after"}},
             "Returns the angle in degrees, clockwise seen from above as yaw_angle_degree "
             "counts, by which the object of `mask_before` turned to lie as in `mask_after` "
             "(masks of one object in two images by the same camera, such as a "
             "demonstration's before and after scenes), in [-180, 180).",
             &I::MaskRotation)},
      {1, Fn(impl, "MaskColor", {P{"mask"}},
             "Returns the mean colour (r, g, b), each 0-255, of the pixels under `mask` in the "
             "image it was segmented from (a workspace view or a template). Its lightness, "
             "sum(MaskColor(mask=m)) / 3, tells a lighter object from a darker one.",
             &I::MaskColor)},
      {1, Fn(impl, "MaskTexture", {P{"mask"}, P{"seen_as", none}},
             "Returns how much the colour varies over the object of `mask`: the standard "
             "deviation (r, g, b), each 0-255, of its image's pixels inside the mask (less its "
             "edge). Near 0 for a plain object, larger for a texture of colours farther apart. "
             "With `seen_as` (a mask of the object in another image, such as the top view) the "
             "picture is scaled to that mask's size first, so a template's large picture is "
             "compared at the size the camera sees the object.",
             &I::MaskTexture)},
      {1, Fn(impl, "FrontView", {P{"image"}},
             "Returns the front camera's view (from the robot's side, 45 degrees down) of what "
             "`image` shows: a template's, or the workspace's when the top view was taken. For "
             "looking, not for places.",
             &I::FrontView)},
      {1, Fn(impl, "MaskHeight", {P{"obj"}, P{"masks"}},
             "Returns the height in metres above the table of the object of top-view mask `obj` "
             "(an index into `masks`, or a mask), measured in the front view of its image.",
             &I::MaskHeight)},
      {2, Fn(impl, "Pixel2Loc", {P{"obj"}, P{"masks"}},
             "Returns the robot-frame location of the centre of mask `obj` (an index into "
             "`masks`, or a mask). The location remembers its mask.",
             &I::Pixel2Loc)},
      {2, Fn(impl, "MaskExtent", {P{"obj"}, P{"masks"}},
             "Returns the robot-frame extent of mask `obj` (an index into `masks`, or a mask) "
             "on the table as [[x_min, x_max], [y_min, y_max]], like BOUNDS: where a zone or a "
             "line begins and ends, which its centre alone does not say.",
             &I::MaskExtent)},
      {2, Fn(impl, "PickPlace",
             {P{"pick"}, P{"place"}, P{"bounds"}, P{"yaw_angle_degree", none}, P{"tool", suction},
              P{"yaw_angle", none}, P{"degrees", Value::Bool(true)}},
             "One pick-and-place action: picks the object at `pick` (on its material) and puts "
             "its centre on `place` (a location, or an (x, y) pair of robot coordinates), turned "
             "clockwise by `yaw_angle_degree` degrees seen from above (or `yaw_angle`, in "
             "degrees unless degrees=False). "
             "Locations are clamped to `bounds`; a rotation picks and places at one location "
             "with an angle.",
             &I::PickPlace)},
      {2, Fn(impl, "Push", {P{"pick"}, P{"place"}, P{"bounds"}},
             "One push of the spatula, the robot's tool in the sweeping tasks: the blade comes "
             "down near the table just behind the object at location `pick` and drives it "
             "straight so that its centre ends on location `place` (a location, or an (x, y) "
             "pair); whatever stands in the way "
             "is pushed along. Locations are clamped to `bounds`.",
             &I::Push)},
      {2,
       Fn(impl, "PlanPush", {P{"pick"}, P{"place"}, P{"bounds"}, P{"line", none}, P{"avoid", none}},
          "Plans the spatula's pushes that carry the object at location `pick` to `place` "
          "(a location or an (x, y) pair) with the object never touching mask `line` and "
          "neither it nor the blade touching the masks in list `avoid` (objects that must "
          "not move): the shortest way, in as few straight pushes as stay clear. Returns the "
          "list of Push actions, for RobotExecution; raises ValueError when the object or "
          "the place is too near them, RuntimeError when no way exists.",
          &I::PlanPush)},
      {2, Fn(impl, "DistractorActions", {P{"mask_obs"}, P{"obj_list"}, P{"tool", suction}},
             "Returns actions that move every object of `mask_obs` whose index is not in "
             "`obj_list` out of the way (to free table space clear of every place target).",
             &I::DistractorActions)},
      {2, Fn(impl, "RearrangeActions",
             {P{"pick_masks"}, P{"place_masks"}, P{"pick_ind"}, P{"place_ind"}, P{"bounds"},
              P{"tool", suction}},
             "Returns one pick-and-place per matched pair: the object of "
             "pick_masks[pick_ind[k]] goes to the place of place_masks[place_ind[k]].",
             &I::RearrangeActions)},
      {3, Fn(impl, "IsInside", {P{"obj"}, P{"base"}, P{"masks", none}},
             "Returns whether the object of mask `obj` lies inside the base of mask `base` "
             "(each an index into `masks`, or a mask): at least half of the object's mask within "
             "the base's outline. `base` may come from an earlier view than `obj`.",
             &I::IsInside)},
      {3, Fn(impl, "IsRotated",
             {P{"mask_before"}, P{"mask_after"}, P{"yaw_angle_degree"},
              P{"tolerance", Value::Float(10)}},
             "Returns whether the object of `mask_before` turned clockwise by `yaw_angle_degree` "
             "degrees (within `tolerance` either way) lies as in `mask_after`, its mask in a "
             "fresh view. An object with a symmetry passes at each of its equivalent turns.",
             &I::IsRotated)},
      {3, Fn(impl, "OutOfPlace",
             {P{"objs"}, P{"masks"}, P{"goal_objs"}, P{"goal_masks"},
              P{"tolerance", Value::Float(0.05)}},
             "Matches the workspace's crops `objs` (with their `masks`, from a fresh view) to the "
             "goal scene's crops `goal_objs` (with `goal_masks`) one to one by similarity, and "
             "returns the sorted list of indices into `masks` of the matched objects whose centre "
             "is more than `tolerance` metres from their goal object's: the ones out of place "
             "([] when the scene matches the goal).",
             &I::OutOfPlace)},
      {3, Fn(impl, "InZone", {P{"masks"}, P{"zone"}},
             "Returns the list of indices into `masks` of the objects whose centre lies in the "
             "zone: `zone` is a mask (or an index into `masks`), taken as its extent on the "
             "table, or an extent [[x_min, x_max], [y_min, y_max]]. The zone's own mask, in "
             "`masks` or seen again there, is left out.",
             &I::InZone)},
      {3, Fn(impl, "TouchesLine", {P{"masks"}, P{"line"}, P{"ignore", none}},
             "Returns the list of indices into `masks` of the objects touching the line of mask "
             "`line` (an index into `masks`, then left out, or a mask, such as the line's in the "
             "first view): any of their pixels on the line's extent. Masks that are the line "
             "itself and the indices in `ignore` (such as the zone's) are left out.",
             &I::TouchesLine)},
      {4, Fn(impl, "RobotExecution", {P{"action"}},
             "Executes one action or a list of actions now, in order, and returns a "
             "dict with 'success' (every action's pick held an object, or its push met one), "
             "'executed' (actions "
             "run by this call) and 'steps' (actions run so far). Once the episode is over the "
             "robot stops and the program ends.",
             &I::RobotExecution)},
  };
}

// the current observation; GetObsImage(obs) and obs['rgb']['top'] read the world as it is now
class ObservationObject : public script::HostObject {
 public:
  static constexpr const char* kTypeName = "Observation";
  explicit ObservationObject(Api::Impl* impl) : impl_(impl) {}
  std::string TypeName() const override { return kTypeName; }
  std::string Repr() const override { return "<Observation: top and front RGB views>"; }
  std::optional<Value> GetItem(const Value& key) const override {
    if (!key.is_str() || key.AsStr() != "rgb") {
      throw HostError("KeyError", key.is_str() ? script::StrRepr(key.AsStr()) : script::Repr(key));
    }
    Value views = Value::NewDict();
    views.AsDict().Set(Value::Str("top"), Value::Object(impl_->CurrentImage()));
    views.AsDict().Set(Value::Str("front"), Value::Object(impl_->CurrentFront()));
    return views;
  }

 private:
  Api::Impl* impl_;
};

}  // namespace

Api::Api(Robot& robot, const perception::Segmenter& segmenter,
         const perception::Retriever& retriever, ApiOptions options)
    : impl_(new Impl{robot, segmenter, retriever, std::move(options)}) {}

Api::~Api() = default;

double Api::perception_ms() const { return impl_->perception_ms; }

void Api::set_looking_only(bool looking_only) { impl_->looking_only = looking_only; }

const std::vector<CheckNote>& Api::checks() const { return impl_->check_log; }

std::vector<SeenObject> Api::DescribeScene() { return impl_->DescribeScene(); }

void Api::Bind(script::Interpreter& interp, const std::vector<Template>& templates) {
  for (Entry& e : Entries(impl_.get())) interp.RegisterFunction(std::move(e.function));
  interp.SetGlobal("obs", Value::Object(std::make_shared<ObservationObject>(impl_.get())));
  interp.SetGlobal("BOUNDS", BoundsValue());
  Value cache = Value::NewDict();
  impl_->prompt_scenes.clear();
  impl_->prompt_scene_places.reset();
  for (const Template& t : templates) {
    auto frame = std::make_shared<const perception::Frame>(t.frame);
    if (t.scene) impl_->prompt_scenes.push_back(frame);
    FrontSource front;
    if (t.front) {
      front = [render = t.front] { return std::make_shared<const perception::Frame>(render()); };
    }
    auto image = std::make_shared<ImageObject>(
        frame, t.scene ? Source::kTemplateScene : Source::kTemplateObject,
        "template '" + t.name + "'", std::move(front));
    cache.AsDict().Set(Value::Str(t.name), Value::Object(image));
  }
  interp.SetGlobal("templates", cache);
}

namespace {

// every function's docs, or only those `detailed` names (the others by their signature alone)
std::string ApiDocs(const std::set<std::string>* detailed) {
  std::string out;
  std::vector<Entry> entries = Entries(nullptr);
  for (int g = 0; g < kGroupCount; ++g) {
    if (g == 1) out += "Second Level: Core Modules\n\n";
    out += std::string(kGroups[g]) + "\n\n";
    if (g == 0) {
      out +=
          "obs: the current observation.\n"
          "templates: the environment cache of the instruction's images, a dict keyed by "
          "placeholder name ('dragged_obj', 'base_obj', 'scene', ...).\n"
          "BOUNDS: the action-space bounds [[x_min, x_max], [y_min, y_max], [z_min, z_max]].\n\n";
    }
    std::string signatures;  // the functions shown by their signature alone
    for (const Entry& e : entries) {
      if (e.group != g) continue;
      if (!detailed || detailed->count(e.function.name)) {
        out += e.function.Signature() + "\n    " + e.function.doc + "\n\n";
      } else {
        signatures += e.function.Signature() + "\n";
      }
    }
    if (!signatures.empty()) out += "Also available (signatures only):\n" + signatures + "\n";
  }
  return out;
}

}  // namespace

std::string ApiDocs() { return ApiDocs(nullptr); }

std::string ApiDocs(const std::set<std::string>& detailed) { return ApiDocs(&detailed); }

}  // namespace i2a::api
