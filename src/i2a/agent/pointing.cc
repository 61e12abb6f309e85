#include "i2a/agent/pointing.h"

#include "i2a/core/error.h"
#include "i2a/core/rng.h"

namespace i2a::agent {
namespace {

struct Mention {
  size_t at, size;
  std::string name;
};

// every {placeholder} of the prompt, in order
std::vector<Mention> Mentions(const std::string& prompt) {
  std::vector<Mention> out;
  for (size_t open = prompt.find('{'); open != std::string::npos; open = prompt.find('{', open)) {
    size_t close = prompt.find('}', open);
    if (close == std::string::npos) break;
    out.push_back({open, close - open + 1, prompt.substr(open + 1, close - open - 1)});
    open = close;
  }
  return out;
}

const tasks::Placeholder& ObjectPlaceholder(const tasks::EpisodeSpec& spec,
                                            const std::string& name) {
  const tasks::Placeholder* p = spec.FindPlaceholder(name);
  if (!p || p->type != tasks::Placeholder::Type::kObject) {
    throw InputError("task " + spec.task + " names a scene ({" + name +
                     "}), which cannot be pointed at; --modality pointing works for tasks "
                     "whose placeholders are objects");
  }
  return *p;
}

// the workspace object a placeholder's image shows (the asset is a copy under the same name)
int ObjectId(const tasks::EpisodeSpec& spec, const tasks::Placeholder& p) {
  const std::string& name = p.scene.objects.at(0).name;
  for (size_t i = 0; i < spec.scene.objects.size(); ++i) {
    if (spec.scene.objects[i].name == name) return static_cast<int>(i) + 1;
  }
  throw Error("placeholder {" + p.name + "} shows no object of the workspace");
}

}  // namespace

std::vector<std::string> PointedPlaceholders(const tasks::EpisodeSpec& spec) {
  std::vector<std::string> out;
  for (const Mention& m : Mentions(spec.prompt)) {
    ObjectPlaceholder(spec, m.name);
    out.push_back(m.name);
  }
  return out;
}

std::string PointingInstruction(const tasks::EpisodeSpec& spec) {
  std::vector<Mention> mentions = Mentions(spec.prompt);
  std::string out = spec.prompt;
  // replace from the back so that earlier positions stay valid
  for (size_t k = mentions.size(); k-- > 0;) {
    const Mention& m = mentions[k];
    ObjectPlaceholder(spec, m.name);
    std::string words = k == 0 ? "this object" : k + 1 == mentions.size() ? "that one" : "this one";
    size_t at = m.at, size = m.size;
    if (at >= 4 && out.compare(at - 4, 4, "the ") == 0) {
      at -= 4;
      size += 4;
    }
    out.replace(at, size, words);
  }
  return out;
}

void CheckClicks(const std::vector<perception::Point>& clicks, size_t needed, cv::Size size) {
  if (clicks.size() != needed) {
    throw InputError("pointing needs one click per object the instruction points at: " +
                     std::to_string(needed) + " clicks, got " + std::to_string(clicks.size()));
  }
  for (size_t i = 0; i < clicks.size(); ++i) {
    const perception::Point& c = clicks[i];
    if (c.row < 0 || c.row >= size.height || c.col < 0 || c.col >= size.width) {
      throw InputError("click " + std::to_string(i + 1) + " (row " + std::to_string(c.row) +
                       ", col " + std::to_string(c.col) + ") is outside the " +
                       std::to_string(size.width) + "x" + std::to_string(size.height) +
                       " top view");
    }
  }
}

std::vector<perception::Point> SimulatedClicks(const tasks::EpisodeSpec& spec,
                                               const world::View& top, uint64_t seed) {
  Rng rng = Rng(seed).Fork("pointing user");
  std::vector<perception::Point> clicks;
  for (const std::string& name : PointedPlaceholders(spec)) {
    int id = ObjectId(spec, ObjectPlaceholder(spec, name));
    std::vector<cv::Point> visible;
    cv::findNonZero(top.segmentation == id, visible);
    if (visible.empty()) throw Error("the object of {" + name + "} is not visible to click on");
    const cv::Point& p =
        visible[static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(visible.size()) - 1))];
    clicks.push_back({p.y, p.x});
  }
  return clicks;
}

}  // namespace i2a::agent
