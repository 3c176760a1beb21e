// Reads case files (YAML), merges them in order, applies --set overrides, validates every key and
// converts every quantity to SI. The only place where YAML is seen.
#pragma once

#include <string>
#include <vector>

#include "core/case.hpp"
#include "io/input_error.hpp"

namespace phugoid::io {

struct CaseSource {
    std::string path;  // "-" for standard input
};

// One "--set KEY=VALUE" override; VALUE is parsed as YAML (so "{n_V: 0, n_rho: 1}" works).
struct Override {
    std::string assignment;  // "condition.altitude=30000 ft"
};

// Loads and merges the files (a later file overrides keys of an earlier one; a file may hold
// several YAML documents, merged in order), then the overrides. Throws InputError for bad content
// (exit code 2) and IoError when a file cannot be read (exit code 1).
Case load_case(const std::vector<CaseSource>& files, const std::vector<Override>& overrides);

// The same from text already in memory (tests, fuzzing): `texts[i]` is named `names[i]`.
Case load_case_from_strings(const std::vector<std::string>& names,
                            const std::vector<std::string>& texts,
                            const std::vector<Override>& overrides = {});

}  // namespace phugoid::io
