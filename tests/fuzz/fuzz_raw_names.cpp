// Fuzz target: the raw-folder name parsers of every layout (image files and view folders): a
// name either parses into a measurable direction or is refused with a reason.
#include "fuzz_input.h"
#include "preprocess/raw_btf_reader.h"

namespace {

void CheckDirection(const btf::preprocess::DegreeDirection& d) {
  BTF_FUZZ_ASSERT(d.elevation >= 0 && d.elevation <= 90);
  BTF_FUZZ_ASSERT(d.azimuth >= 0 && d.azimuth < 360);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace btf::preprocess;
  const std::string name(reinterpret_cast<const char*>(data), size);
  for (Layout layout : {Layout::kUbo2003, Layout::kUtia, Layout::kAtriumHdr}) {
    std::string problem;
    if (const auto parsed = ParseImageName(layout, name, &problem)) {
      CheckDirection(parsed->view);
      CheckDirection(parsed->light);
    } else {
      BTF_FUZZ_ASSERT(!problem.empty());
    }
  }
  std::string problem;
  if (const auto view = ParseViewFolderName(name, &problem)) {
    CheckDirection(*view);
  } else {
    BTF_FUZZ_ASSERT(!problem.empty());
  }
  return 0;
}
