// libFuzzer harness: CWU scenario text (cdpr::io::parse_cwu_scenario). Contract in
// fuzz_contract.hpp. Parsing only: running the simulation is not part of the loader.
#include "cdpr/io/cwu_scenario.hpp"
#include "fuzz_contract.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cdpr::fuzz::check_loader(data, size, [](std::string_view text) {
    return cdpr::io::parse_cwu_scenario(text, "fuzz.yaml");
  });
}
