// Fuzz target: the Previewer's .btfraster reader (every pass of every sub-image).
#include "btfcut/errors.h"
#include "fuzz_input.h"
#include "preview/raster_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = btf::fuzz::WriteInput("in.btfraster", data, size);
  try {
    btf::preview::RasterFileReader reader(path);
    for (int s = 0; s < static_cast<int>(reader.SubImageLabels().size()); ++s) {
      for (int p = 0; p < reader.PassCount(s); ++p) {
        const btf::preview::LightPass pass = reader.ReadPass(s, p);
        BTF_FUZZ_ASSERT(pass.raster.width == reader.Width() && pass.raster.height == reader.Height());
        BTF_FUZZ_ASSERT(pass.raster.coords.size() == pass.raster.PixelCount());
      }
    }
  } catch (const btf::Error&) {
  }
  return 0;
}
