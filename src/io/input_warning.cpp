#include "io/input_warning.hpp"

#include <utility>

namespace phugoid::io {
namespace {

thread_local WarningHandler current_handler;

}  // namespace

WarningScope::WarningScope(WarningHandler handler) : previous_(std::exchange(current_handler, std::move(handler))) {}

WarningScope::~WarningScope() {
    current_handler = std::move(previous_);
}

void warn(const InputError& warning) {
    if (current_handler) current_handler(warning);
}

}  // namespace phugoid::io
