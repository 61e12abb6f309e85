// Internal to llm/families/: each family file's spec, which families.cc puts in the table, and
// what the examples of several families write alike.
//
//   const FamilySpec& PutFamily();           // defined in put.cc
//   TemplateRef("base_obj") == "templates['base_obj']"
#pragma once

#include <string>

#include "i2a/llm/families/families.h"

namespace i2a::llm::internal {

const FamilySpec& PutFamily();
const FamilySpec& PutFromSceneFamily();
const FamilySpec& RotateFamily();
const FamilySpec& RearrangeFamily();
const FamilySpec& RearrangeRestoreFamily();
const FamilySpec& PutInOrderFamily();
const FamilySpec& FollowMotionFamily();
const FamilySpec& FollowOrderFamily();
const FamilySpec& OldNeighbourFamily();
const FamilySpec& TwistFamily();
const FamilySpec& SameTextureFamily();
const FamilySpec& SameProfileFamily();
const FamilySpec& SweepFamily();
const FamilySpec& NovelAdjFamily();

// how a program names the image of an instruction's placeholder: templates['base_obj']
std::string TemplateRef(const std::string& placeholder);
// the <<frames>> slot of frames frame_0 ... frame_{n-1}
std::string FramesOf(int n);

}  // namespace i2a::llm::internal
