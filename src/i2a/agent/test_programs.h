// Programs the agent's tests answer with: a visual_manipulation program as a model writes it,
// optionally with the second retrieval's name misspelt, and the fences chat models put around
// code.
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

// `code` in a ```python fence
inline std::string Fenced(const std::string& code) { return "```python\n" + code + "```\n"; }

}  // namespace i2a::agent
