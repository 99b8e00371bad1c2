// libFuzzer target: the scene loader, the view pipeline and the textures (fuzz_entry.h).
#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cgw::fuzz::scene_input(data, size, CGW_SCENES_DIR);
  return 0;
}
