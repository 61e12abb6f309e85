// Reading goals against a world: whether a goal holds, and the action that makes it hold.
// Shared by the episode's judge and the tasks' oracles so both read the state the same way.
#pragma once

#include <optional>
#include <vector>

#include "i2a/tasks/episode_spec.h"
#include "i2a/world/world.h"

namespace i2a::tasks {

double DistXY(const Vec3& a, const Vec3& b);
// the goal holds in the world's current state
bool GoalMet(const Goal& goal, const world::World& world, double yaw_eps);

// the pick-and-place that puts object `id`'s footprint centre at `target` (xy), turned to `yaw`
// when given (by the smallest turn modulo the object's symmetry): it picks at the object's
// graspable point and compensates the grasp offset and the turn, as VIMA's oracles do
world::Action MoveObjectAction(const world::World& world, int id, const Vec3& target,
                               std::optional<double> yaw = std::nullopt);

// the 8 corners of the box of object `id` (its kind's footprint box and height at its scale) as
// the object stands now, in the world
std::vector<Vec3> BoxCorners(const world::World& world, int id);
// whether every corner (any corner) of that box lies in `area`, seen from above
bool AllCornersIn(const world::World& world, int id, const TableArea& area);
bool AnyCornerIn(const world::World& world, int id, const TableArea& area);
// how many dragged objects of a sweeping task are swept into its zone now
int CountSwept(const EpisodeSpec& spec, const world::World& world);

// a table spot for object `id` clear of every other object and of every `avoid` point by `clear`
// metres (a deterministic scan, nearest to the object first); nothing when the table is full
std::optional<Vec3> FreeSpotFor(const world::World& world, int id, const std::vector<Vec3>& avoid,
                                double clear);

}  // namespace i2a::tasks
