// libFuzzer harness: model files (cdpr::io::parse_model). Contract in fuzz_contract.hpp.
#include "fuzz_contract.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cdpr::fuzz::check_loader(
      data, size, [](std::string_view text) { return cdpr::io::parse_model(text, "fuzz.yaml"); });
}
