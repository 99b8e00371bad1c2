// libFuzzer target: the OBJ reader and the texture-file reader (fuzz_entry.h).
#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cgw::fuzz::obj_texture_input(data, size);
  return 0;
}
