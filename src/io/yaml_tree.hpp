// YAML text as a tree that remembers where every node and key was written, behind guards against
// hostile input (invalid UTF-8, deep nesting, alias bombs, yaml-cpp's LoadAll hang). The only
// place where yaml-cpp is seen; the tree knows nothing of what a case file holds.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "io/input_error.hpp"

namespace phugoid::io {

struct Entry;

struct Node {
    enum class Kind { null, scalar, sequence, map };
    Kind kind = Kind::null;
    std::string text;  // a scalar as written; for a null "null", "~"... or "" for an empty value
    Location where;
    std::vector<Node> items;     // a sequence
    std::vector<Entry> entries;  // a map, in the order written
};

struct Entry {
    std::string key;
    Location key_where;
    Node value;
};

// "aircraft" + "mass" -> "aircraft.mass"; an empty path gives the key alone.
std::string join(std::string_view path, std::string_view key);
// The path of item `index` (0-based) of a list: "perturbations[1]".
std::string item_path(std::string_view path, std::size_t index);
// Where `there` is, as seen from an error at `here`: "line 3, column 5" in the same file.
std::string describe_location(const Location& there, const Location& here);
// What was found, for the "got ..." part of a message: "\"-36 m^2\"", "a list", "an empty value".
std::string found(const Node& node);
// The entry of a map with this key, if any.
Entry* find_entry(Node& map, std::string_view key);

[[noreturn]] void fail(const Location& where, const std::string& key_path, std::string message);

// The tree as a YAML document (block style; a list of scalars in flow style), every scalar as its
// text, quoted where YAML needs it (yaml-cpp's emitter): parse_yaml of the result gives the same tree.
std::string to_yaml(const Node& map);

// Throws InputError at the first byte that is not UTF-8 (YAML is Unicode text, and every name we
// echo must be valid UTF-8 in a terminal and in JSON), else at the first NUL byte (no YAML character,
// which yaml-cpp reads unpredictably). `column_offset` is added on the first line.
void reject_invalid_utf8(const std::string& name, std::string_view text, int column_offset);

// A YAML text and where it starts: a file, one document of a file (after `line_offset` lines), or
// the VALUE of a --set (at a column offset on line 1).
struct YamlText {
    std::string file;
    std::string_view text;
    int column_offset = 0;
    int line_offset = 0;
};

// The tree of one YAML document; `key_path` names its root in messages. Throws InputError for
// malformed YAML, a duplicate key, a non-scalar key, or a document nested or expanded beyond reason,
// and for the slips that yaml-cpp reads without complaint: a quote that runs on past its line over
// `key:` lines, a list item without the space after its '-', a last key without the space after its ':'.
Node parse_yaml(const YamlText& source, const std::string& key_path);

// One document of a YAML stream: its text and the number of lines before it.
struct DocumentText {
    std::string_view text;
    int first_line = 0;
};

// The stream cut at its document markers ("---" and "..." at the start of a line), without the
// documents that hold nothing but blanks, comments and directives.
std::vector<DocumentText> split_documents(std::string_view text);

// The tree of one document of `file`. yaml-cpp reads some malformed text (",  A:") as an empty
// document: such a document comes back as a null located at its first content, with that line as text.
Node parse_document(const std::string& file, const DocumentText& doc);

}  // namespace phugoid::io
