// One fuzzing input through the case loader, the quantity parser and the analysis. Any input must
// give either a loaded case (then analysed and rendered) or a clean io::InputError; anything else
// (a crash, a sanitizer report, another exception, a broken invariant) is a bug.
#pragma once

#include <cstddef>
#include <cstdint>

namespace phugoid::fuzz {

// Returns normally for every input; calls std::abort() when an invariant is broken.
void run_one_input(const std::uint8_t* data, std::size_t size);

}  // namespace phugoid::fuzz
