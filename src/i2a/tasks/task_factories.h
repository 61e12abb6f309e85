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
std::unique_ptr<Task> MakeNovelAdj();
std::unique_ptr<Task> MakeNovelNoun();
std::unique_ptr<Task> MakeNovelAdjAndNoun();
std::unique_ptr<Task> MakeTwist();
std::unique_ptr<Task> MakeFollowMotion();
std::unique_ptr<Task> MakeFollowOrder();
std::unique_ptr<Task> MakeSweepWithoutExceeding();
std::unique_ptr<Task> MakeSweepWithoutTouching();
std::unique_ptr<Task> MakeSameTexture();
std::unique_ptr<Task> MakeSameShape();
std::unique_ptr<Task> MakeManipulateOldNeighbor();
std::unique_ptr<Task> MakePickInOrderThenRestore();

// the levels the six tasks run at
std::vector<assets::Level> StandardLevels();

}  // namespace i2a::tasks::internal
