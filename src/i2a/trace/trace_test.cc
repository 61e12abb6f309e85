// The trace writer: the files a page needs are written and named by it, text from programs and
// instructions comes out escaped, the animation is a real multi-frame GIF, and a traced
// episode runs exactly as an untraced one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "i2a/agent/episode_runner.h"
#include "i2a/core/error.h"
#include "i2a/trace/gif.h"
#include "i2a/trace/page.h"
#include "i2a/trace/recorder.h"

namespace i2a::trace {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string FreshDir(const std::string& name) {
  std::string d = ::testing::TempDir() + "/trace_" + name;
  fs::remove_all(d);
  return d;
}

// the src of every <img> of a page
std::set<std::string> ImageSources(const std::string& html) {
  std::set<std::string> out;
  std::regex src("<img [^>]*src=\"([^\"]+)\"");
  for (std::sregex_iterator i(html.begin(), html.end(), src), end; i != end; ++i) {
    out.insert((*i)[1]);
  }
  return out;
}

// every image the page references exists beside it, and every image written is referenced
void ExpectImagesMatchFiles(const std::string& dir) {
  std::string html = Slurp(dir + "/index.html");
  std::set<std::string> referenced = ImageSources(html);
  ASSERT_FALSE(referenced.empty());
  for (const std::string& src : referenced) {
    EXPECT_TRUE(fs::is_regular_file(dir + "/" + src)) << src << " is referenced but missing";
  }
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::string name = entry.path().filename();
    if (name == "index.html") continue;
    EXPECT_TRUE(referenced.count(name)) << name << " is written but not shown";
  }
}

Image Solid(int rows, int cols, uint8_t v) {
  return Image(rows, cols, CV_8UC3, cv::Scalar(v, v, v));
}

// the browser test's wrong program: the dragged object goes onto another object than the
// base, so the task's check fails; it saves a failure image and prints text with markup in it
agent::EpisodeOptions WrongEpisode() {
  return {.task = "visual_manipulation",
          .level = "L1",
          .seed = 3,
          .program_file = std::string(I2A_SOURCE_DIR) + "/tests/browser/wrong_container.py"};
}

TEST(EscapeHtml, EscapesMarkupAndQuotes) {
  EXPECT_EQ(EscapeHtml("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(EscapeHtml("plain text"), "plain text");
}

TEST(Gif, WritesEveryFrameAndRefusesMixedSizes) {
  std::string dir = FreshDir("gif");
  fs::create_directories(dir);
  std::vector<Image> frames = {Solid(16, 32, 0), Solid(16, 32, 128), Solid(16, 32, 255)};
  cv::circle(frames[1], {8, 8}, 5, cv::Scalar(255, 0, 0), -1);
  WriteGif(dir + "/a.gif", frames, 5, 50);
  EXPECT_EQ(CountGifFrames(dir + "/a.gif"), 3);
  frames.push_back(Solid(8, 8, 0));
  EXPECT_THROW(WriteGif(dir + "/b.gif", frames, 5, 50), Error);
  EXPECT_THROW(WriteGif(dir + "/c.gif", {}, 5, 50), Error);
  EXPECT_THROW(CountGifFrames(dir + "/missing.gif"), InputError);
}

TEST(Page, EscapesInstructionAndProgramText) {
  Trace t;
  t.start = agent::EpisodeStart{};
  t.start->top = Solid(128, 256, 60);
  t.start->front = Solid(128, 256, 90);
  t.start->prompt.push_back({"dragged_obj", {Solid(64, 64, 200), {}, {}}, false});
  t.record.task = "visual_manipulation";
  t.record.level = "L1";
  t.record.planner = "program";
  t.record.modality = "multi";
  t.record.instruction = "Put the {dragged_obj} into the <b>{base_obj}</b> & stop.";
  t.record.failure = "script: line 2: NameError: name '<img src=x>' is not defined";
  std::string program = "def main():\n    s = \"<script>alert('pwned')</script>\"\n";
  t.record.tries.push_back({program, t.record.failure, 0, 0, 1.0});
  std::string dir = FreshDir("escape");
  WriteTrace(dir, t);
  std::string html = Slurp(dir + "/index.html");
  EXPECT_EQ(html.find("<script"), std::string::npos) << "no script, not even the program's";
  EXPECT_NE(html.find("&lt;script&gt;alert(&#39;pwned&#39;)&lt;/script&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<b>"), std::string::npos);
  EXPECT_NE(html.find("into the &lt;b&gt;{base_obj}&lt;/b&gt; &amp; stop."), std::string::npos)
      << "a placeholder without an image stays as text";
  EXPECT_NE(html.find("&#39;&lt;img src=x&gt;&#39;"), std::string::npos);
  EXPECT_NE(html.find("src=\"prompt_dragged_obj.png\""), std::string::npos)
      << "the prompt image is inline in the instruction";
  ExpectImagesMatchFiles(dir);
}

TEST(Recorder, ShowsEveryCheckVerifyAndTheReplan) {
  // a program whose verify() looks again and finds the task unmet
  std::string program =
      "def main():\n"
      "    image = GetObsImage(obs)\n"
      "    objs, masks = ImageCrop(image, SAM(image))\n"
      "    loc = Pixel2Loc(CLIPRetrieval(objs, templates['dragged_obj']), masks)\n"
      "    RobotExecution(PickPlace(loc, loc, BOUNDS))\n"
      "def verify():\n"
      "    image = GetObsImage(obs)\n"
      "    objs, masks = ImageCrop(image, SAM(image))\n"
      "    base = CLIPRetrieval(objs, templates['base_obj'])\n"
      "    dragged = CLIPRetrieval(objs, templates['dragged_obj'], pre_obj1=base)\n"
      "    return {'done': IsInside(dragged, base, masks), 'why': 'not in the <base>'}\n";
  std::string dir = FreshDir("verify");
  auto recorder = std::make_shared<Recorder>(dir, Keep::kAlways);
  agent::EpisodeRecord r = agent::RunEpisode(
      {.task = "visual_manipulation", .seed = 2, .program = program, .observer = recorder});
  ASSERT_EQ(r.verifications.size(), 1u);
  ASSERT_EQ(recorder->trace().attempts.size(), 1u);
  const AttemptTrace& a = recorder->trace().attempts[0];
  ASSERT_EQ(a.checks.size(), 1u);
  EXPECT_EQ(a.checks[0].second.function, "IsInside");
  EXPECT_EQ(a.checks[0].second.masks.size(), 2u);
  ASSERT_TRUE(a.verify.has_value());
  std::string html = Slurp(dir + "/index.html");
  // the check's call is numbered after main's calls, on verify()'s line
  EXPECT_NE(html.find("Check (call #" + std::to_string(a.checks[0].first) + ", line 11: IsInside)"),
            std::string::npos);
  EXPECT_NE(html.find("not inside</b>"), std::string::npos);
  EXPECT_NE(html.find("verify() on the scene main() left: <span class=\"raised\">not done</span>: "
                      "not in the &lt;base&gt;"),
            std::string::npos);
  EXPECT_NE(html.find("What the robot saw then:"), std::string::npos);
  ExpectImagesMatchFiles(dir);

  // the follow-up the writer got after an attempt is shown as its replan
  std::string replan_dir = FreshDir("replan");
  Recorder replanned(replan_dir, Keep::kAlways);
  replanned.ProgramStarted(1);
  replanned.Verified({r.verifications[0], {}});
  replanned.Replanned(1, "Your program ran, and its verify() says ...");
  agent::EpisodeRecord two = r;
  two.tries.push_back(two.tries[0]);
  replanned.Finished(two);
  html = Slurp(replan_dir + "/index.html");
  EXPECT_NE(html.find("Replanned: the writer was sent</p><pre class=\"replan\">Your program ran"),
            std::string::npos);
}

TEST(Recorder, TracesAFailedEpisodeWithoutChangingIt) {
  std::string dir = FreshDir("episode");
  agent::EpisodeOptions o = WrongEpisode();
  agent::EpisodeRecord plain = agent::RunEpisode(o);
  auto recorder = std::make_shared<Recorder>(dir, Keep::kFailures);
  o.observer = recorder;
  agent::EpisodeRecord traced = agent::RunEpisode(o);

  // the same episode: the trace only watches
  ASSERT_FALSE(plain.success);
  EXPECT_EQ(traced.success, plain.success);
  EXPECT_EQ(traced.failure, plain.failure);
  EXPECT_EQ(traced.actions, plain.actions);
  EXPECT_EQ(traced.steps, plain.steps);
  ASSERT_EQ(recorder->written(), std::vector<std::string>{dir});

  const Trace& t = recorder->trace();
  ASSERT_EQ(t.attempts.size(), 1u);
  EXPECT_EQ(t.attempts[0].segmentations.size(), 1u);
  ASSERT_EQ(t.attempts[0].retrievals.size(), 2u);
  EXPECT_EQ(t.attempts[0].retrievals[0].first, 3) << "CLIPRetrieval is the 4th API call";
  ASSERT_EQ(t.actions.size(), 1u);
  EXPECT_GT(t.frames.size(), 5u);

  std::string html = Slurp(dir + "/index.html");
  EXPECT_NE(html.find("failure: " + EscapeHtml(*plain.failure)), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("placed on object 1 &lt;not the base&gt; &amp; saved"), std::string::npos)
      << "what the program printed is shown, escaped";
  EXPECT_NE(html.find("chose crop"), std::string::npos);
  EXPECT_GT(CountGifFrames(dir + "/episode.gif"), 5);
  for (const char* file :
       {"start_top.png", "action1_plan.png", "action1_top.png", "action1_front.png",
        "a1_c1_masks.png", "failure1_top.png", "prompt_dragged_obj.png", "prompt_base_obj.png"}) {
    EXPECT_TRUE(fs::is_regular_file(dir + "/" + file)) << file;
  }
  ExpectImagesMatchFiles(dir);
}

TEST(Recorder, KeepsOnlyFailuresWhenAskedAndSaysWhereFailureImagesGo) {
  std::string dir = FreshDir("success");
  std::string program = ::testing::TempDir() + "/trace_right.py";
  std::ofstream(program) << "def main():\n"
                            "    image_obs = GetObsImage(obs)\n"
                            "    masks = SAM(image=image_obs)\n"
                            "    objs, masks = ImageCrop(image=image_obs, masks=masks)\n"
                            "    base = CLIPRetrieval(objs, templates['base_obj'])\n"
                            "    dragged = CLIPRetrieval(objs, templates['dragged_obj'], base)\n"
                            "    print(SaveFailureImage())\n"
                            "    RobotExecution(PickPlace(Pixel2Loc(dragged, masks), "
                            "Pixel2Loc(base, masks), BOUNDS))\n";
  agent::EpisodeOptions o{
      .task = "visual_manipulation", .level = "L1", .seed = 3, .program_file = program};
  auto recorder = std::make_shared<Recorder>(dir, Keep::kFailures);
  o.observer = recorder;
  agent::EpisodeRecord r = agent::RunEpisode(o);
  ASSERT_TRUE(r.success) << r.failure.value_or("");
  EXPECT_TRUE(recorder->written().empty());
  EXPECT_FALSE(fs::exists(dir));
  ASSERT_TRUE(recorder->trace().attempts[0].run);
  EXPECT_EQ(recorder->trace().attempts[0].run->output, "saved in the trace as failure image 1\n");
}

}  // namespace
}  // namespace i2a::trace
