#include "io/case_merge.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "io/case_schema.hpp"

namespace phugoid::io {

void merge(Node& into, Node&& from) {
    if (into.kind != Node::Kind::map || from.kind != Node::Kind::map) {
        into = std::move(from);
        return;
    }
    for (const Entry& entry : from.entries) {
        const auto other = alternative_to(entry.key);
        if (other && !find_entry(from, *other)) {
            std::erase_if(into.entries, [&](const Entry& e) { return e.key == *other; });
        }
    }
    for (Entry& entry : from.entries) {
        Entry* earlier = find_entry(into, entry.key);
        if (earlier == nullptr) {
            into.entries.push_back(std::move(entry));
            continue;
        }
        if (earlier->value.kind != Node::Kind::map || entry.value.kind != Node::Kind::map) {
            earlier->key_where = entry.key_where;
        }
        merge(earlier->value, std::move(entry.value));
    }
}

Node parse_source(const std::string& name, std::string_view text) {
    reject_invalid_utf8(name, text, 0);
    std::optional<Node> merged;
    for (const DocumentText& doc : split_documents(text)) {
        Node tree = parse_document(name, doc);
        if (tree.kind != Node::Kind::map) {
            fail(tree.where, "", fmt::format("{}, got {}", expected_top_level, found(tree)));
        }
        if (merged)
            merge(*merged, std::move(tree));
        else
            merged = std::move(tree);
    }
    if (!merged) fail({name, 1, 1}, "", fmt::format("the file is empty: {}", expected_top_level));
    return std::move(*merged);
}

Node parse_override(const std::string& assignment) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) {
        fail({"--set", 1, 1}, "",
             "expected KEY=VALUE such as \"condition.altitude=30000 ft\", got " + in_quotes(assignment));
    }
    reject_invalid_utf8("--set", assignment, 0);

    // Blanks around the key's parts and the '=' are not part of the key: "condition.speed = 250".
    std::vector<std::pair<std::string, Location>> keys;
    for (std::size_t start = 0; start <= equals;) {
        const std::size_t end = std::min(assignment.find('.', start), equals);
        std::size_t first = start, last = end;
        while (first < last && (assignment[first] == ' ' || assignment[first] == '\t')) ++first;
        while (last > first && (assignment[last - 1] == ' ' || assignment[last - 1] == '\t')) --last;
        const Location where{"--set", 1, static_cast<int>(first) + 1};
        if (last == first) {
            fail(where, "",
                 "expected a dotted key such as \"condition.altitude\", got " + in_quotes(assignment.substr(0, equals)));
        }
        keys.emplace_back(assignment.substr(first, last - first), where);
        start = end + 1;
    }
    std::string key_path;
    for (const auto& key : keys) key_path = join(key_path, key.first);

    const std::string value_text = assignment.substr(equals + 1);
    const int column_offset = static_cast<int>(equals) + 1;
    Node value = parse_yaml({"--set", value_text, column_offset}, key_path);
    if (value.kind == Node::Kind::null && value.text.empty()) value.where = {"--set", 1, column_offset + 1};

    for (auto key = keys.rbegin(); key != keys.rend(); ++key) {
        Node map;
        map.kind = Node::Kind::map;
        map.where = key->second;
        map.entries.push_back(Entry{key->first, key->second, std::move(value)});
        value = std::move(map);
    }
    return value;
}

}  // namespace phugoid::io
