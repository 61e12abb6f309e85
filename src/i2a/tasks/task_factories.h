// The registry's constructors, one per task file. Internal to tasks/.
#pragma once

#include <memory>

#include "i2a/tasks/task.h"

namespace i2a::tasks::internal {

std::unique_ptr<Task> MakeVisualManipulation();
std::unique_ptr<Task> MakeSceneUnderstanding();
std::unique_ptr<Task> MakeRotate();
std::unique_ptr<Task> MakeRearrange();
std::unique_ptr<Task> MakeRearrangeThenRestore();
std::unique_ptr<Task> MakePickInOrderThenRestore();

// the levels the six tasks run at, and the check that a sampler was asked for one of them
std::vector<assets::Level> StandardLevels();
void CheckLevel(const TaskInfo& info, assets::Level level);

}  // namespace i2a::tasks::internal
