#include "btfcut/io/image_module.h"

#include "btfcut/errors.h"
#include "btfcut/log.h"
#include "btfcut/util/executable.h"

#include <dlfcn.h>
#include <fmt/format.h>

#include <filesystem>
#include <mutex>
#include <vector>

namespace btf::io {
namespace {

namespace fs = std::filesystem;

// Where the module may be: next to the program's folder as installed (and as built: build/bin and
// build/tests have build/lib beside them), then the build tree this binary came from.
std::vector<std::string> ModuleCandidates() {
  std::vector<std::string> candidates;
  if (const fs::path bin = util::ExecutableDir(); !bin.empty())
    candidates.push_back((bin / BTFCUT_MODULE_DIR_FROM_BIN / kImageModuleFile).lexically_normal());
  candidates.push_back((fs::path(BTFCUT_BUILD_MODULE_DIR) / kImageModuleFile).string());
  return candidates;
}

BtfcutWriteImageFunction LoadWriter() {
  std::string tried;
  for (const std::string& candidate : ModuleCandidates()) {
    void* module = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (module == nullptr) {
      tried += fmt::format("\n  {}: {}", candidate, dlerror());
      continue;
    }
    if (void* symbol = dlsym(module, kImageModuleSymbol)) {
      log::Debug("image module: {}", candidate);
      return reinterpret_cast<BtfcutWriteImageFunction>(symbol);
    }
    tried += fmt::format("\n  {}: no symbol {}", candidate, kImageModuleSymbol);
    dlclose(module);
  }
  throw IoError(kImageModuleFile, "cannot load the image writer module (needed to write images); tried:" + tried);
}

}  // namespace

void WriteImageThroughModule(const std::string& path, int width, int height, int channels, int pixelType,
                             std::span<const std::byte> pixels) {
  static std::once_flag once;
  static BtfcutWriteImageFunction write = nullptr;
  std::call_once(once, [] { write = LoadWriter(); });  // a failed load throws and is retried next time
  char error[1024] = {};
  if (write(path.c_str(), width, height, channels, pixelType, pixels.data(), pixels.size(), error, sizeof error) != 0)
    throw Error(error);  // image::Write's own message, naming the file
}

}  // namespace btf::io
