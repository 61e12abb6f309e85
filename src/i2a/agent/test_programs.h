// Programs the agent's (and the web server's) tests answer with: a visual_manipulation program
// as a model writes it, optionally with the second retrieval's name misspelt, one that leaves
// the task unmet with a verify() that looks again, and the fences chat models put around code.
//
//   std::string answer = "Here it is:\n" + agent::Fenced(agent::PutProgram("CLIPRetrival"));
#pragma once

#include <string>

namespace i2a::agent {

// the program putting templates['dragged_obj'] into templates['base_obj'], its second
// CLIPRetrieval called `retrieval` (line 6)
inline std::string PutProgram(const std::string& retrieval = "CLIPRetrieval") {
  return "def main() -> dict:\n"
         "    image = GetObsImage(obs)\n"
         "    masks = SAM(image)\n"
         "    objs, masks = ImageCrop(image, masks)\n"
         "    base = CLIPRetrieval(objs, templates['base_obj'])\n"
         "    dragged = " +
         retrieval +
         "(objs, templates['dragged_obj'], pre_obj1=base)\n"
         "    return RobotExecution(PickPlace(Pixel2Loc(dragged, masks), Pixel2Loc(base, masks), "
         "BOUNDS))\n";
}

// a main() that lifts the dragged object and sets it down where it was (the task stays unmet),
// then `verify`, the program's verify() (its def on line 8)
inline std::string StaysPut(const std::string& verify) {
  return "```python\n"
         "def main():\n"
         "    image = GetObsImage(obs)\n"
         "    objs, masks = ImageCrop(image, SAM(image))\n"
         "    loc = Pixel2Loc(CLIPRetrieval(objs, templates['dragged_obj']), masks)\n"
         "    RobotExecution(PickPlace(loc, loc, BOUNDS))\n"
         "    return {}\n"
         "\n" +
         verify + "```\n";
}

// looks again: is the dragged object inside the base?
inline constexpr char kVerifyInside[] =
    "def verify() -> dict:\n"
    "    image = GetObsImage(obs)\n"
    "    objs, masks = ImageCrop(image, SAM(image))\n"
    "    base = CLIPRetrieval(objs, templates['base_obj'])\n"
    "    dragged = CLIPRetrieval(objs, templates['dragged_obj'], pre_obj1=base)\n"
    "    if IsInside(obj=dragged, base=base, masks=masks):\n"
    "        return {'done': True, 'why': 'it lies in the base'}\n"
    "    return {'done': False, 'why': 'the dragged object is not in the base'}\n";

// `code` in a ```python fence
inline std::string Fenced(const std::string& code) { return "```python\n" + code + "```\n"; }

}  // namespace i2a::agent
