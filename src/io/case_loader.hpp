// Reads case files (YAML), merges them in order, applies --set overrides, validates every key and
// converts every quantity to SI: the entry to yaml_tree (the located YAML), case_merge (files and
// --set), case_schema (the keys) and case_key (the keys a sweep varies, declared there).
#pragma once

#include <string>
#include <vector>

#include "core/case.hpp"
#include "io/case_key.hpp"
#include "io/input_error.hpp"
#include "io/units.hpp"
#include "io/yaml_tree.hpp"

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

// The merged tree of the files and overrides (for the sections the schema leaves to their command:
// flight_test, simulate) and the name a case takes when it gives none.
struct CaseTree {
    Node root;
    std::string default_name;
};
CaseTree load_case_tree(const std::vector<CaseSource>& files, const std::vector<Override>& overrides);

// The same from text already in memory (tests, fuzzing): `texts[i]` is named `names[i]`.
Case load_case_from_strings(const std::vector<std::string>& names,
                            const std::vector<std::string>& texts,
                            const std::vector<Override>& overrides = {});

}  // namespace phugoid::io
