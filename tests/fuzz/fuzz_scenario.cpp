// libFuzzer harness: 3-D scenario text (cdpr::io::parse_scenario). Contract in fuzz_contract.hpp.
// The scenario may name a built-in model or a file; relative paths (model files, trajectory and
// disturbance CSVs) resolve against the repository root, so the fuzzer can reach those paths too.
#include "cdpr/io/scenario.hpp"
#include "fuzz_contract.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cdpr::fuzz::check_loader(data, size, [](std::string_view text) {
    return cdpr::io::parse_scenario(text, "fuzz.yaml", CDPR_SOURCE_DIR);
  });
}
