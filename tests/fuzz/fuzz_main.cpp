// libFuzzer entry point: scripts/fuzz.sh builds and runs it.
#include <cstddef>
#include <cstdint>

#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    phugoid::fuzz::run_one_input(data, size);
    return 0;
}
