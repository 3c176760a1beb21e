// Warnings about input that is accepted but probably not what was meant, such as a bare number read
// in SI units where a unit would make it plausible. The command line installs a handler for a run
// (print on stderr, or under --strict throw); with none installed a warning is dropped.
#pragma once

#include <functional>

#include "io/input_error.hpp"

namespace phugoid::io {

// A warning is located and worded as an error is; only its consequence differs.
using WarningHandler = std::function<void(const InputError& warning)>;

// Installs `handler` for warnings on this thread for the scope's lifetime, then restores the previous
// one. `errors`: the handler throws (--strict), which warnings_are_errors() tells a caller that must
// know before it computes (a sweep checks every point's trim first, so that no row is written).
class WarningScope {
public:
    explicit WarningScope(WarningHandler handler, bool errors = false);
    ~WarningScope();
    WarningScope(const WarningScope&) = delete;
    WarningScope& operator=(const WarningScope&) = delete;

private:
    WarningHandler previous_;
    bool previous_errors_;
};

// Passes the warning to the installed handler (which may throw, e.g. under --strict).
void warn(const InputError& warning);

// Whether the installed handler makes warnings errors (--strict).
bool warnings_are_errors();

}  // namespace phugoid::io
