#include "io/case_loader.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>

#include "io/case_merge.hpp"
#include "io/case_schema.hpp"
#include "io/yaml_tree.hpp"

namespace phugoid::io {
namespace {

struct SourceText {
    std::string name;  // as shown in messages
    std::string text;
};

std::string default_name(std::string_view path) {
    if (path == "-" || path == "<stdin>") return "stdin";
    const std::string stem = std::filesystem::path(path).stem().string();
    return stem.empty() ? std::string("case") : stem;
}

SourceText read_source(const CaseSource& source) {
    std::ostringstream buffer;
    if (source.path == "-") {
        buffer << std::cin.rdbuf();
        if (std::cin.bad()) throw IoError("cannot read <stdin>");
        return {"<stdin>", buffer.str()};
    }
    std::error_code ec;
    if (std::filesystem::is_directory(source.path, ec)) {
        throw IoError(fmt::format("cannot read {}: it is a directory", source.path));
    }
    std::ifstream in(source.path, std::ios::binary);
    if (!in) {
        const int error = errno;
        throw IoError(fmt::format("cannot read {}: {}", source.path,
                                  error != 0 ? system_error_text(error) : "cannot open the file"));
    }
    buffer << in.rdbuf();
    if (in.bad()) throw IoError(fmt::format("cannot read {}: read error", source.path));
    return {source.path, buffer.str()};
}

CaseTree merged(const std::vector<SourceText>& sources, const std::vector<Override>& overrides) {
    Node root;
    root.kind = Node::Kind::map;
    for (const SourceText& source : sources) {
        Node tree = parse_source(source.name, source.text);
        if (&source == &sources.front())
            root = std::move(tree);
        else
            merge(root, std::move(tree));
    }
    for (const Override& override_ : overrides) merge(root, parse_override(override_.assignment));
    return {std::move(root), sources.empty() ? std::string("case") : default_name(sources.front().name)};
}

Case load(const std::vector<SourceText>& sources, const std::vector<Override>& overrides) {
    CaseTree tree = merged(sources, overrides);
    return to_case(tree.root, std::move(tree.default_name));
}

std::vector<SourceText> read_sources(const std::vector<CaseSource>& files) {
    std::vector<SourceText> sources;
    sources.reserve(files.size());
    bool stdin_read = false;
    for (std::size_t i = 0; i < files.size(); ++i) {
        // A second "-" would read what the first left of standard input: nothing, an "empty file".
        if (files[i].path == "-" && std::exchange(stdin_read, true))
            throw InputError({"<stdin>", 0, 0}, "",
                             fmt::format("file {} is a second \"-\": standard input can be read only once; give "
                                         "\"-\" once among the files",
                                         i + 1));
        sources.push_back(read_source(files[i]));
    }
    return sources;
}

}  // namespace

Case load_case(const std::vector<CaseSource>& files, const std::vector<Override>& overrides) {
    return load(read_sources(files), overrides);
}

CaseTree load_case_tree(const std::vector<CaseSource>& files, const std::vector<Override>& overrides) {
    return merged(read_sources(files), overrides);
}

Case load_case_from_strings(const std::vector<std::string>& names, const std::vector<std::string>& texts,
                            const std::vector<Override>& overrides) {
    if (names.size() != texts.size()) throw std::invalid_argument("load_case_from_strings: one name per text");
    std::vector<SourceText> sources;
    sources.reserve(texts.size());
    for (std::size_t i = 0; i < texts.size(); ++i) sources.push_back({names[i], texts[i]});
    return load(sources, overrides);
}

}  // namespace phugoid::io
