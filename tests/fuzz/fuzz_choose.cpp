// libFuzzer harness: `cdprsim choose` task text (cdpr::io::parse_choose_task) against the built-in
// catalogue. Contract in fuzz_contract.hpp. A relative model path resolves against the
// repository root, so the fuzzer can reach the model files too.
#include "cdpr/io/actuator_choice.hpp"
#include "fuzz_contract.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cdpr::fuzz::check_loader(data, size, [](std::string_view text) {
    return cdpr::io::parse_choose_task(text, "fuzz.yaml", CDPR_SOURCE_DIR,
                                       cdpr::io::builtin_catalogue());
  });
}
