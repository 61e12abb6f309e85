// models.h's functions, run by the libtorch module, which is opened on first use.
#include <dlfcn.h>

#include <map>
#include <mutex>

#include "i2a/core/error.h"
#include "i2a/perception/torch/module.h"

namespace i2a::perception::torchscript {
namespace {

const ModuleTable& Module() { return LoadModule(ModulePath()); }

}  // namespace

const std::string& ModulePath() {
  static const std::string path = I2A_TORCH_MODULE;
  return path;
}

const ModuleTable& LoadModule(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, const ModuleTable*> opened;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = opened.find(path); it != opened.end()) return *it->second;
  // never closed: the models it makes keep their code there
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    throw InputError("the sam and clip backends need the libtorch module '" + path +
                     "', which cannot be loaded (" + dlerror() +
                     "); build it with `cmake --build build --target i2a_torch_models`");
  }
  auto entry =
      reinterpret_cast<decltype(&i2a_torch_models_v1)>(dlsym(handle, I2A_TORCH_MODULE_ENTRY));
  if (entry == nullptr) {
    throw InputError("'" + path + "' is not the libtorch module of this build (it has no " +
                     I2A_TORCH_MODULE_ENTRY + ")");
  }
  const ModuleTable* table = entry();
  opened.emplace(path, table);
  return *table;
}

void CheckDevice(const std::string& device) { Module().check_device(device); }

bool CudaAvailable() { return Module().cuda_available(); }

std::shared_ptr<const ClipModel> ClipModel::Load(const std::string& path,
                                                 const std::string& device) {
  return Module().load_clip(path, device);
}

std::shared_ptr<const SamModel> SamModel::Load(const std::string& encoder,
                                               const std::string& decoder,
                                               const std::string& device) {
  return Module().load_sam(encoder, decoder, device);
}

}  // namespace i2a::perception::torchscript
