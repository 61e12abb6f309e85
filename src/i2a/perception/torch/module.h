// The entry point of the libtorch module. models.cc, the only file that includes libtorch, is
// built as a shared module (libi2a_torch_models.so) that loader.cc opens with dlopen when a sam or
// clip backend first loads a model, so that a process using the classic backends never maps
// libtorch (about 250 shared libraries, and an operator registry built on load). The module
// hands loader.cc one table of the functions models.h declares.
//
//   const ModuleTable& t = LoadModule("build/libi2a_torch_models.so");  // throws InputError
//   auto clip = t.load_clip("ViT-B-32.pt", "cpu");
#pragma once

#include <memory>
#include <string>

#include "i2a/perception/torch/models.h"

namespace i2a::perception::torchscript {

struct ModuleTable {
  void (*check_device)(const std::string& device);
  bool (*cuda_available)();
  std::shared_ptr<const ClipModel> (*load_clip)(const std::string& path, const std::string& device);
  std::shared_ptr<const SamModel> (*load_sam)(const std::string& encoder,
                                              const std::string& decoder,
                                              const std::string& device);
};

// the module at `path`, opened once per path and kept open for the process's life (its models'
// code lives there); throws InputError naming the path and the loader's reason when it cannot be
// opened or is not this module
const ModuleTable& LoadModule(const std::string& path);

// where the build put the module (the folder of build/i2a)
const std::string& ModulePath();

}  // namespace i2a::perception::torchscript

// the one symbol the module exports by name, looked up by LoadModule
#define I2A_TORCH_MODULE_ENTRY "i2a_torch_models_v1"
extern "C" const i2a::perception::torchscript::ModuleTable* i2a_torch_models_v1();
