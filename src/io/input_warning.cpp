#include "io/input_warning.hpp"

#include <utility>

namespace phugoid::io {
namespace {

thread_local WarningHandler current_handler;
thread_local bool current_errors = false;

}  // namespace

WarningScope::WarningScope(WarningHandler handler, bool errors)
    : previous_(std::exchange(current_handler, std::move(handler))),
      previous_errors_(std::exchange(current_errors, errors)) {}

WarningScope::~WarningScope() {
    current_handler = std::move(previous_);
    current_errors = previous_errors_;
}

void warn(const InputError& warning) {
    if (current_handler) current_handler(warning);
}

bool warnings_are_errors() {
    return current_errors;
}

}  // namespace phugoid::io
