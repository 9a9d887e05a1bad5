// libFuzzer target: the bytes as a .glb file through sinew::import_asset, then the runtime path.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sinew::fuzz::fuzz_import(data, size, "glb");
}
