// The instruction reader and the offline writer on their own: what an instruction is read as,
// and the program written for it. (End-to-end episodes are in agent/offline_writer_test.cc.)
#include "i2a/llm/instruction.h"

#include <gtest/gtest.h>

#include <sstream>

#include "i2a/llm/offline_writer.h"
#include "i2a/llm/prompt.h"
#include "i2a/llm/tokens.h"
#include "i2a/llm/wordnet.h"
#include "i2a/llm/writer.h"

namespace i2a::llm {
namespace {

const ObjectRef& Object(const Reading& r, const std::string& role) { return r.objects.at(role); }

// the whole message of the failure to read `text`
std::string MessageOf(const std::string& text, int clicks = 0) {
  try {
    ReadInstruction(text, clicks);
  } catch (const WriteFailure& e) {
    return e.what();
  }
  return "";
}

// its reason, without what the frames made of the instruction (which follows a "; ")
std::string FailureOf(const std::string& text, int clicks = 0) {
  std::string message = MessageOf(text, clicks);
  return message.substr(0, message.find("; "));
}

TEST(ReadInstruction, VimaTemplatesOfTheSixTasks) {
  Reading put = ReadInstruction("Put the {dragged_obj} into the {base_obj}.", 0);
  EXPECT_EQ(put.family, Family::kPut);
  EXPECT_EQ(Object(put, "dragged_obj").kind, ObjectRef::Kind::kPlaceholder);
  EXPECT_EQ(Object(put, "dragged_obj").text, "dragged_obj");
  EXPECT_EQ(Object(put, "base_obj").text, "base_obj");

  Reading scene = ReadInstruction(
      "Put the red and blue polka dot object in {scene} into the green swirl object.", 0);
  EXPECT_EQ(scene.family, Family::kPutFromScene);
  EXPECT_EQ(scene.scene, "scene");
  EXPECT_EQ(scene.dragged_texture, "red and blue polka dot object");
  EXPECT_EQ(scene.base_texture, "green swirl object");

  Reading rotate = ReadInstruction("Rotate the {dragged_obj} 150 degrees.", 0);
  EXPECT_EQ(rotate.family, Family::kRotate);
  EXPECT_EQ(rotate.angle.value, 150);
  EXPECT_FALSE(rotate.angle.radians);

  EXPECT_EQ(ReadInstruction("Rearrange to this {scene}.", 0).family, Family::kRearrange);
  EXPECT_EQ(ReadInstruction("Rearrange objects to this setup {scene} and then restore.", 0).family,
            Family::kRearrangeRestore);

  Reading order = ReadInstruction(
      "Put {dragged_obj} into {base_obj_1} then {base_obj_2}. Finally restore it into its "
      "original container.",
      0);
  EXPECT_EQ(order.family, Family::kPutInOrder);
  EXPECT_EQ(Object(order, "base_obj_1").text, "base_obj_1");
  EXPECT_EQ(Object(order, "base_obj_2").text, "base_obj_2");
  EXPECT_TRUE(order.restore);
}

TEST(ReadInstruction, VimaTemplatesOfFramesAndNeighbours) {
  Reading motion =
      ReadInstruction("Follow this motion for {dragged_obj}: {frame_0} {frame_1} {frame_2}.", 0);
  EXPECT_EQ(motion.family, Family::kFollowMotion);
  EXPECT_EQ(Object(motion, "dragged_obj").text, "dragged_obj");
  EXPECT_EQ(motion.frames, (std::vector<std::string>{"frame_0", "frame_1", "frame_2"}));

  Reading order = ReadInstruction("Stack objects in this order {frame_0} {frame_1} {frame_2}.", 0);
  EXPECT_EQ(order.family, Family::kFollowOrder);
  EXPECT_TRUE(order.objects.empty());
  EXPECT_EQ(order.frames, (std::vector<std::string>{"frame_0", "frame_1", "frame_2"}));

  Reading neighbour = ReadInstruction(
      "First put {dragged_obj} into {base_obj} then put the object that was previously at its "
      "east into the same {base_obj}.",
      0);
  EXPECT_EQ(neighbour.family, Family::kOldNeighbour);
  EXPECT_EQ(neighbour.direction, "east");
  EXPECT_EQ(Object(neighbour, "dragged_obj").text, "dragged_obj");
  EXPECT_EQ(Object(neighbour, "base_obj").text, "base_obj");

  Reading words = ReadInstruction(
      "First put the red heart into the green bowl then put the object that was previously at "
      "its south into the same green bowl.",
      0);
  EXPECT_EQ(words.family, Family::kOldNeighbour);
  EXPECT_EQ(words.direction, "south");
  EXPECT_EQ(Object(words, "dragged_obj").text, "the red heart");
  EXPECT_EQ(Object(words, "base_obj").text, "the green bowl");

  Reading twist = ReadInstruction(
      "\"Twist\" is defined as rotating object a specific angle. For examples: From "
      "{before_twist_1} to {after_twist_1}. From {before_twist_2} to {after_twist_2}. From "
      "{before_twist_3} to {after_twist_3}. Now twist all red and yellow polka dot objects.",
      0);
  EXPECT_EQ(twist.family, Family::kTwist);
  ASSERT_EQ(twist.demos.size(), 3u);
  EXPECT_EQ(twist.demos[1],
            (std::pair<std::string, std::string>{"before_twist_2", "after_twist_2"}));
  EXPECT_EQ(twist.dragged_texture, "red and yellow polka dot objects");

  Reading texture =
      ReadInstruction("Put all objects with the same texture as {base_obj} into it.", 0);
  EXPECT_EQ(texture.family, Family::kSameTexture);
  EXPECT_EQ(Object(texture, "base_obj").text, "base_obj");
  Reading profile =
      ReadInstruction("Put all objects with the same profile as the green pan into it.", 0);
  EXPECT_EQ(profile.family, Family::kSameProfile);
  EXPECT_EQ(Object(profile, "base_obj").text, "the green pan");

  Reading sweep =
      ReadInstruction("Sweep any {swept_obj} into {bounds} without exceeding {constraint}.", 0);
  EXPECT_EQ(sweep.family, Family::kSweep);
  EXPECT_EQ(sweep.count, 1);
  EXPECT_EQ(Object(sweep, "swept_obj").text, "swept_obj");
  EXPECT_EQ(Object(sweep, "bounds").text, "bounds");
  EXPECT_EQ(Object(sweep, "constraint").text, "constraint");
  Reading in_words = ReadInstruction(
      "Sweep all red small blocks into the blue three-sided rectangle without touching the "
      "green line.",
      0);
  EXPECT_EQ(in_words.family, Family::kSweep);
  EXPECT_EQ(in_words.count, 0);
  EXPECT_EQ(Object(in_words, "swept_obj").text, "the red small block");
  EXPECT_EQ(Object(in_words, "bounds").text, "the blue three sided rectangle");
  EXPECT_EQ(Object(in_words, "constraint").text, "the green line");
  EXPECT_EQ(
      ReadInstruction("Push two of the {swept_obj} into {bounds}, not crossing {constraint}.", 0)
          .count,
      2);
  EXPECT_EQ(FailureOf("Sweep the {swept_obj} into {bounds}."),
            "planner: cannot read instruction: it does not say which line the objects must keep "
            "clear of (without ...)");

  // "in that order" after the places of task 17 is no sequence of frames
  EXPECT_EQ(
      ReadInstruction("Put {dragged_obj} into {base_obj_1} then {base_obj_2}, in that order.", 0)
          .family,
      Family::kPutInOrder);
  EXPECT_EQ(FailureOf("Follow this motion for the red heart: first left, then right."),
            "planner: cannot read instruction: following a sequence needs at least two frames as "
            "images ({frame_0} {frame_1})");
}

TEST(ReadInstruction, PureLanguageDescriptionsBecomeTextQueries) {
  Reading r = ReadInstruction("Put the red and blue stripe heart into the green bowl.", 0);
  EXPECT_EQ(Object(r, "dragged_obj").kind, ObjectRef::Kind::kText);
  EXPECT_EQ(Object(r, "dragged_obj").text, "the red and blue stripe heart");
  EXPECT_EQ(Object(r, "base_obj").text, "the green bowl");
  // a letter's name is not an article
  Reading letter = ReadInstruction("Rotate the tiger letter A 30 degrees.", 0);
  EXPECT_EQ(Object(letter, "dragged_obj").text, "the tiger letter a");
  Reading shaped = ReadInstruction("move an L-shaped block onto the pallet", 0);
  EXPECT_EQ(Object(shaped, "dragged_obj").text, "the l shaped block");
}

TEST(ReadInstruction, SynonymsExtraWordsAndCase) {
  for (const char* text :
       {"place {dragged_obj} in {base_obj}", "Move the {dragged_obj} onto the {base_obj}, please.",
        "DROP THE {dragged_obj} INTO THE {base_obj}!!!",
        "Could you kindly set the {dragged_obj} inside the {base_obj}?",
        "Pick up the {dragged_obj} and put it in the {base_obj}.",
        "Transfer {dragged_obj} to {base_obj}"}) {
    SCOPED_TRACE(text);
    Reading r = ReadInstruction(text, 0);
    EXPECT_EQ(r.family, Family::kPut);
    EXPECT_EQ(Object(r, "dragged_obj").text, "dragged_obj");
    EXPECT_EQ(Object(r, "base_obj").text, "base_obj");
  }
  for (const char* text : {"Spin the {dragged_obj} by 60 degrees", "turn {dragged_obj} 60\xc2\xb0",
                           "Twist the {dragged_obj} 60 deg clockwise"}) {
    SCOPED_TRACE(text);
    Reading r = ReadInstruction(text, 0);
    EXPECT_EQ(r.family, Family::kRotate);
    EXPECT_EQ(r.angle.value, 60);
  }
}

TEST(ReadInstruction, AnglesInDegreesRadiansPiAndWords) {
  auto angle = [](const char* text) { return ReadInstruction(text, 0).angle; };
  EXPECT_NEAR(angle("Rotate the {dragged_obj} 0.5 radians").value, 0.5, 1e-12);
  EXPECT_TRUE(angle("Rotate the {dragged_obj} 0.5 radians").radians);
  EXPECT_EQ(angle("Rotate the {dragged_obj} pi/3 radians").written, "math.pi / 3");
  EXPECT_NEAR(angle("Rotate the {dragged_obj} 2 pi / 3").value, 2 * M_PI / 3, 1e-12);
  EXPECT_EQ(angle("Rotate the {dragged_obj} 2pi/3").written, "2 * math.pi / 3");
  EXPECT_EQ(angle("Rotate the {dragged_obj} ninety degrees").value, 90);
  EXPECT_EQ(angle("Rotate the {dragged_obj} one hundred and twenty degrees").value, 120);
  EXPECT_EQ(angle("Rotate the {dragged_obj} a hundred and fifty degrees").value, 150);
  EXPECT_EQ(angle("Rotate the {dragged_obj} forty-five degrees").value, 45);
  EXPECT_EQ(angle("Rotate the {dragged_obj} one hundred seventeen degrees").value, 117);
  EXPECT_EQ(angle("Rotate the {dragged_obj} a quarter turn").value, 90);
  EXPECT_EQ(angle("Rotate the {dragged_obj} 90 degrees anticlockwise").value, -90);
  EXPECT_EQ(angle("Rotate the {dragged_obj} 90 degrees counter-clockwise").written, "-90");
  EXPECT_EQ(angle("Rotate the {dragged_obj} by -30 degrees").value, -30);
  EXPECT_EQ(angle("Rotate the {dragged_obj} by minus 30 degrees").value, -30);
  EXPECT_EQ(angle("Rotate the {dragged_obj} negative forty degrees").value, -40);
  EXPECT_EQ(FailureOf("Rotate the {dragged_obj} 30 cm."),
            "planner: cannot read instruction: '30 cm' is no angle (degrees or radians)");
}

TEST(ReadInstruction, ReadsTranscriptsOfSpokenInstructions) {
  // lower case, no punctuation, numbers as words: what a recogniser writes
  Reading put = ReadInstruction(
      "put the red paisley ring into the yellow and blue stripe square then the purple swirl "
      "square finally restore it into its original container",
      0);
  EXPECT_EQ(put.family, Family::kPutInOrder);
  EXPECT_EQ(put.objects["base_obj_2"].text, "the purple swirl square");
  EXPECT_TRUE(put.restore);
  Reading turn = ReadInstruction("rotate the green letter t thirty degrees", 0);
  EXPECT_EQ(turn.objects["dragged_obj"].text, "the green letter t");
  EXPECT_EQ(turn.angle.value, 30);
}

TEST(ReadInstruction, SmallMisspellingsAreCorrected) {
  Reading r = ReadInstruction("Plcae the red hart inot the gren bowl.", 0);
  EXPECT_EQ(r.family, Family::kPut);
  EXPECT_EQ(Object(r, "dragged_obj").text, "the red heart");
  EXPECT_EQ(Object(r, "base_obj").text, "the green bowl");
  Reading spin = ReadInstruction("Rotaet the {dragged_obj} 90 degres.", 0);
  EXPECT_EQ(spin.family, Family::kRotate);
  EXPECT_EQ(spin.angle.value, 90);
  Reading order = ReadInstruction(
      "Put {dragged_obj} inot {base_obj_1} thne {base_obj_2}. Finaly restroe it into its "
      "orignal contaner.",
      0);
  EXPECT_EQ(order.family, Family::kPutInOrder);
  EXPECT_TRUE(order.restore);
  // a word one letter off a short cancel word is not taken for one
  EXPECT_TRUE(ReadInstruction("Put the {dragged_obj} into the {base_obj} step by step.", 0)
                  .cancelled.empty());
}

TEST(ReadInstruction, CancellationAndCorrection) {
  Reading cancel = ReadInstruction(
      "Put the {dragged_obj} into the {base_obj}. I cancel this "
      "task. Stop!",
      0);
  EXPECT_FALSE(cancel.cancelled.empty());
  EXPECT_FALSE(ReadInstruction("Never mind.", 0).cancelled.empty());
  Reading fixed = ReadInstruction(
      "Put the {base_obj} into the {dragged_obj}. That instruction is wrong, use this one: Put "
      "the {dragged_obj} into the {base_obj}.",
      0);
  EXPECT_TRUE(fixed.cancelled.empty());
  EXPECT_EQ(Object(fixed, "dragged_obj").text, "dragged_obj");
  Reading meant = ReadInstruction(
      "Rotate the {dragged_obj} 45 degrees. Sorry, I meant: rotate "
      "the {dragged_obj} 120 degrees",
      0);
  EXPECT_EQ(meant.angle.value, 120);
}

TEST(ReadInstruction, PointingNamesObjectsByClicksInOrder) {
  Reading r = ReadInstruction("Put this object into that one.", 2);
  EXPECT_TRUE(r.pointing);
  EXPECT_EQ(Object(r, "dragged_obj").kind, ObjectRef::Kind::kClick);
  EXPECT_EQ(Object(r, "dragged_obj").click, 0);
  EXPECT_EQ(Object(r, "base_obj").click, 1);
  Reading order = ReadInstruction(
      "Put this object into this one then that one. Finally restore it into its original "
      "container.",
      3);
  EXPECT_EQ(Object(order, "base_obj_2").click, 2);
  EXPECT_EQ(FailureOf("Put this object into that one.", 1),
            "planner: cannot read instruction: it points at more objects than the user clicked "
            "(1 click)");
  EXPECT_EQ(FailureOf("Rotate this object 60 degrees.", 2),
            "planner: cannot read instruction: it points at 1 objects but the user clicked 2 "
            "points");
  EXPECT_EQ(FailureOf("Put this object into the {base_obj}.", 1),
            "planner: cannot read instruction: the user clicked, but the base_obj is named "
            "otherwise");
}

TEST(ReadInstruction, AMadeUpAdjectiveIsWhatItsComparisonsShow) {
  const std::string shown =
      "{demo_blicker_obj_1} is daxer than {demo_less_blicker_obj_1}. {demo_blicker_obj_2} is "
      "daxer than {demo_less_blicker_obj_2}. ";
  Reading r = ReadInstruction(shown + "Put the less daxer {dragged_obj} into the {base_obj}.", 0);
  EXPECT_EQ(r.family, Family::kNovelAdj);
  ASSERT_EQ(r.demos.size(), 2u);
  EXPECT_EQ(r.demos[1].first, "demo_blicker_obj_2");
  EXPECT_EQ(r.demos[1].second, "demo_less_blicker_obj_2");
  EXPECT_TRUE(r.less);
  EXPECT_EQ(Object(r, "dragged_obj").text, "dragged_obj");
  EXPECT_EQ(Object(r, "base_obj").text, "base_obj");
  // not taken for a misspelling of "dark", and "more" is the word itself
  Reading more = ReadInstruction(
      "{a} looks more daxer than {b}. Place the more daxer {dragged_obj} in the {base_obj}", 0);
  EXPECT_EQ(more.family, Family::kNovelAdj);
  EXPECT_FALSE(more.less);
  // nouns defined first (08) stand for their images in the put
  Reading nouns = ReadInstruction("This is a dax {dragged_obj}. This is a blicket {base_obj}. " +
                                      shown + "Put the daxer dax into the blicket.",
                                  0);
  EXPECT_EQ(nouns.family, Family::kNovelAdj);
  EXPECT_EQ(Object(nouns, "dragged_obj").text, "dragged_obj");
  EXPECT_EQ(Object(nouns, "base_obj").text, "base_obj");
  EXPECT_EQ(FailureOf(shown + "{c} is kobar than {d}. Put the daxer {dragged_obj} into the "
                              "{base_obj}."),
            "planner: cannot read instruction: its examples compare by two words, 'daxer' and "
            "'kobar'");
  EXPECT_EQ(FailureOf(shown + "Rotate the daxer {dragged_obj} 90 degrees."),
            "planner: cannot read instruction: it shows what 'daxer' means but does not ask to "
            "put the daxer object into a base");
  EXPECT_EQ(FailureOf(shown + "Put the daxer red heart into the {base_obj}."),
            "planner: cannot read instruction: the object to compare by 'daxer' must be shown as "
            "an image");
}

TEST(ReadInstruction, DefinitionsAndComparisonsInOtherWordsAreReadByMeaning) {
  Reading r = ReadInstruction(
      "We call {dragged_obj} a dax and {base_obj} a wug. Here's what daxer means: {b1} is less "
      "daxer than {a1}, same for {b2} and {a2}. Grab the daxer dax and drop it in the wug.",
      0);
  EXPECT_EQ(r.family, Family::kNovelAdj);
  EXPECT_EQ(Object(r, "dragged_obj").text, "dragged_obj");
  EXPECT_EQ(Object(r, "base_obj").text, "base_obj");
  ASSERT_EQ(r.demos.size(), 2u);
  EXPECT_EQ(r.demos[0], (std::pair<std::string, std::string>{"a1", "b1"}));
  EXPECT_EQ(r.demos[1], (std::pair<std::string, std::string>{"a2", "b2"}));
  EXPECT_FALSE(r.less);
  // a contrast ("{a} is W and {b} is less so") and a rule said of the pairs listed after it
  Reading contrast = ReadInstruction(
      "{a1} is daxer and {b1} is less so. {a2} is daxer, but {b2} isn't. {b3} is less daxer "
      "whereas {a3} is more so. Put the daxer {dragged_obj} into the {base_obj}.",
      0);
  EXPECT_EQ(contrast.family, Family::kNovelAdj);
  EXPECT_EQ(contrast.demos, (std::vector<std::pair<std::string, std::string>>{
                                {"a1", "b1"}, {"a2", "b2"}, {"a3", "b3"}}));
  Reading rule = ReadInstruction(
      "In each pair the second one is daxer than the first: {b1} and {a1}, {b2} vs {a2}. Put "
      "the daxer {dragged_obj} into the {base_obj}.",
      0);
  EXPECT_EQ(rule.demos,
            (std::vector<std::pair<std::string, std::string>>{{"a1", "b1"}, {"a2", "b2"}}));
  // a known word is no definition: "the bowl" stays a description
  Reading known = ReadInstruction("{base_obj} is a bowl. Put the {dragged_obj} into the bowl.", 0);
  EXPECT_EQ(Object(known, "base_obj").kind, ObjectRef::Kind::kText);
}

TEST(ReadInstruction, ComparisonsItCannotReadAreRefused) {
  const std::string refused =
      "planner: cannot read instruction: it compares objects by 'kobar', a word it does not "
      "know, and no example images show what it means";
  for (const char* text : {
           "{a} is as kobar as {b}. Put the kobar {dragged_obj} into the {base_obj}.",
           "The red heart is a bit more kobar than the blue heart. Put the kobar {dragged_obj} "
           "into the {base_obj}.",
           "{a} and {c} are kobar than {b} and {d}. Put the kobar {dragged_obj} into the "
           "{base_obj}.",
       }) {
    EXPECT_EQ(FailureOf(text), refused) << text;
  }
}

TEST(ReadInstruction, WhatItCannotReadItSaysAndNeverGuesses) {
  EXPECT_EQ(FailureOf("Make me a sandwich."),
            "planner: cannot read instruction: no action it knows (put, rotate, rearrange, ...) "
            "in 'Make me a sandwich.'");
  EXPECT_EQ(FailureOf("Put the {dragged_obj}."),
            "planner: cannot read instruction: it does not say where to put the object (into, "
            "onto, in ...)");
  EXPECT_EQ(FailureOf("Rotate the {dragged_obj}."),
            "planner: cannot read instruction: it does not say by how much to rotate (an angle "
            "in degrees or radians)");
  EXPECT_EQ(FailureOf("Put the thing into the other thing."),
            "planner: cannot read instruction: it does not say which object is the one to move");
  EXPECT_EQ(FailureOf("Rearrange everything nicely."),
            "planner: cannot read instruction: rearranging needs the goal scene as an image "
            "({scene})");
  EXPECT_EQ(FailureOf(""), "planner: cannot read instruction: it is empty");
  EXPECT_EQ(FailureOf("Put the {dragged_obj into the bowl"),
            "planner: cannot read instruction: a '{' without its '}'");
}

TEST(OfflineWriter, WritesTheExampleProgramWithTheInstructionFilledIn) {
  std::unique_ptr<ProgramWriter> w = MakeOfflineWriter();
  Request q;
  q.instruction = "Spin the {dragged_obj} 0.5 radians anticlockwise.";
  Answer a = w->Write(q);
  EXPECT_NE(a.text.find("not a language model"), std::string::npos);
  EXPECT_EQ(a.program.rfind("# written by the offline writer", 0), 0u);
  EXPECT_NE(a.program.find("import math\n"), std::string::npos);
  EXPECT_NE(a.program.find("yaw_angle_degree=-math.degrees(0.5)"), std::string::npos);
  EXPECT_NE(a.program.find("query=templates['dragged_obj']"), std::string::npos);
  EXPECT_NE(a.program.find("\"\"\"Spin the {dragged_obj} 0.5 radians anticlockwise.\"\"\""),
            std::string::npos);
  // quotes in the instruction cannot break out of the docstring or a query
  q.instruction = "Put the \"red\" heart's \"\"\" into the blue bowl \\";
  Answer quoted = w->Write(q);
  EXPECT_NE(quoted.program.find("query='the red heart'"), std::string::npos) << quoted.program;
  EXPECT_NE(quoted.program.find("\\\"\\\"\\\""), std::string::npos);
  // a cancelled task gets no program
  q.instruction = "Put the {dragged_obj} into the {base_obj}. I cancel this task. Stop!";
  Answer cancelled = w->Write(q);
  EXPECT_TRUE(cancelled.program.empty());
  EXPECT_EQ(cancelled.declined.rfind("planner: the instruction cancels the task", 0), 0u);
}

TEST(OfflineWriter, ReadsOnlyTheRequest) {
  // the same request gives the same program, whatever episode it came from: a Request holds
  // the chat and the instruction, never a task's spec (llm/ does not link tasks/)
  std::unique_ptr<ProgramWriter> a = MakeOfflineWriter(), b = MakeOfflineWriter();
  Request q;
  q.instruction = "Put the {dragged_obj} into the {base_obj}.";
  Request other = q;
  other.messages = {{"user", "a different prompt"}};
  EXPECT_EQ(a->Write(q).program, b->Write(other).program);
}

TEST(ReadByMeaning, SubjectFirstPassiveDesireAndVerbPairsAreAPut) {
  for (const char* text : {"The {dragged_obj} should go in the {base_obj}.",
                           "I'd like the {dragged_obj} placed into the {base_obj}.",
                           "Grab the {dragged_obj} and drop it into the {base_obj}.",
                           "Lift the {dragged_obj}, then set it down on the {base_obj}.",
                           "Into the {base_obj}, put the {dragged_obj}."}) {
    SCOPED_TRACE(text);
    Reading r = ReadInstruction(text, 0);
    EXPECT_EQ(r.family, Family::kPut);
    EXPECT_EQ(Object(r, "dragged_obj").text, "dragged_obj");
    EXPECT_EQ(Object(r, "base_obj").text, "base_obj");
  }
}

TEST(ReadByMeaning, WordNetPlacesVerbsTheFramesDoNotList) {
  Reading stick = ReadInstruction("Lodge the red heart in the green bowl.", 0);
  EXPECT_EQ(stick.family, Family::kPut);
  EXPECT_EQ(Object(stick, "dragged_obj").text, "the red heart");
  Reading pivot = ReadInstruction("Pivot the {dragged_obj} by 30 degrees.", 0);
  EXPECT_EQ(pivot.family, Family::kRotate);
  EXPECT_EQ(pivot.angle.value, 30);
}

TEST(ReadByMeaning, WordNetPlacesInAMoveOnlyVerbsOfMotionOrContact) {
  EXPECT_EQ(wordnet::VerbKind("slide"), "verb.motion");
  EXPECT_EQ(wordnet::VerbKind("eat"), "verb.consumption");
  EXPECT_EQ(wordnet::VerbKind("remember"), "verb.cognition");
  EXPECT_EQ(wordnet::VerbKind("glorp"), "");
  EXPECT_EQ(ReadInstruction("Slide the red heart into the green bowl.", 0).family, Family::kPut);
  // "eat" reaches "take" only through taking in, which moves nothing
  EXPECT_NE(MessageOf("Eat the red heart.").find("no action it knows"), std::string::npos);
}

TEST(ReadByMeaning, RefusesWhatNoReadingOfTheRestCarriesOut) {
  EXPECT_EQ(FailureOf("Don't put the red heart into the green bowl."),
            "planner: cannot read instruction: it is told not to put ('dont put') and does "
            "nothing it is told not to do");
  EXPECT_EQ(FailureOf("Put the red heart into the green bowl. Don't!"),
            "planner: cannot read instruction: it is told not to ('dont!') and does nothing it is "
            "told not to do");
  EXPECT_EQ(FailureOf("Put the red heart into the green bowl, then eat it."),
            "planner: cannot read instruction: it cannot eat: no action it has (put, rotate, "
            "rearrange, sweep ...) does that");
  EXPECT_EQ(FailureOf("Put the red heart next to the green bowl."),
            "planner: cannot read instruction: it puts an object into or onto another, not next "
            "to it");
  EXPECT_EQ(FailureOf("Rotate the {dragged_obj} 30 degrees twice."),
            "planner: cannot read instruction: it does each thing it is asked once, not 'twice'");
  EXPECT_EQ(FailureOf("Put the red heart into three bowls."),
            "planner: cannot read instruction: it puts an object into one place at a time, not "
            "'into three bowls'");
  // each says what it read of the rest
  EXPECT_NE(MessageOf("Don't rotate the {dragged_obj} 30 degrees.")
                .find("; read as rotate: object {dragged_obj}, angle 30 degrees"),
            std::string::npos);
  // what keeps those words and still asks for the action: a sweep's line, a reminder, an
  // exclusion, a governing verb, a condition
  EXPECT_EQ(ReadInstruction("Sweep all {swept_obj} into {bounds} and do not cross {constraint}.", 0)
                .family,
            Family::kSweep);
  EXPECT_EQ(ReadInstruction("Don't forget to put the red heart into the green bowl.", 0).family,
            Family::kPut);
  EXPECT_EQ(ReadInstruction("Put the red heart into the green bowl, not the red one.", 0).family,
            Family::kPut);
  EXPECT_EQ(ReadInstruction("Hurry up and put the red heart into the green bowl.", 0).family,
            Family::kPut);
  EXPECT_EQ(ReadInstruction("Put the red heart into the green bowl; don't touch anything else.", 0)
                .family,
            Family::kPut);
  EXPECT_EQ(ReadInstruction("Put the red heart on top of the green bowl when you get a chance.", 0)
                .family,
            Family::kPut);
  Reading back = ReadInstruction("Rotate the {dragged_obj} 30 degrees, then set it back down.", 0);
  EXPECT_EQ(back.family, Family::kRotate);
}

TEST(ReadByMeaning, RefusesThingsItHasNotGotConditionsAndWhatIsDoneMeanwhile) {
  EXPECT_EQ(FailureOf("Rotate the {dragged_obj} 60 degrees and then make me a coffee."),
            "planner: cannot read instruction: 'coffee' is no object it sees or has, and it acts "
            "only on the objects on the table");
  EXPECT_EQ(FailureOf("Put the {dragged_obj} into the {base_obj} and tell me a joke."),
            "planner: cannot read instruction: 'joke' is no object it sees or has, and it acts "
            "only on the objects on the table");
  EXPECT_EQ(FailureOf("Rotate the {dragged_obj} 30 degrees while keeping it perfectly still."),
            "planner: cannot read instruction: it is told to leave the object as it is ('keeping "
            "it perfectly still') and does nothing it is told not to do");
  EXPECT_EQ(FailureOf("Put the red heart into the green bowl unless it is striped."),
            "planner: cannot read instruction: it checks no condition before it acts, and "
            "'unless it is striped' makes what it does depend on one");
  EXPECT_EQ(FailureOf("If {base_obj} is green, put {dragged_obj} into {base_obj}."),
            "planner: cannot read instruction: it checks no condition before it acts, and 'if "
            "{base_obj} is green' makes what it does depend on one");
  EXPECT_EQ(FailureOf("Put the {dragged_obj} into the {base_obj} while singing."),
            "planner: cannot read instruction: it does one thing at a time, and 'while singing' "
            "asks for another at the same time");
  // a wish, a favour, a polite condition, a part of the catalogue's object and what says the
  // action again are read past
  for (const char* text : {"I'd love it if the red heart were placed in the green bowl.",
                           "Do me a favor and put the red heart into the green bowl if you can.",
                           "If it's not too much trouble, put the red heart into the green bowl.",
                           "Put the red heart into the green bowl while you're at it.",
                           "Give me a hand and put the red heart into the green bowl.",
                           "Put the {dragged_obj} into the {base_obj}; hold it steady."}) {
    EXPECT_EQ(ReadInstruction(text, 0).family, Family::kPut) << text;
  }
  Reading sweep = ReadInstruction(
      "Into {bounds}, sweep two {swept_obj}; be careful not to cross {constraint} while doing it.",
      0);
  EXPECT_EQ(sweep.family, Family::kSweep);
  EXPECT_EQ(Object(sweep, "bounds").text, "bounds");
  EXPECT_EQ(Object(sweep, "constraint").text, "constraint");
  EXPECT_EQ(sweep.count, 2);
}

TEST(ReadByMeaning, RefusesChoicesExceptionsQuestionsTimesAndWhatItCannotPlace) {
  const std::pair<const char*, const char*> kRefused[] = {
      {"Either put {x} into {y} or rotate it 30 degrees.",
       "it does what it is told, and 'either put' leaves it a choice to make"},
      {"Put {x} into {y} or {z}.", "it does what it is told, and 'or {z}' leaves it a choice"},
      {"Put all objects with the same texture as {y} into it, except the red ones.",
       "it cannot leave out what 'except' excepts"},
      {"Stack objects in this order {frame_0} {frame_1} {frame_2} but in reverse.",
       "it keeps the order it is shown, not 'reverse'"},
      {"Is {x} in {y}?", "it is asked 'is', which no action answers"},
      {"Tell me when {x} is in {y}.", "it is asked 'tell', which no action answers"},
      {"Put {x} into {y} tomorrow.", "it acts when it is asked, not at a time ('tomorrow')"},
      {"Put {x} into {y} in exactly 5 seconds.", "it cannot keep to a time ('5 seconds')"},
      {"Put {x} into {y} upside down.", "it sets objects down as they lie"},
      {"Put {x} halfway into {y}.", "it puts an object all the way in, not 'halfway into'"},
      {"Put {x} into {y} with your left hand.", "it moves objects with its gripper"},
      {"Put {x} into {y}, then lift {y} over your head.", "'over your head' is no place"},
      {"Put {x} into {y} and {y} into {x}.", "it does one action here, and '{y} into'"},
      {"Put {x} into {y} and count to ten.", "it cannot count"},
      {"Rotate {x} 30 degrees and keep spinning it.", "it does each thing it is asked once"},
      {"Sweep all {s} into {b} without exceeding {c}, and push them past {c}.",
       "it keeps the objects clear of the line, and 'past' asks to take them across it"},
      {"Put all objects with the same texture as {y} into it and then throw it away.",
       "it does one action here, and 'throw' asks for another after it"},
      {"This is a dax cross. This is a blicket bowl. Put a glorp into a blicket.",
       "'glorp' is a word it does not know, and nothing here defines it"},
      {"Give me the red swirl object from {scene}.",
       "it puts objects on the table, not into someone's hands"},
      {"Look at {scene} and sort of tidy things up.", "it does not act on a guess"},
      {"Rearrange to this {scene}, then wash all the objects in the sink.", "'sink' names no"},
      {"Rotate {x} 30 degrees and 60 degrees at the same moment.",
       "it does one thing at a time, not 'at the same moment'"},
      {"Rotate {x} 90 degrees clockwise and counterclockwise.",
       "it turns an object one way, not both clockwise and anticlockwise"},
      {"Rotate {x} 90 degrees, then make it bigger.", "it can move objects, not 'make it bigger'"},
      {"Rearrange to this {scene} and then take a picture of it.",
       "it can move objects, not 'take a picture'"},
      {"Put {x} into {y} and out of {y}.", "it puts an object into or onto another, not out of"},
      {"Put {y} into {x}, then put {x} into {y}.",
       "it moves one object here, and 'put {x}' moves another"},
      {"Sweep one {s} into {b} while touching {c}.", "'touching' asks to take them across it"},
      {"Melt all the objects with the same shape as {y}.", "it cannot melt"},
      {"Put the red object in {scene} behind the wooden object.", "it does not say"},
      {"Stack objects in this order {frame_0} {frame_1} {frame_2}, then carry the stack to the "
       "kitchen.",
       "'kitchen' names no shape"},
      {"Rotate {x} 90 degrees and then make it disappear.", "it can move objects, not"},
      {"Rotate the red bicycle 90 degrees.", "'bicycle' names no shape"},
      {"Put {x} in {a} and in {b} at the very same moment.", "one place at a time"},
      {"Sing me a song about {scene}.", "'song' is no object it sees or has"},
      {"Put the glorpier {x} into the {y}.", "'glorpier' is a word it does not know"},
      {"Put {x} into {y} once you have painted it blue.", "it cannot paint"},
      {"After you melt {x}, put it into {y}.", "it cannot melt"},
      {"Put {x} into {y}. Oh wait, ignore that request.", ""}};
  for (const auto& [text, why] : kRefused) {
    std::string message = MessageOf(text);
    if (std::string(why).empty()) {
      EXPECT_FALSE(ReadInstruction(text, 0).cancelled.empty()) << text;
    } else {
      EXPECT_NE(message.find(why), std::string::npos) << text << "\n" << message;
    }
  }
  // read past: a robot's own part, "or so", thanks, "the same ... as" before a later clause
  for (const char* text :
       {"With your gripper, put {x} into {y}.", "Put {x} into {y} and thanks!",
        "Put all objects with the same profile as {y} into it, please.",
        "Put the red heart in the green bowl when you can.", "Give me a hand and put {x} into {y}.",
        "Sweep all {s} into {b} w/o touching {c}.",
        "Sweep every {s} into {b}; make sure none of them touches {c}.",
        "The goal is {scene}; keep moving objects until the table matches it.",
        "{x} into {y} pls, thx"}) {
    EXPECT_NO_THROW(ReadInstruction(text, 0)) << text;
  }
  EXPECT_EQ(ReadInstruction("Rotate {x} 30 degrees or so.", 0).family, Family::kRotate);
}

TEST(ReadByMeaning, TerseListsReceiversScenesSeenThereAndSweepsSaidOtherwise) {
  Reading listed = ReadInstruction("{x}: {a}, then {b}, then back to its original container", 0);
  EXPECT_EQ(listed.family, Family::kPutInOrder);
  EXPECT_EQ(Object(listed, "base_obj_2").text, "b");
  EXPECT_TRUE(listed.restore);
  Reading numbered = ReadInstruction(
      "Three steps: 1. {x} into {a}. 2. Then into {b}. 3. Back into its original container.", 0);
  EXPECT_EQ(numbered.family, Family::kPutInOrder);
  EXPECT_EQ(ReadInstruction("Could {x} be spinned a hundred and fifty degrees?", 0).angle.value,
            150);
  Reading pointed = ReadInstruction("This object, into that container, please.", 2);
  EXPECT_EQ(pointed.family, Family::kPut);
  EXPECT_EQ(Object(pointed, "base_obj").click, 1);
  for (const char* text : {"any {s} into {b}, no contact with {c}",
                           "I need all {s} swept into {b} and none of it over {c}"}) {
    EXPECT_EQ(Object(ReadInstruction(text, 0), "constraint").text, "c") << text;
  }
  EXPECT_EQ(ReadInstruction("rotate {x} thirty degres", 0).angle.value, 30);
  EXPECT_NEAR(ReadInstruction("rotate {x} by two thirds of pi radians", 0).angle.value,
              2 * M_PI / 3, 1e-9);
  EXPECT_EQ(ReadInstruction("in this picture {scene} there's a red object, put it into the green "
                            "object",
                            0)
                .family,
            Family::kPutFromScene);
  EXPECT_EQ(ReadInstruction("I'm tidying up before my guests arrive, so the {x} has to go into "
                            "the {y}.",
                            0)
                .family,
            Family::kPut);
  Reading compared = ReadInstruction(
      "Compare: {a1} vs {b1}, the first is daxer. Same for {a2} vs {b2}. The first of each pair "
      "is daxer than the second: {a3} and {b3}. Put the daxer {x} into {y}.",
      0);
  EXPECT_EQ(compared.demos.size(), 3u);
  EXPECT_EQ(ReadInstruction("dax = {y}, zup = {x}. daxer: {a1} more than {b1}, {a2} more than "
                            "{b2}. less daxer zup -> dax",
                            0)
                .demos.size(),
            2u);
  EXPECT_EQ(ReadInstruction("dax means {x} and zup means {y} and {a} is modier than {b} so put "
                            "the less modier dax into the zup",
                            0)
                .family,
            Family::kNovelAdj);
  EXPECT_TRUE(ReadInstruction("{a} is modier than {b}. Into the {y} put the {x} which is not so "
                              "modier.",
                              0)
                  .less);
  EXPECT_EQ(ReadInstruction("Move {x} into {y} and then also move its former northern neighbour "
                            "into the same {y}.",
                            0)
                .direction,
            "north");
  EXPECT_EQ(Object(ReadInstruction("The {s}, all of them, should be swept into {b} without ever "
                                   "touching {c}.",
                                   0),
                   "swept_obj")
                .text,
            "s");
  // a misspelling it cannot settle is read past, not refused as a made-up name
  EXPECT_EQ(
      ReadInstruction("Move the {x} along this pth: {frame_0} {frame_1} {frame_2}.", 0).family,
      Family::kFollowMotion);
  Reading restored = ReadInstruction(
      "The {x} should go into {a} and then into {b} before it is returned to its original "
      "container.",
      0);
  EXPECT_EQ(Object(restored, "base_obj_2").text, "b");
  EXPECT_TRUE(restored.restore);
  EXPECT_EQ(ReadInstruction("Before you finish, return every object to its starting spot, but "
                            "first make the table look like {scene}.",
                            0)
                .family,
            Family::kRearrangeRestore);
  Reading pronoun = ReadInstruction(
      "in {scene} there is one cyan thing, please pick it and put inside the red object", 0);
  EXPECT_EQ(pronoun.family, Family::kPutFromScene);
  EXPECT_EQ(pronoun.dragged_texture, "cyan object");
  EXPECT_EQ(
      ReadInstruction("{x} into {y}; then whatever was north of it, into {y} as well", 0).family,
      Family::kOldNeighbour);
  Reading receives = ReadInstruction("The {y} should get the {x}.", 0);
  EXPECT_EQ(Object(receives, "base_obj").text, "y");
  EXPECT_EQ(Object(receives, "dragged_obj").text, "x");
  Reading seen =
      ReadInstruction("Look at {scene}. Move the red object shown there into the green object.", 0);
  EXPECT_EQ(seen.family, Family::kPutFromScene);
  EXPECT_EQ(seen.dragged_texture, "red object");
  EXPECT_EQ(ReadInstruction("Rotate {x} by a third of a turn.", 0).angle.value, 120);
  EXPECT_NEAR(ReadInstruction("Rotate {x} by 2\u03c0/3 radians.", 0).angle.value, 2 * M_PI / 3,
              1e-9);
  for (const char* text :
       {"every {s} -> {b}, don't exceed {c}",
        "The {c} must not be exceeded while you sweep one {s} into {b}.",
        "Get one {s} into {b} by sweeping it, without touching {c}.",
        "Sweep three of the {s} into {b}, and keep clear of {c} so you never touch it.",
        "sweep any {s} into {b}, {c} is the limit", "push any {s} into {b} but stop before {c}"}) {
    Reading sweep = ReadInstruction(text, 0);
    EXPECT_EQ(sweep.family, Family::kSweep) << text;
    EXPECT_EQ(Object(sweep, "constraint").text, "c") << text;
  }
}

TEST(ReadByMeaning, APrepositionThatEndsTheInstructionNamesNoPlace) {
  // the clause's last word is its preposition: there is no word after it to read
  for (const char* text : {". , hexagon do in", "put the heart in", "rotate it to"}) {
    EXPECT_THROW(ReadInstruction(text, 0), WriteFailure) << text;
  }
}

TEST(ReadByMeaning, APlaceSaidFirstOrAsWhatTheClauseIsAbout) {
  for (const char* text : {"Into the {base_obj} goes the {dragged_obj}.",
                           "The {base_obj} is where the {dragged_obj} should end up."}) {
    Reading r = ReadInstruction(text, 0);
    EXPECT_EQ(r.family, Family::kPut) << text;
    EXPECT_EQ(Object(r, "dragged_obj").text, "dragged_obj") << text;
    EXPECT_EQ(Object(r, "base_obj").text, "base_obj") << text;
  }
  Reading scene = ReadInstruction("Into the green object, put the red swirl object in {scene}.", 0);
  EXPECT_EQ(scene.family, Family::kPutFromScene);
  EXPECT_EQ(scene.dragged_texture, "red swirl object");
  EXPECT_EQ(scene.base_texture, "green object");
}

TEST(Tokenize, APossessiveIsItsNoun) {
  Tokens t = Tokenize("the red frame's texture, it's");
  ASSERT_EQ(t.size(), 6u);
  EXPECT_TRUE(t[2].Is("frame"));
  EXPECT_TRUE(t[3].Is("texture"));
  EXPECT_TRUE(t[5].Is("its"));
}

TEST(ReadByMeaning, AnglesAsNounPhrasesScenesAndSplitReferences) {
  Reading turn = ReadInstruction("Give the {dragged_obj} a 120 degree turn.", 0);
  EXPECT_EQ(turn.family, Family::kRotate);
  EXPECT_EQ(turn.angle.value, 120);
  Reading scene =
      ReadInstruction("In {scene} there is a red swirl object; put it into the green one.", 0);
  EXPECT_EQ(scene.family, Family::kPutFromScene);
  EXPECT_EQ(scene.dragged_texture, "red swirl object");
  EXPECT_EQ(scene.base_texture, "green object");
  EXPECT_EQ(ReadInstruction("Make the table match {scene}.", 0).family, Family::kRearrange);
  EXPECT_EQ(ReadInstruction("Move the objects to match {scene}, then put everything back where "
                            "it was.",
                            0)
                .family,
            Family::kRearrangeRestore);
  EXPECT_EQ(ReadInstruction("Put all objects shaped like {base_obj} into it.", 0).family,
            Family::kSameProfile);
  EXPECT_EQ(ReadInstruction("Put everything that shares {base_obj}'s texture into it.", 0).family,
            Family::kSameTexture);
  Reading stack = ReadInstruction("Stack the objects like this: {frame_0} {frame_1} {frame_2}.", 0);
  EXPECT_EQ(stack.family, Family::kFollowOrder);
  Reading sweep =
      ReadInstruction("Sweep all {swept_obj} into {bounds} but don't go past {constraint}.", 0);
  EXPECT_EQ(sweep.family, Family::kSweep);
  EXPECT_EQ(Object(sweep, "constraint").text, "constraint");
}

TEST(ReadByMeaning, SaysWhatItCouldNotPlaceAndWhatItWouldNeed) {
  EXPECT_EQ(MessageOf("Put the unicorn into the green bowl."),
            "planner: cannot read instruction: 'unicorn' names no shape, texture or colour of "
            "the catalogue; which object is the unicorn?");
  std::string message = MessageOf("Put it in the green bowl somehow.");
  EXPECT_NE(message.find("read as put: target the green bowl"), std::string::npos) << message;
  EXPECT_NE(message.find("words it could not place: 'somehow'"), std::string::npos) << message;
  EXPECT_NE(message.find("which object goes into the green bowl?"), std::string::npos) << message;
  // a real word is not a misspelt cancellation
  EXPECT_EQ(ReadInstruction("How about turning the {dragged_obj} 90 degrees?", 0).family,
            Family::kRotate);
}

TEST(ReadByMeaning, DescribesItsReadingByFrameAndSlots) {
  Reading r = ReadInstruction("The {dragged_obj} should go in the {base_obj}.", 0);
  EXPECT_EQ(DescribeReading(r),
            "put: object {dragged_obj}, target {base_obj}, rephrased put the {dragged_obj} into "
            "the {base_obj}.");
}

TEST(PromptExamples, RetrievedAreTheReadFamilysAndOneGeneral) {
  PromptInput in{.instruction = "Put the {dragged_obj} into the {base_obj}.",
                 .images = {"dragged_obj", "base_obj"}};
  std::vector<Example> chosen = ChosenExamples(in);
  ASSERT_EQ(chosen.size(), 2u);
  EXPECT_EQ(chosen[0].family, Family::kPut);
  EXPECT_NE(chosen[1].family, Family::kPut);
  EXPECT_LT(BuildPrompt(in).size(), 8192u);
  in.examples = "all";
  EXPECT_EQ(ChosenExamples(in).size(), PromptExamples("multi").size());
  EXPECT_GT(BuildPrompt(in).size(), 20000u);
  // unread: the nearest by words, and a general one
  in.examples = "retrieved";
  in.instruction = "Shuffle the {dragged_obj} about near the {base_obj} somehow.";
  EXPECT_EQ(ChosenExamples(in).size(), 4u);
}

// checking a prompt's options refuses what building the prompt refuses, with the same words
TEST(PromptOptions, AreRefusedAsBuildingThePromptRefusesThem) {
  std::vector<PromptInput> bad = {{.modality = "speech"}, {.style = "short"}, {.examples = "some"}};
  for (const PromptInput& in : bad) {
    std::string checked, built;
    try {
      CheckPromptOptions(in);
    } catch (const InputError& e) {
      checked = e.what();
    }
    try {
      BuildPrompt(in);
    } catch (const InputError& e) {
      built = e.what();
    }
    EXPECT_FALSE(checked.empty());
    EXPECT_EQ(checked, built);
  }
  EXPECT_NO_THROW(CheckPromptOptions({.modality = "pointing", .style = "api", .examples = "all"}));
}

// one-step tasks (01, 02, 03, 07, 17) in every modality they have: under 8 KB, with the
// docstring of every function their examples call and the others by signature
TEST(PromptExamples, OneStepPromptsFitASmallModelAndDocumentWhatTheirExamplesCall) {
  std::vector<PromptInput> inputs = {
      {.instruction = "Put the {dragged_obj} into the {base_obj}.",
       .images = {"dragged_obj", "base_obj"}},
      {.instruction = "Put the red swirl object in {scene} into the purple object.",
       .images = {"scene"}},
      {.instruction = "Rotate the {dragged_obj} 120 degrees.", .images = {"dragged_obj"}},
      {.instruction = "This is a dax {dragged_obj_1}. This is a blicket {base_obj_1}. Put a "
                      "dax into a blicket.",
       .images = {"dragged_obj_1", "base_obj_1"}},
      {.instruction = "Put {dragged_obj} into {base_obj_1} then {base_obj_2}. Finally restore it "
                      "into its original container.",
       .images = {"dragged_obj", "base_obj_1", "base_obj_2"}},
      {.instruction = "Put the red heart into the green bowl.", .modality = "text"},
      {.instruction = "Rotate this object 45 degrees.", .modality = "pointing", .clicks = 1},
      {.instruction = "Put this into that.", .modality = "pointing", .clicks = 2},
      {.instruction = "Put the red paisley heart into the purple swirl container then the blue "
                      "and purple polka dot container. Finally restore it into its original "
                      "container.",
       .modality = "text"},
      {.instruction = "Put this object into this one then that one. Finally restore it into its "
                      "original container.",
       .modality = "pointing",
       .clicks = 3},
  };
  for (const PromptInput& in : inputs) {
    std::string prompt = BuildPrompt(in);
    EXPECT_LT(prompt.size(), 8192u) << in.instruction;
    EXPECT_NE(prompt.find("Also available (signatures only):\nget_objs_match("), std::string::npos)
        << in.instruction;
    size_t examples = prompt.find("Examples of complete programs:");
    ASSERT_NE(examples, std::string::npos);
    std::istringstream api(prompt.substr(0, examples));
    std::string line, next;
    int documented = 0;
    for (std::getline(api, line); std::getline(api, next); line = next) {
      size_t paren = line.find('(');
      bool signature = paren != std::string::npos && line[0] != ' ' && line.back() == ')';
      if (!signature) continue;
      std::string called = line.substr(0, paren + 1);
      if (prompt.find(called, examples) == std::string::npos) continue;
      EXPECT_EQ(next.substr(0, 4), "    ") << called << " is called but not documented";
      ++documented;
    }
    EXPECT_GE(documented, 5) << in.instruction;
  }
}

}  // namespace
}  // namespace i2a::llm
