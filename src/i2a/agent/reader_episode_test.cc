// The reader on meaning, end to end: a table of instructions in a person's own words, at least
// ten for each task family (verbs WordNet places, pronouns, passive, desire, modal, question and
// polite forms, verb pairs, angles as noun phrases, rearranging said without the word,
// references split over clauses, constraints in other words), each run with the defaults
// (offline writer, classic perception) on a real episode and judged by the task's own goals;
// and a table of instructions that name something absent or impossible, each refused before
// any action. Each row is a test of its own, so that ctest spreads them.
#include <gtest/gtest.h>

#include "i2a/agent/episode_runner.h"
#include "i2a/tasks/task.h"

namespace i2a::agent {
namespace {

using Words = std::map<std::string, std::string>;

// the episode's own words: its placeholders' descriptions ("red heart") and its word slots
Words EpisodeWords(const std::string& task, uint64_t seed, const std::string& level) {
  tasks::EpisodeSpec spec = tasks::FindTask(task).Sample(assets::ParseLevel(level), seed);
  Words w;
  for (const tasks::Placeholder& p : spec.placeholders) w[p.name] = p.description;
  for (const auto& [slot, word] : spec.words) w[slot] = word;
  return w;
}

// `text` with each <<slot>> replaced by the episode's word
std::string Fill(std::string text, const Words& words) {
  for (const auto& [slot, word] : words) {
    std::string token = "<<" + slot + ">>";
    for (size_t at = text.find(token); at != std::string::npos; at = text.find(token)) {
      text.replace(at, token.size(), word);
    }
  }
  return text;
}

struct Row {
  const char* name;
  const char* task;
  const char* instruction;  // with <<slots>> for the episode's words
  const char* modality = "multi";
  uint64_t seed = 1;
  const char* level = "L1";
};

EpisodeRecord Run(const Row& row) {
  EpisodeOptions o{.task = row.task, .level = row.level, .seed = row.seed,
                   .modality = row.modality};
  o.instruction = Fill(row.instruction, EpisodeWords(row.task, row.seed, row.level));
  return RunEpisode(o);
}

std::string RowName(const testing::TestParamInfo<Row>& info) { return info.param.name; }

// ---- carried out ----

#define TWIST(rest) \
  "\"Twist\" is defined as rotating object a specific angle. For examples: From " \
  "{before_twist_1} to {after_twist_1}. From {before_twist_2} to {after_twist_2}. From " \
  "{before_twist_3} to {after_twist_3}. " rest
#define NOUNS(rest)                                                                        \
  "This is a <<novel_name_dragged_obj>> {dragged_obj_1}. This is a <<novel_name_base_obj>> " \
  "{base_obj}. " rest
#define COMPARED(rest)                                                                    \
  "{demo_blicker_obj_1} is <<novel_adj>> than {demo_less_blicker_obj_1}. "                \
  "{demo_blicker_obj_2} is <<novel_adj>> than {demo_less_blicker_obj_2}. "                \
  "{demo_blicker_obj_3} is <<novel_adj>> than {demo_less_blicker_obj_3}. " rest

const Row kCarriedOut[] = {
    // 01 put
    {"put_verb_pair", "visual_manipulation", "Grab the {dragged_obj} and drop it into the {base_obj}."},
    {"put_modal", "visual_manipulation", "The {dragged_obj} should go in the {base_obj}."},
    {"put_desire_passive", "visual_manipulation", "I'd like the {dragged_obj} placed into the {base_obj}."},
    {"put_wordnet_stick", "visual_manipulation", "Could you please stick the {dragged_obj} in the {base_obj}?"},
    {"put_target_first", "visual_manipulation", "Into the {base_obj}, put the {dragged_obj}."},
    {"put_question_passive", "visual_manipulation", "Can the {dragged_obj} be moved onto the {base_obj}?"},
    {"put_pick_then_place", "visual_manipulation", "Please pick up the {dragged_obj}, then place it inside the {base_obj}."},
    {"put_slide_over", "visual_manipulation", "Slide the {dragged_obj} over to the {base_obj}."},
    {"put_two_sentences", "visual_manipulation", "Take the {dragged_obj}. Put it onto the {base_obj}."},
    {"put_want_you_to", "visual_manipulation", "I want you to put the {dragged_obj} into the {base_obj}."},
    {"put_deposit_thanks", "visual_manipulation", "Would you deposit the {dragged_obj} in the {base_obj}, thanks."},
    {"put_text_so_that", "visual_manipulation", "Move the <<dragged_obj>> so that it ends up in the <<base_obj>>.", "text"},
    {"put_text_lift_set_down", "visual_manipulation", "Lift the <<dragged_obj>> and set it down on the <<base_obj>>.", "text"},
    {"put_text_needs_to_go", "visual_manipulation", "The <<dragged_obj>> needs to go inside the <<base_obj>>.", "text"},
    {"put_text_relative", "visual_manipulation", "Put the <<dragged_obj>>, which is on the table, into the <<base_obj>>.", "text"},
    {"put_pointing_pick_drop", "visual_manipulation", "Pick this up and drop it onto that.", "pointing"},
    {"put_pointing_question", "visual_manipulation", "Could you move this one into that one?", "pointing"},
    {"put_pointing_goes", "visual_manipulation", "This goes in there.", "pointing"},
    // 03 rotate
    {"rotate_noun_turn", "rotate", "Give the {dragged_obj} a <<angle>> degree turn."},
    {"rotate_modal_passive", "rotate", "The {dragged_obj} should be rotated by <<angle>> degrees."},
    {"rotate_question_through", "rotate", "Can you rotate the {dragged_obj} through <<angle>> degrees?"},
    {"rotate_desire", "rotate", "I'd like the {dragged_obj} turned <<angle>> degrees clockwise."},
    {"rotate_wordnet_pivot", "rotate", "Pivot the {dragged_obj} by <<angle>> degrees."},
    {"rotate_twirl_seed2", "rotate", "Twirl {dragged_obj} <<angle>> degrees please", "multi", 2},
    {"rotate_noun_rotation", "rotate", "Apply a <<angle>> degree rotation to the {dragged_obj}."},
    {"rotate_pronoun_after", "rotate", "Spin the {dragged_obj} round by <<angle>> degrees.", "multi", 2},
    {"rotate_text_spin_noun", "rotate", "Please give the <<dragged_obj>> a <<angle>>\xc2\xb0 spin.", "text"},
    {"rotate_text_needs", "rotate", "The <<dragged_obj>> needs a <<angle>> degree rotation.", "text", 2},
    {"rotate_pointing_noun", "rotate", "Give this a <<angle>> degree turn.", "pointing"},
    {"rotate_pointing_passive", "rotate", "Could this one be rotated <<angle>> degrees?", "pointing"},
    // 02 put from a scene
    {"scene_split_reference", "scene_understanding", "In {scene} there is a <<dragged_texture>> object; put it into the <<base_texture>> one."},
    {"scene_there_is", "scene_understanding", "There's a <<dragged_texture>> object in {scene}. Move it onto the <<base_texture>> object."},
    {"scene_take_from", "scene_understanding", "Take the <<dragged_texture>> object from {scene} and drop it in the <<base_texture>> object."},
    {"scene_modal", "scene_understanding", "The <<dragged_texture>> object shown in {scene} should go into the <<base_texture>> object."},
    {"scene_looking_at", "scene_understanding", "Looking at {scene}, place the <<dragged_texture>> object inside the <<base_texture>> object."},
    {"scene_you_see", "scene_understanding", "Could you put the <<dragged_texture>> object you see in {scene} into the <<base_texture>> object?"},
    {"scene_grab_then", "scene_understanding", "Grab the <<dragged_texture>> object seen in {scene}, then drop it onto the <<base_texture>> object."},
    {"scene_desire", "scene_understanding", "I'd like the <<dragged_texture>> object from {scene} placed in the <<base_texture>> object."},
    {"scene_find_and_move", "scene_understanding", "Find the <<dragged_texture>> object in {scene} and move it into the <<base_texture>> object."},
    {"scene_shows", "scene_understanding", "{scene} shows a <<dragged_texture>> object. Put it in the <<base_texture>> object, please."},
    // 04 rearrange
    {"rearrange_match", "rearrange", "Make the table match {scene}."},
    {"rearrange_reproduce", "rearrange", "Reproduce the layout in {scene}."},
    {"rearrange_set_up_as_in", "rearrange", "Set the objects up as in {scene}."},
    {"rearrange_move_to_match", "rearrange", "Move the objects to match {scene}."},
    {"rearrange_question", "rearrange", "Can you arrange things so they look like {scene}?"},
    {"rearrange_want", "rearrange", "I want the workspace to look exactly like {scene}."},
    {"rearrange_everything_where", "rearrange", "Put everything where it is in {scene}."},
    {"rearrange_organise", "rearrange", "Please organise the objects the way {scene} shows."},
    {"rearrange_recreate", "rearrange", "Recreate {scene}."},
    {"rearrange_so_it_matches", "rearrange", "Rearrange the table so it matches {scene}."},
    {"rearrange_look_like", "rearrange", "Make it look like {scene}, please."},
    // 05 rearrange then restore
    {"restore_put_everything_back", "rearrange_then_restore", "Move the objects to match {scene}, then put everything back where it was."},
    {"restore_match_restore", "rearrange_then_restore", "Make the table match {scene} and then restore it."},
    {"restore_reproduce_return", "rearrange_then_restore", "Reproduce {scene}; afterwards, return everything to its original place."},
    {"restore_undo", "rearrange_then_restore", "Set everything up as in {scene}, then undo that."},
    {"restore_move_back", "rearrange_then_restore", "First arrange the objects like {scene}, and after that move them back."},
    {"restore_copy_layout", "rearrange_then_restore", "Copy the layout of {scene}, then put the objects back where they started."},
    {"restore_once_done_reset", "rearrange_then_restore", "Rearrange to match {scene}. Once done, reset everything to the way it was."},
    {"restore_question", "rearrange_then_restore", "Could you make the workspace look like {scene} and then bring it back to how it was?"},
    {"restore_revert", "rearrange_then_restore", "Match {scene}, then revert."},
    {"restore_put_them_all_back", "rearrange_then_restore", "Arrange things as in {scene} and then put them all back."},
    // 17 put in order then restore
    {"order_then_back", "pick_in_order_then_restore", "Put {dragged_obj} into {base_obj_1}, then into {base_obj_2}, and then put it back where it was."},
    {"order_subject_first", "pick_in_order_then_restore", "First the {dragged_obj} goes into the {base_obj_1}; next move it to the {base_obj_2}; finally return it to its starting container."},
    {"order_sentences", "pick_in_order_then_restore", "Move the {dragged_obj} into the {base_obj_1}. After that, put it in the {base_obj_2}. Then put it back in its original container."},
    {"order_restore_it", "pick_in_order_then_restore", "Place {dragged_obj} in {base_obj_1} and then in {base_obj_2}, then restore it."},
    {"order_take_to", "pick_in_order_then_restore", "Take the {dragged_obj} to the {base_obj_1}, then to the {base_obj_2}, then back to where it started."},
    {"order_question", "pick_in_order_then_restore", "Could you drop the {dragged_obj} in the {base_obj_1}, then in the {base_obj_2}, and finally return it?"},
    {"order_three_sentences", "pick_in_order_then_restore", "Put {dragged_obj} into {base_obj_1}. Then put it into {base_obj_2}. Then return it to the original container."},
    {"order_text_pick_drop", "pick_in_order_then_restore", "Pick up the <<dragged_obj>>, drop it in the <<base_obj_1>>, then move it to the <<base_obj_2>>, then bring it back to the container it started in.", "text"},
    {"order_text_goes_first", "pick_in_order_then_restore", "The <<dragged_obj>> goes into the <<base_obj_1>> first, then into the <<base_obj_2>>, and finally back into its original container.", "text"},
    {"order_pointing", "pick_in_order_then_restore", "Move this into this one, then into that one, then put it back where it was.", "pointing"},
    // 10 follow motion (L4)
    {"motion_like_this", "follow_motion", "Move the {dragged_obj} like this: {frame_0} {frame_1} {frame_2}.", "multi", 1, "L4"},
    {"motion_have_follow", "follow_motion", "Have {dragged_obj} follow {frame_0}, {frame_1} and {frame_2}.", "multi", 1, "L4"},
    {"motion_modal", "follow_motion", "The {dragged_obj} should move as shown: {frame_0} {frame_1} {frame_2}.", "multi", 2, "L4"},
    {"motion_through_positions", "follow_motion", "Take {dragged_obj} through these positions: {frame_0} {frame_1} {frame_2}.", "multi", 1, "L4"},
    {"motion_go_where", "follow_motion", "Please make the {dragged_obj} go where these frames show: {frame_0}, {frame_1}, {frame_2}.", "multi", 2, "L4"},
    {"motion_copy_trajectory", "follow_motion", "Copy this trajectory with {dragged_obj}: {frame_0} {frame_1} {frame_2}.", "multi", 1, "L4"},
    {"motion_bare_list", "follow_motion", "{dragged_obj}: {frame_0} then {frame_1} then {frame_2}.", "multi", 2, "L4"},
    {"motion_push_around", "follow_motion", "Push the {dragged_obj} around as in {frame_0} {frame_1} {frame_2}.", "multi", 1, "L4"},
    {"motion_frames_first", "follow_motion", "Follow the frames {frame_0} {frame_1} {frame_2} with the {dragged_obj}.", "multi", 2, "L4"},
    {"motion_want_steps", "follow_motion", "I want {dragged_obj} to follow the steps in {frame_0}, {frame_1} and {frame_2}.", "multi", 1, "L4"},
    // 11 follow order
    {"stack_like_this", "follow_order", "Stack the objects like this: {frame_0} {frame_1} {frame_2}.", "multi", 2},
    {"stack_build", "follow_order", "Build this stack: {frame_0}, {frame_1}, {frame_2}.", "multi", 3},
    {"stack_pile_up", "follow_order", "Pile things up as shown in {frame_0} {frame_1} {frame_2}.", "multi", 2},
    {"stack_on_top", "follow_order", "Put the objects on top of each other like {frame_0}, then {frame_1}, then {frame_2}.", "multi", 3},
    {"stack_question", "follow_order", "Can you stack them following {frame_0} {frame_1} {frame_2}?", "multi", 2},
    {"stack_moves", "follow_order", "Do these moves one after another: {frame_0} {frame_1} {frame_2}.", "multi", 3},
    {"stack_make_go", "follow_order", "Make the stack go {frame_0}, {frame_1}, {frame_2}.", "multi", 2},
    {"stack_arrange_order", "follow_order", "Arrange the objects in the order shown by {frame_0}, {frame_1} and {frame_2}.", "multi", 3},
    {"stack_repeat", "follow_order", "Please repeat what these frames show: {frame_0} {frame_1} {frame_2}.", "multi", 2},
    {"stack_step_by_step", "follow_order", "Stack up the blocks step by step: {frame_0} {frame_1} {frame_2}.", "multi", 3},
    // 16 old neighbour
    {"neighbour_whatever", "manipulate_old_neighbor", "Put {dragged_obj} into {base_obj}, then put whatever used to be <<direction>> of it into the same {base_obj}."},
    {"neighbour_also", "manipulate_old_neighbor", "Move the {dragged_obj} onto the {base_obj}, and then also the object that was to its <<direction>>.", "multi", 2},
    {"neighbour_subject", "manipulate_old_neighbor", "The {dragged_obj} goes in the {base_obj}; after that, the one that stood <<direction>> of it goes there too."},
    {"neighbour_former", "manipulate_old_neighbor", "First place {dragged_obj} in {base_obj}. Then take its former <<direction>> neighbour and put it in {base_obj} as well.", "multi", 2},
    {"neighbour_previously", "manipulate_old_neighbor", "Drop {dragged_obj} into {base_obj}, then the object previously <<direction>> of it into {base_obj} too."},
    {"neighbour_modal", "manipulate_old_neighbor", "Put {dragged_obj} in {base_obj}. Next, the object that was at its <<direction>> should go into {base_obj}.", "multi", 2},
    {"neighbour_verb_pair", "manipulate_old_neighbor", "Grab the {dragged_obj} and put it in the {base_obj}, then do the same with its old <<direction>> neighbour."},
    {"neighbour_text", "manipulate_old_neighbor", "Put the <<dragged_obj>> into the <<base_obj>>, then put the object that used to be <<direction>> of it in there as well.", "text"},
    {"neighbour_text_previous", "manipulate_old_neighbor", "Place the <<dragged_obj>> in the <<base_obj>> and then its previous <<direction>> neighbour too.", "text", 2},
    {"neighbour_question", "manipulate_old_neighbor", "Could you put {dragged_obj} inside {base_obj} and then move the object that was <<direction>> of it into {base_obj}?"},
    // 09 twist
    {"twist_rotate_same_way", "twist", TWIST("Now rotate all the <<twist_obj_texture>> objects the same way.")},
    {"twist_each_please", "twist", TWIST("Please twist each <<twist_obj_texture>> object."), "multi", 2},
    {"twist_relative", "twist", TWIST("Twist every object that is <<twist_obj_texture>>.")},
    {"twist_means", "twist", "Twisting means this: from {before_twist_1} to {after_twist_1}, from {before_twist_2} to {after_twist_2}, from {before_twist_3} to {after_twist_3}. Twist all <<twist_obj_texture>> objects.", "multi", 2},
    {"twist_becomes", "twist", "See how objects are twisted: {before_twist_1} becomes {after_twist_1}, {before_twist_2} becomes {after_twist_2}, {before_twist_3} becomes {after_twist_3}. Now twist the <<twist_obj_texture>> ones."},
    {"twist_turn_like", "twist", TWIST("Turn all <<twist_obj_texture>> objects like in the examples."), "multi", 2},
    {"twist_question", "twist", TWIST("Could you twist the <<twist_obj_texture>> objects?")},
    {"twist_passive", "twist", TWIST("All <<twist_obj_texture>> objects should be twisted."), "multi", 2},
    {"twist_with_texture", "twist", TWIST("Now twist all the objects with the <<twist_obj_texture>> texture.")},
    {"twist_seed3", "twist", TWIST("Twist the <<twist_obj_texture>> objects in the same way, please."), "multi", 3},
    // 14 same texture (L4)
    {"texture_gather", "same_texture", "Gather all objects with the same texture as {base_obj} into it.", "multi", 1, "L4"},
    {"texture_shares", "same_texture", "Put everything that shares {base_obj}'s texture into {base_obj}.", "multi", 2, "L4"},
    {"texture_modal", "same_texture", "All objects with {base_obj}'s colour should go into it.", "multi", 1, "L4"},
    {"texture_collect_pattern", "same_texture", "Collect every object that has the same pattern as the {base_obj} and put them in it.", "multi", 2, "L4"},
    {"texture_whose_matches", "same_texture", "Move all the objects whose texture matches {base_obj} into {base_obj}.", "multi", 1, "L4"},
    {"texture_coloured_like", "same_texture", "Can you put each object coloured like {base_obj} into it?", "multi", 2, "L4"},
    {"texture_of_the_same_colour", "same_texture", "Put all objects of the same colour as {base_obj} inside {base_obj}.", "multi", 1, "L4"},
    {"texture_goes_into", "same_texture", "Everything with the same texture as {base_obj} goes into it.", "multi", 2, "L4"},
    {"texture_target_first", "same_texture", "Put into {base_obj} all objects that have its texture.", "multi", 1, "L4"},
    {"texture_text", "same_texture", "Gather everything that shares the texture of the <<base_obj>> inside it.", "text", 2, "L4"},
    // 15 same profile
    {"profile_shaped_like", "same_shape", "Put all objects shaped like {base_obj} into it."},
    {"profile_goes_into", "same_shape", "Everything with the same shape as {base_obj} goes into {base_obj}.", "multi", 2},
    {"profile_outline", "same_shape", "Gather every object with {base_obj}'s outline inside it."},
    {"profile_share", "same_shape", "Move all objects that share the profile of {base_obj} into it.", "multi", 2},
    {"profile_question_whose", "same_shape", "Could you put each object whose shape matches {base_obj} into {base_obj}?"},
    {"profile_silhouette_passive", "same_shape", "All objects with the same silhouette as {base_obj} should be placed in it.", "multi", 2},
    {"profile_collect_drop", "same_shape", "Collect the objects of {base_obj}'s shape and drop them into it."},
    {"profile_form", "same_shape", "Put every object of the same form as {base_obj} into it.", "multi", 2},
    {"profile_target_first", "same_shape", "Into {base_obj}, put all the objects that have its shape."},
    {"profile_text", "same_shape", "Put all objects shaped like the <<base_obj>> into it.", "text", 2},
    // 12 sweep without exceeding
    {"sweep_dont_go_past", "sweep_without_exceeding", "Sweep <<det>> {swept_obj} into {bounds} but don't go past {constraint}."},
    {"sweep_push_crossing", "sweep_without_exceeding", "Push <<det>> {swept_obj} into {bounds} without crossing {constraint}.", "multi", 3},
    {"sweep_spatula_dont_touch", "sweep_without_exceeding", "Using the spatula, sweep <<det>> {swept_obj} into {bounds} and don't touch {constraint}."},
    {"sweep_brush_beyond", "sweep_without_exceeding", "Brush <<det>> {swept_obj} into the {bounds}, never going beyond {constraint}.", "multi", 3},
    {"sweep_question_clear", "sweep_without_exceeding", "Can you sweep <<det>> {swept_obj} into {bounds} while keeping clear of {constraint}?"},
    {"sweep_do_not_cross", "sweep_without_exceeding", "Sweep <<det>> {swept_obj} into {bounds}; do not cross {constraint}.", "multi", 3},
    {"sweep_shove_short_of", "sweep_without_exceeding", "Shove <<det>> {swept_obj} to {bounds}, staying short of {constraint}."},
    {"sweep_passive", "sweep_without_exceeding", "<<det>> {swept_obj} should be swept into {bounds} without going over {constraint}.", "multi", 3},
    {"sweep_text_past", "sweep_without_exceeding", "Sweep <<det>> <<swept_obj>>s into the <<bounds>> but don't go past the <<constraint>>.", "text"},
    {"sweep_text_push_of", "sweep_without_exceeding", "Push <<det>> of the <<swept_obj>>s into the <<bounds>> without crossing the <<constraint>>.", "text", 3},
    // 07 put, by nouns the instruction defines
    {"nouns_verb_pair", "novel_noun", NOUNS("Grab the <<novel_name_dragged_obj>> and drop it into the <<novel_name_base_obj>>.")},
    {"nouns_modal", "novel_noun", NOUNS("The <<novel_name_dragged_obj>> should go in the <<novel_name_base_obj>>."), "multi", 2},
    {"nouns_question", "novel_noun", NOUNS("Could you place a <<novel_name_dragged_obj>> inside a <<novel_name_base_obj>>?"), "multi", 3},
    {"nouns_desire", "novel_noun", NOUNS("I'd like the <<novel_name_dragged_obj>> put into the <<novel_name_base_obj>>.")},
    {"nouns_please", "novel_noun", NOUNS("Put the <<novel_name_dragged_obj>> in the <<novel_name_base_obj>>, please."), "multi", 2},
    {"nouns_stick", "novel_noun", NOUNS("Stick the <<novel_name_dragged_obj>> into the <<novel_name_base_obj>>."), "multi", 3},
    {"nouns_target_first", "novel_noun", NOUNS("Into the <<novel_name_base_obj>>, put the <<novel_name_dragged_obj>>.")},
    {"nouns_pick_then", "novel_noun", NOUNS("Pick up the <<novel_name_dragged_obj>>, then set it on the <<novel_name_base_obj>>."), "multi", 2},
    {"nouns_needs_to_go", "novel_noun", NOUNS("The <<novel_name_dragged_obj>> needs to go onto the <<novel_name_base_obj>>."), "multi", 3},
    {"nouns_want", "novel_noun", NOUNS("I want you to move the <<novel_name_dragged_obj>> to the <<novel_name_base_obj>>.")},
    // 06 put, by an adjective the examples show
    {"adjective_verb_pair", "novel_adj", COMPARED("Grab the <<adv>><<novel_adj>> {dragged_obj} and drop it into the {base_obj}.")},
    {"adjective_modal", "novel_adj", COMPARED("The <<adv>><<novel_adj>> {dragged_obj} should go in the {base_obj}."), "multi", 4},
    {"adjective_desire", "novel_adj", COMPARED("I'd like the <<adv>><<novel_adj>> {dragged_obj} placed into the {base_obj}.")},
    {"adjective_question", "novel_adj", COMPARED("Could you move the <<adv>><<novel_adj>> {dragged_obj} onto the {base_obj}?"), "multi", 4},
    {"adjective_stick", "novel_adj", COMPARED("Stick the <<adv>><<novel_adj>> {dragged_obj} in the {base_obj}.")},
    {"adjective_pick_then", "novel_adj", COMPARED("Pick up the <<adv>><<novel_adj>> {dragged_obj}, then put it inside the {base_obj}."), "multi", 4},
    {"adjective_target_first", "novel_adj", COMPARED("Into the {base_obj}, put the <<adv>><<novel_adj>> {dragged_obj}.")},
    {"adjective_needs", "novel_adj", COMPARED("The <<adv>><<novel_adj>> {dragged_obj} needs to go into the {base_obj}."), "multi", 4},
    {"adjective_please", "novel_adj", COMPARED("Please place the <<adv>><<novel_adj>> {dragged_obj} in the {base_obj}, thanks.")},
    {"adjective_want", "novel_adj", COMPARED("I want you to put the <<adv>><<novel_adj>> {dragged_obj} into the {base_obj}."), "multi", 4},
    // corrections: the instruction after the correction is carried out
    {"correct_oops", "visual_manipulation", "Put the {base_obj} into the {dragged_obj}. Oops, I meant the other way: put the {dragged_obj} into the {base_obj}."},
    {"correct_actually", "rotate", "Rotate the {dragged_obj} 10 degrees. Actually, rotate it <<angle>> degrees, the {dragged_obj} I mean."},
    {"correct_scratch_that", "visual_manipulation", "Put the {dragged_obj} into the {dragged_obj}. Scratch that: the {dragged_obj} should go into the {base_obj}."},
    {"correct_no_wait", "rotate", "Turn the {dragged_obj} 45 degrees... no wait, give it a <<angle>> degree turn instead of that.", "multi", 2},
    {"correct_on_second_thought", "visual_manipulation", "Move the {dragged_obj} to the {dragged_obj}. On second thought, grab the {dragged_obj} and drop it in the {base_obj}."},
    {"correct_text", "visual_manipulation", "Put the <<base_obj>> in the <<dragged_obj>>. Sorry, I meant: the <<dragged_obj>> goes in the <<base_obj>>.", "text"},
    {"correct_rather", "visual_manipulation", "Put the {base_obj} on the {dragged_obj}, or rather, put the {dragged_obj} on the {base_obj}."},
    {"correct_use_this", "rotate", "Rotate the {dragged_obj} by 5 degrees. That is wrong, use this one: give the {dragged_obj} a <<angle>> degree turn."},
    {"correct_make_that", "pick_in_order_then_restore", "Put {dragged_obj} into {base_obj_2}. Make that: into {base_obj_1}, then {base_obj_2}, then back where it started."},
    {"correct_instead", "rearrange", "Rearrange to nothing. Instead: make the table match {scene}."},
};

class CarriedOut : public testing::TestWithParam<Row> {};
TEST_P(CarriedOut, SucceedsInOneAnswer) {
  EpisodeRecord r = Run(GetParam());
  SCOPED_TRACE(r.instruction);
  EXPECT_TRUE(r.success) << r.failure.value_or("") << "\n" << r.program.value_or("");
  EXPECT_EQ(r.planner, "offline");
  EXPECT_EQ(r.attempts, 1);
}
INSTANTIATE_TEST_SUITE_P(Reader, CarriedOut, testing::ValuesIn(kCarriedOut), RowName);

// ---- refused before any action ----

struct Refusal {
  Row row;
  const char* failure_prefix;
};

const char* const kCannotRead = "planner: cannot read instruction: ";
const char* const kCancels = "planner: the instruction cancels the task";

const Refusal kRefused[] = {
    {{"unicorn", "visual_manipulation", "Put the unicorn into the {base_obj}."}, "planner: cannot read instruction: 'unicorn' names no shape"},
    {{"red_dragon", "visual_manipulation", "Put the red dragon into the <<base_obj>>.", "text"}, "planner: cannot read instruction: 'dragon' names no shape"},
    {{"teapot_target", "visual_manipulation", "Move the <<dragged_obj>> into the teapot.", "text"}, "planner: cannot read instruction: 'teapot' names no shape"},
    {{"sofa_target", "visual_manipulation", "Could you put the {dragged_obj} on the sofa?"}, "planner: cannot read instruction: 'sofa' names no shape"},
    {{"rotate_unicorn", "rotate", "Rotate the unicorn <<angle>> degrees."}, "planner: cannot read instruction: 'unicorn' names no shape"},
    {{"marbles", "sweep_without_exceeding", "Sweep all the marbles into {bounds} without exceeding {constraint}."}, "planner: cannot read instruction: 'marbles' names no shape"},
    {{"box_target", "visual_manipulation", "Drop the <<dragged_obj>> in the red box.", "text"}, "planner: cannot read instruction: 'box' names no shape"},
    {{"no_target", "visual_manipulation", "Put the {dragged_obj} somewhere."}, kCannotRead},
    {{"no_object", "visual_manipulation", "Put it in the {base_obj}."}, kCannotRead},
    {{"no_angle", "rotate", "Rotate the {dragged_obj} a little."}, kCannotRead},
    {{"eat", "visual_manipulation", "Eat the {dragged_obj}."}, kCannotRead},
    {{"paint", "visual_manipulation", "Paint the {dragged_obj} blue."}, kCannotRead},
    {{"throw_away", "visual_manipulation", "Throw the {dragged_obj} away."}, kCannotRead},
    {{"no_scene", "rearrange", "Make the table look nice."}, kCannotRead},
    {{"four_places", "pick_in_order_then_restore", "Put {dragged_obj} into {base_obj_1}, then {base_obj_2}, then {base_obj_1}, then {base_obj_2}."}, kCannotRead},
    {{"pointing_too_few_clicks", "visual_manipulation", "Move this into that one, then into this one.", "pointing"}, kCannotRead},
    {{"cancel_never_mind", "visual_manipulation", "Put the {dragged_obj} into the {base_obj}. Actually, never mind, don't do anything."}, kCancels},
    {{"cancel_scratch_that", "rotate", "Rotate the {dragged_obj} <<angle>> degrees. Scratch that."}, kCancels},
    {{"cancel_forget_it", "visual_manipulation", "Grab the {dragged_obj} and drop it into the {base_obj}... forget it."}, kCancels},
    {{"cancel_stop", "rearrange", "Make the table match {scene}. Stop, stop!"}, kCancels},
    {{"cancel_dont_bother", "same_shape", "Put all objects shaped like {base_obj} into it. Don't bother, actually."}, kCancels},
};

class Refused : public testing::TestWithParam<Refusal> {};
TEST_P(Refused, BeforeAnyAction) {
  EpisodeRecord r = Run(GetParam().row);
  SCOPED_TRACE(r.instruction);
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.program.has_value()) << r.program.value_or("");
  EXPECT_EQ(r.steps, 0);
  EXPECT_EQ(r.failure.value_or("").rfind(GetParam().failure_prefix, 0), 0u)
      << r.failure.value_or("");
}
INSTANTIATE_TEST_SUITE_P(Reader, Refused, testing::ValuesIn(kRefused),
                         [](const testing::TestParamInfo<Refusal>& info) {
                           return std::string(info.param.row.name);
                         });

}  // namespace
}  // namespace i2a::agent
