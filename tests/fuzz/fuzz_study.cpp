// libFuzzer harness: `cdprsim sweep` study text (cdpr::io::parse_study). Contract in
// fuzz_contract.hpp. The study's base (a built-in name or a relative path) resolves against
// tests/cli/data, where the CLI tests' studies find theirs, so the fuzzer reaches the base
// loaders of every kind through it; parsing only, no run.
#include "cdpr/io/sweep.hpp"
#include "fuzz_contract.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cdpr::fuzz::check_loader(data, size, [](std::string_view text) {
    return cdpr::io::parse_study(text, "fuzz.yaml", CDPR_SOURCE_DIR "/tests/cli/data");
  });
}
