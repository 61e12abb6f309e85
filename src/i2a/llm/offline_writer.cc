#include "i2a/llm/offline_writer.h"

#include "i2a/llm/examples.h"

namespace i2a::llm {
namespace {

const char* const kBanner =
    "# written by the offline writer: deterministic rules, not a language model\n";
const char* const kReadAs = "# read as: ";

// a Python string literal
std::string Quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\\' || c == '\'') out += '\\';
    out += c;
  }
  return out + "'";
}

// the reading as a comment line, for whoever reads the program (the trace page shows it)
std::string ReadAsLine(const Reading& reading) {
  std::string line = DescribeReading(reading);
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return std::string(kReadAs) + line + "\n";
}

// the query expression (or click index) naming an object
std::string Expression(const ObjectRef& ref) {
  switch (ref.kind) {
    case ObjectRef::Kind::kPlaceholder:
      return "templates[" + Quoted(ref.text) + "]";
    case ObjectRef::Kind::kText:
      return Quoted(ref.text);
    case ObjectRef::Kind::kClick:
      return std::to_string(ref.click);
  }
  return "";
}

// yaw_angle_degree's value; radians are turned into degrees in the program, as written
void AngleSlots(const Angle& angle, Slots& slots) {
  if (!angle.radians) {
    slots["imports"] = "";
    slots["angle"] = angle.written;
    return;
  }
  slots["imports"] = "import math\n";
  bool negative = angle.written[0] == '-';
  std::string magnitude = negative ? angle.written.substr(1) : angle.written;
  slots["angle"] = (negative ? "-" : "") + std::string("math.degrees(") + magnitude + ")";
}

class OfflineWriter : public ProgramWriter {
 public:
  std::string name() const override { return "offline"; }

  Answer Write(const Request& request) override {
    Reading reading = ReadInstruction(request.instruction, request.clicks);
    Answer a;
    if (!reading.cancelled.empty()) {
      a.declined = "planner: the instruction cancels the task ('" + reading.cancelled + "')";
      a.text = "No program: " + a.declined.substr(9) + ".";
      return a;
    }
    a.program = OfflineProgram(reading, request.instruction);
    a.text =
        "The offline writer (deterministic rules, not a language model) read this as task "
        "family " +
        std::string(FamilyTask(reading.family)) + ".\n```python\n" + a.program + "```\n";
    return a;
  }
};

}  // namespace

std::string OfflineProgram(const Reading& reading, const std::string& instruction) {
  Slots slots = {{"function", "main"}, {"instruction", instruction}};
  for (const auto& [role, ref] : reading.objects) slots[role] = Expression(ref);
  if (!reading.scene.empty()) slots["scene"] = "templates[" + Quoted(reading.scene) + "]";
  slots["dragged_texture"] = Quoted(reading.dragged_texture);
  slots["base_texture"] = Quoted(reading.base_texture);
  AngleSlots(reading.angle, slots);
  slots["restore"] = RestoreSlot(reading.restore);
  slots["last_base"] = LastBaseSlot(reading.restore);
  slots["frames"] = FramesSlot(reading.frames);
  slots["direction"] = Quoted(reading.direction);
  slots["demos"] = DemosSlot(reading.demos);
  slots["attribute"] = AttributeSlot(reading.family);
  slots["count"] = CountSlot(reading.count);
  slots["less"] = reading.less ? "True" : "False";
  Naming naming = reading.pointing ? Naming::kPointing : Naming::kQuery;
  if (!HasProgram(reading.family, naming)) {
    throw WriteFailure(std::string("planner: cannot read instruction: ") +
                       FamilyTask(reading.family) + " does not work by pointing");
  }
  return kBanner + ReadAsLine(reading) + FillProgram(reading.family, naming, slots);
}

std::unique_ptr<ProgramWriter> MakeOfflineWriter() { return std::make_unique<OfflineWriter>(); }

}  // namespace i2a::llm
