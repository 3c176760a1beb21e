// The sources of one case merged into one located tree: the documents of each file in order, then
// the files in order, then each --set KEY=VALUE.
#pragma once

#include <string>
#include <string_view>

#include "io/yaml_tree.hpp"

namespace phugoid::io {

// A later source overrides an earlier one: maps merge key by key, anything else is replaced, and
// a key drops its alternative given earlier (so `--set condition.mach=0.8` works on a file that
// gives a speed).
void merge(Node& into, Node&& from);

// All documents of one source (named `name` in messages), merged in order. Throws InputError when
// the source is not UTF-8, malformed, empty, or a document is not a mapping.
Node parse_source(const std::string& name, std::string_view text);

// "KEY=VALUE" (VALUE is YAML) as a tree {key: {path: VALUE}} located on the command line as
// "--set", ready to be merged. Throws InputError.
Node parse_override(const std::string& assignment);

}  // namespace phugoid::io
