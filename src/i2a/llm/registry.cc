#include "i2a/llm/offline_writer.h"
#include "i2a/llm/writer.h"

namespace i2a::llm {

std::vector<std::string> WriterNames() { return {"offline"}; }

std::unique_ptr<ProgramWriter> MakeWriter(const WriterOptions& options) {
  if (options.name == "offline") return MakeOfflineWriter();
  throw InputError("unknown program writer '" + options.name + "'; accepted: offline");
}

}  // namespace i2a::llm
