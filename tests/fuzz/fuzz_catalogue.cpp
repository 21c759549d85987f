// libFuzzer harness: the motor and gearbox catalogue (cdpr::io::parse_catalogue). Contract in
// fuzz_contract.hpp.
#include "cdpr/io/catalogue.hpp"
#include "fuzz_contract.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cdpr::fuzz::check_loader(data, size, [](std::string_view text) {
    return cdpr::io::parse_catalogue(text, "fuzz.yaml");
  });
}
