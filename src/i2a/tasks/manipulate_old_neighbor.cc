// Task 16 manipulate_old_neighbor: "First put {dragged_obj} into {base_obj} then put the object
// that was previously at its {direction} into the same {base_obj}." Six cells of a 3 x 2 grid
// (x in {0.375, 0.5, 0.625}, y in {-0.25, 0}; north is smaller x, west smaller y), each with a
// distinct (shape, texture) at yaw 0, one left empty; the base at (0.5, 0.25). The dragged
// object, then its old neighbour, must rest within 0.1 m of the base; the neighbour first fails.
#include "i2a/tasks/sampling.h"
#include "i2a/tasks/task_factories.h"

namespace i2a::tasks::internal {
namespace {

constexpr int kRows = 3, kCols = 2;  // rows along x, columns along y
const double kCellX[kRows] = {0.375, 0.5, 0.625};
const double kCellY[kCols] = {-0.25, 0.0};
const Vec3 kBaseAt{0.5, 0.25, 0};

struct Direction {
  std::string name;
  int drow, dcol;
};
const std::vector<Direction> kDirections = {
    {"north", -1, 0}, {"south", 1, 0}, {"west", 0, -1}, {"east", 0, 1}};

class ManipulateOldNeighbor : public Task {
 public:
  const TaskInfo& info() const override { return info_; }

  EpisodeSpec Sample(assets::Level level, uint64_t seed) const override {
    return SampleEpisode(info_, level, seed, [&](Rng& rng, const assets::LevelSets& sets,
                                                 EpisodeSpec& spec, Layout&) {
      int row = static_cast<int>(rng.UniformInt(0, kRows - 1));
      int col = static_cast<int>(rng.UniformInt(0, kCols - 1));
      std::vector<Direction> valid;
      for (const Direction& d : kDirections) {
        int r = row + d.drow, c = col + d.dcol;
        if (r >= 0 && r < kRows && c >= 0 && c < kCols) valid.push_back(d);
      }
      const Direction& dir = rng.Choice(valid);
      int dragged_cell = row * kCols + col;
      int neighbour_cell = (row + dir.drow) * kCols + col + dir.dcol;
      std::vector<int> others;
      for (int cell = 0; cell < kRows * kCols; ++cell) {
        if (cell != dragged_cell && cell != neighbour_cell) others.push_back(cell);
      }
      rng.Shuffle(others);
      others.pop_back();  // the empty cell

      int b = AddObject(spec, MakeObject("base_obj", rng.Choice(sets.BaseObjectsFor(info_.name)),
                                         rng.Choice(sets.base_textures), kBaseAt, 0, true));
      spec.bases = {b};
      std::vector<std::pair<std::string, std::string>> used;
      auto add = [&](const std::string& name, int cell) {
        auto look = DrawDistinct(rng, sets.dragged_objects, sets.dragged_textures, used);
        used.push_back(look);
        Vec3 at{kCellX[cell / kCols], kCellY[cell % kCols], 0};
        return AddObject(spec, MakeObject(name, look.first, look.second, at, 0, false));
      };
      int d = add("dragged_obj", dragged_cell);
      int n = add("neighbour", neighbour_cell);
      spec.dragged = {d, n};
      for (size_t i = 0; i < others.size(); ++i) {
        spec.distractors.push_back(add("distractor_" + std::to_string(i), others[i]));
      }
      spec.prompt = ReplaceToken(spec.prompt, "{direction}", dir.name);
      spec.words = {{"direction", dir.name}};
      spec.placeholders = {ObjectPlaceholder("dragged_obj", spec.scene.objects[d - 1]),
                           ObjectPlaceholder("base_obj", spec.scene.objects[b - 1])};
      spec.language = FillTemplate(spec.prompt, spec.placeholders);
      Goal first{.object = d, .target = kBaseAt, .pos_eps = 0.1};
      Goal then{.object = n, .target = kBaseAt, .pos_eps = 0.1};
      spec.stages = {{"put the dragged object into the base", {first}},
                     {"then its old neighbour", {first, then}}};
      spec.scene.stacked = true;  // onto each other, or into one base
      spec.fail_out_of_order = true;
      spec.order_failure = "neighbour put first";
    });
  }

 private:
  TaskInfo info_{"manipulate_old_neighbor", 16,
                 "First put {dragged_obj} into {base_obj} then put the object that was previously "
                 "at its {direction} into the same {base_obj}.",
                 4, StandardLevels()};
};

}  // namespace

std::unique_ptr<Task> MakeManipulateOldNeighbor() {
  return std::make_unique<ManipulateOldNeighbor>();
}

}  // namespace i2a::tasks::internal
