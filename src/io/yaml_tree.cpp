#include "io/yaml_tree.hpp"

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

namespace phugoid::io {

std::string join(std::string_view path, std::string_view key) {
    return path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
}

std::string item_path(std::string_view path, std::size_t index) {
    return fmt::format("{}[{}]", path, index + 1);
}

std::string describe_location(const Location& there, const Location& here) {
    if (there.line == 0) return there.file;
    if (there.file == here.file) return fmt::format("line {}, column {}", there.line, there.column);
    return fmt::format("{}:{}:{}", there.file, there.line, there.column);
}

std::string found(const Node& node) {
    switch (node.kind) {
        case Node::Kind::null:
        case Node::Kind::scalar:
            return node.text.empty() ? "an empty value" : in_quotes(node.text);
        case Node::Kind::sequence:
            return "a list";
        case Node::Kind::map:
            return "a mapping";
    }
    return "a value";
}

[[noreturn]] void fail(const Location& where, const std::string& key_path, std::string message) {
    throw InputError(where, key_path, std::move(message));
}

namespace {
void emit(YAML::Emitter& out, const Node& n) {
    switch (n.kind) {
        case Node::Kind::null: out << YAML::Null; break;
        case Node::Kind::scalar: out << n.text; break;
        case Node::Kind::sequence: {
            const bool flat = std::all_of(n.items.begin(), n.items.end(), [](const Node& i) { return i.kind == Node::Kind::scalar; });
            if (flat) out << YAML::Flow;
            out << YAML::BeginSeq;
            for (const Node& i : n.items) emit(out, i);
            out << YAML::EndSeq;
            break;
        }
        case Node::Kind::map:
            out << YAML::BeginMap;
            for (const Entry& e : n.entries) {
                out << YAML::Key << e.key << YAML::Value;
                emit(out, e.value);
            }
            out << YAML::EndMap;
            break;
    }
}
}  // namespace

std::string to_yaml(const Node& map) {
    YAML::Emitter out;
    emit(out, map);
    return std::string(out.c_str()) + "\n";
}

Entry* find_entry(Node& map, std::string_view key) {
    const auto it = std::find_if(map.entries.begin(), map.entries.end(), [&](const Entry& e) { return e.key == key; });
    return it == map.entries.end() ? nullptr : &*it;
}

namespace {

// The text being converted: a file, or the VALUE of a --set (which starts at a column offset).
struct Origin {
    std::string file;
    std::string_view text;  // to tell an explicit "null" from an empty value
    int column_offset = 0;  // added to the columns of the first line
    int line_offset = 0;    // lines before `text` in the file (a document after the first)
    // Nodes converted so far. Aliases are expanded into the tree, so a "billion laughs" file of a
    // few lines would otherwise expand without bound.
    mutable std::size_t nodes = 0;
    // Nesting depth of the conversion: an alias inside its own anchor makes yaml-cpp build a cyclic
    // graph, which would otherwise recurse until the stack overflows.
    mutable int depth = 0;
};

// A case file nests four levels deep; yaml-cpp itself stops parsing at 2000.
constexpr int max_depth = 64;

// Far more than any case file needs (a few dozen nodes), far less than would exhaust memory.
constexpr std::size_t max_nodes = 100000;

// yaml-cpp's Mark is 0-based and has no file name.
Location locate(const Origin& origin, const YAML::Mark& mark) {
    if (mark.is_null()) return {origin.file, 0, 0};
    return {origin.file, mark.line + 1 + origin.line_offset,
            mark.column + 1 + (mark.line == 0 ? origin.column_offset : 0)};
}

// yaml-cpp gives no text for a null: recover "null" or "~" from the source, else it was empty.
std::string null_text(const Origin& origin, const YAML::Mark& mark) {
    if (mark.is_null() || mark.pos < 0 || static_cast<std::size_t>(mark.pos) >= origin.text.size()) return {};
    const std::string_view rest = origin.text.substr(static_cast<std::size_t>(mark.pos));
    for (const std::string_view word : {"null", "Null", "NULL", "~"}) {
        if (!rest.starts_with(word)) continue;
        const std::string_view after = rest.substr(word.size());
        if (after.empty() || std::string_view(" \t\r\n,]}#").find(after.front()) != std::string_view::npos) {
            return std::string(word);
        }
    }
    return {};
}

std::string yaml_kind(const YAML::Node& node) {
    switch (node.Type()) {
        case YAML::NodeType::Sequence:
            return "a list";
        case YAML::NodeType::Map:
            return "a mapping";
        case YAML::NodeType::Scalar:
            return in_quotes(node.Scalar());
        default:
            return "an empty key";
    }
}

std::vector<std::string_view> lines_of(std::string_view text) {
    std::vector<std::string_view> lines;
    for (std::size_t pos = 0; pos <= text.size();) {
        const std::size_t end = std::min(text.find('\n', pos), text.size());
        std::string_view line = text.substr(pos, end - pos);
        if (line.ends_with('\r')) line.remove_suffix(1);
        lines.push_back(line);
        pos = end + 1;
    }
    return lines;
}

std::size_t indent_of(std::string_view line) { return std::min(line.find_first_not_of(' '), line.size()); }

bool is_content(std::string_view line) {
    const std::size_t start = line.find_first_not_of(" \t");
    return start != std::string_view::npos && line[start] != '#';
}

// The line without its indentation and trailing comment or blanks, for quoting in a message.
std::string_view trimmed(std::string_view line) {
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string_view::npos) return {};
    line.remove_prefix(start);
    const std::size_t comment = line.find(" #");
    if (comment != std::string_view::npos) line = line.substr(0, comment);
    return line.substr(0, line.find_last_not_of(" \t") + 1);
}

// A block-mapping key on this line ("key:" or "key: value"), not a list item or a flow.
bool has_key_colon(std::string_view line) {
    const std::string_view t = trimmed(line);
    const std::size_t colon = t.find(':');
    return colon != std::string_view::npos && (colon + 1 == t.size() || t[colon + 1] == ' ');
}

std::string key_of(std::string_view line) {
    const std::string_view t = trimmed(line);
    return std::string(t.substr(0, t.find(':')));
}

// The line that `mark` is on, without its indentation and trailing comment or blanks.
std::string_view source_line(const Origin& origin, const YAML::Mark& mark) {
    if (mark.is_null() || mark.pos < 0 || static_cast<std::size_t>(mark.pos) >= origin.text.size()) return {};
    const auto pos = static_cast<std::size_t>(mark.pos);
    const std::size_t start = pos == 0 ? 0 : std::min(origin.text.rfind('\n', pos - 1) + 1, pos);
    return trimmed(origin.text.substr(start, std::min(origin.text.find('\n', pos), origin.text.size()) - start));
}

// A list item written without the space after its '-' ("-{dV: 2 m/s}", "-dV: 2 m/s"): YAML reads
// it as plain text that starts with '-', a key or a part of the value above. Not a negative number,
// "--" nor a document marker. The message for the trimmed line `t`, if it is one.
std::optional<std::string> dashed_item(std::string_view t) {
    if (t.size() < 2 || t[0] != '-' || std::string_view(" -.0123456789").find(t[1]) != std::string_view::npos)
        return std::nullopt;
    return fmt::format("`{}` needs a space after the '-' of a list item (write `- {}`)", printable(t),
                       printable(t.substr(1)));
}

struct Explained {
    int line = 0;  // 0-based in the origin's text
    int column = 0;
    std::string message;
};

// The first unmatched '[' or '{' outside quotes and comments, if the text never closes it.
std::optional<Explained> unclosed_flow(const std::vector<std::string_view>& lines) {
    std::vector<std::pair<char, std::pair<int, int>>> open;
    for (std::size_t n = 0; n < lines.size(); ++n) {
        char quote = 0;
        for (std::size_t i = 0; i < lines[n].size(); ++i) {
            const char ch = lines[n][i];
            if (quote != 0) {
                if (ch == quote) quote = 0;
                continue;
            }
            if (ch == '#' && (i == 0 || lines[n][i - 1] == ' ')) break;
            if (ch == '"' || ch == '\'') quote = ch;
            else if (ch == '[' || ch == '{') open.push_back({ch, {static_cast<int>(n), static_cast<int>(i)}});
            else if ((ch == ']' || ch == '}') && !open.empty()) open.pop_back();
        }
    }
    if (open.empty()) return std::nullopt;
    const auto& [bracket, at] = open.front();
    return Explained{at.first, at.second,
                     bracket == '[' ? "this '[' is never closed: a list written in brackets needs its ']'"
                                    : "this '{' is never closed: a mapping written in braces needs its '}'"};
}

// A line that yaml-cpp read as the plain text of the value above it, for want of a ": " after its
// key: the fix for what was typed instead (no space after the ':', '=' for ':', or no ':' at all).
Explained missing_colon(std::string_view line, int n) {
    const std::string_view t = trimmed(line);
    const auto column = [&](std::size_t in_t) { return static_cast<int>(indent_of(line) + in_t); };
    const std::size_t space = t.find(' ');
    const std::size_t colon = t.find(':');
    if (colon != std::string_view::npos && colon > 0 && colon < space && colon + 1 < t.size()) {
        // "mass:7400 kg": YAML reads a ':' as the key's end only when a blank follows it.
        return Explained{n, column(colon),
                         fmt::format("`{}` needs a space after the ':' (write `{}: {}`)", printable(t),
                                     printable(t.substr(0, colon)), printable(t.substr(colon + 1)))};
    }
    const std::size_t equals = t.find('=');
    if (equals != std::string_view::npos && equals > 0 && equals < std::min(colon, t.size() - 1)) {
        // "CD0 = 0.015" or "CD0=0.015": the habit of other formats.
        const std::string_view key = t.substr(0, t.find_last_not_of(' ', equals - 1) + 1);
        const std::string_view value = t.substr(std::min(t.find_first_not_of(' ', equals + 1), t.size()));
        return Explained{n, column(equals),
                         fmt::format("`{}` has '=' where YAML needs ':' (write `{}: {}`, a colon, not '=')",
                                     printable(t), printable(key), printable(value))};
    }
    std::string hint;
    if (space != std::string_view::npos)
        hint = fmt::format(" (write `{}: {}`)", printable(t.substr(0, space)), printable(t.substr(space + 1)));
    return Explained{n, column(0), fmt::format("`{}` has no ':' after the key{}", printable(t), hint)};
}

std::optional<Explained> dash_without_space(std::string_view line, int n) {
    std::optional<std::string> message = dashed_item(trimmed(line));
    if (!message) return std::nullopt;
    return Explained{n, static_cast<int>(indent_of(line)), std::move(*message)};
}

Node to_tree(const YAML::Node& yaml, const Origin& origin, const std::string& path);

void add_entry(Node& map, const YAML::Node& key, const YAML::Node& value, const Origin& origin,
               const std::string& path) {
    const Location key_where = locate(origin, key.Mark());
    if (!key.IsScalar() || key.Scalar().empty()) {
        fail(key_where, path, "expected a key name, got " + yaml_kind(key));
    }
    const std::string name = key.Scalar();
    // Plain keys that are typing slips, which yaml-cpp reads without complaint (a quoted key starts
    // its line with the quote): "-{dV", a list item without the space after its '-' read as a
    // mapping; "speed:200 m/s" without a value, the last line of a mapping, whose ':' has no space
    // after it, read as a key alone.
    const std::string_view line = source_line(origin, key.Mark());
    if (name.starts_with('-') && line.starts_with(name.substr(0, 2))) {
        if (std::optional<std::string> message = dashed_item(line)) fail(key_where, path, std::move(*message));
    }
    if (const std::size_t colon = name.find(':');
        colon > 0 && colon < name.find(' ') && colon + 1 < name.size() && value.IsNull() && line.starts_with(name)) {
        fail({key_where.file, key_where.line, key_where.column + static_cast<int>(colon)}, path,
             missing_colon(line, 0).message);
    }
    const std::string key_path = join(path, name);
    for (const Entry& earlier : map.entries) {
        if (earlier.key == name) {
            fail(key_where, key_path,
                 fmt::format("duplicate key (first given at {})", describe_location(earlier.key_where, key_where)));
        }
    }
    Node child = to_tree(value, origin, key_path);
    if (child.kind == Node::Kind::null && child.text.empty()) child.where = key_where;  // nothing to point at
    map.entries.push_back(Entry{name, key_where, std::move(child)});
}

Node to_tree(const YAML::Node& yaml, const Origin& origin, const std::string& path) {
    Node node;
    node.where = locate(origin, yaml.Mark());
    struct DepthGuard {
        const Origin& o;
        explicit DepthGuard(const Origin& origin_) : o(origin_) { ++o.depth; }
        ~DepthGuard() { --o.depth; }
        DepthGuard(const DepthGuard&) = delete;
        DepthGuard& operator=(const DepthGuard&) = delete;
    } guard(origin);
    if (origin.depth > max_depth) {
        fail(node.where, path,
             fmt::format("nested more than {} levels deep (an alias inside its own anchor?); a case file needs 4",
                         max_depth));
    }
    if (++origin.nodes > max_nodes) {
        // Each node written out takes at least a character, so a text shorter than the count can
        // only have reached it by aliases; a longer one may simply be that long.
        if (origin.text.size() < max_nodes)
            fail(node.where, path,
                 fmt::format("the document expands to more than {} YAML nodes (aliases of aliases?); a case file "
                             "needs a few dozen", max_nodes));
        fail(node.where, path,
             fmt::format("the document holds more than {} YAML nodes; a case file needs a few dozen", max_nodes));
    }
    switch (yaml.Type()) {
        case YAML::NodeType::Scalar:
            node.kind = Node::Kind::scalar;
            node.text = yaml.Scalar();
            break;
        case YAML::NodeType::Sequence:
            node.kind = Node::Kind::sequence;
            for (const YAML::Node& item : yaml) {
                node.items.push_back(to_tree(item, origin, item_path(path, node.items.size())));
            }
            break;
        case YAML::NodeType::Map:
            node.kind = Node::Kind::map;
            for (const auto& pair : yaml) add_entry(node, pair.first, pair.second, origin, path);
            break;
        case YAML::NodeType::Null:
        case YAML::NodeType::Undefined:
            node.text = null_text(origin, yaml.Mark());
            break;
    }
    return node;
}

// yaml-cpp's message for the common mistakes, in words that point at what to fix: a tab in the
// indentation, a list item or a key without its space or its ':', a key indented off its mapping,
// an unclosed bracket.
std::optional<Explained> explain(std::string_view text, const YAML::Exception& e) {
    if (e.mark.is_null()) return std::nullopt;
    const std::vector<std::string_view> lines = lines_of(text);
    const auto at = static_cast<std::size_t>(std::min<int>(e.mark.line, static_cast<int>(lines.size()) - 1));
    for (std::size_t n = 0; n <= at + 1 && n < lines.size(); ++n) {
        const std::size_t tab = lines[n].find('\t');
        if (tab != std::string_view::npos && tab < lines[n].find_first_not_of(" \t"))
            return Explained{static_cast<int>(n), static_cast<int>(tab), "tab used for indentation; YAML needs spaces"};
    }
    if (e.msg.starts_with("end of sequence flow") || e.msg.starts_with("end of map flow")) return unclosed_flow(lines);
    // The line of the error, or the content line above it (of which it may be the continuation).
    for (std::size_t n = at + 1, seen = 0; n-- > 0 && seen < 2;) {
        if (!is_content(lines[n])) continue;
        ++seen;
        if (const std::optional<Explained> x = dash_without_space(lines[n], static_cast<int>(n))) return x;
    }
    if (e.msg == YAML::ErrorMsg::BLOCK_ENTRY || e.msg.starts_with("illegal map value") ||
        e.msg.starts_with("end of map not found")) {
        // A line without its ':' continues the value above it, so yaml-cpp fails on the next key.
        std::optional<std::size_t> missing;
        for (std::size_t n = at; n-- > 0;) {
            if (!is_content(lines[n])) continue;
            if (has_key_colon(lines[n])) break;
            if (trimmed(lines[n]).starts_with("- ") || trimmed(lines[n]) == "-") break;
            missing = n;
        }
        if (missing) return missing_colon(lines[*missing], static_cast<int>(*missing));
        const std::string_view here = lines[at];
        if (has_key_colon(here)) {
            for (std::size_t n = at; n-- > 0;) {
                if (!is_content(lines[n]) || !has_key_colon(lines[n])) continue;
                const std::size_t mine = indent_of(here), theirs = indent_of(lines[n]);
                const bool opens_block = trimmed(lines[n]).ends_with(':');
                if (mine == theirs || (opens_block && mine > theirs)) break;
                return Explained{static_cast<int>(at), static_cast<int>(mine),
                                 fmt::format("`{}` is indented by {} space{} but `{}` above it by {}: keys of one "
                                             "mapping must line up, and a nested one must follow a `key:` line",
                                             printable(key_of(here)), mine, mine == 1 ? "" : "s",
                                             printable(key_of(lines[n])), theirs)};
            }
        }
        if (e.msg.starts_with("illegal map value") && static_cast<std::size_t>(e.mark.column) < here.size() &&
            here[static_cast<std::size_t>(e.mark.column)] == ':')
            return Explained{e.mark.line, e.mark.column,
                             "a second ': ' in a value; put the value in quotes if it contains one"};
    }
    return std::nullopt;
}

// A quoted scalar of the text: where its opening quote is, and its closing one (npos: none).
struct Quoted {
    char quote = 0;
    std::size_t open = 0;
    std::size_t close = std::string_view::npos;
};

// The quoted scalars of the text, outside comments, in order. A quote opens a scalar only where a
// value or key starts (after a line start, ':', '-', '[', '{' or ','); inside, "\"" and '' escape.
std::vector<Quoted> quoted_scalars(std::string_view text) {
    std::vector<Quoted> found;
    char quote = 0;
    char before = '\n';  // the last character that is not a blank, outside quotes
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char ch = text[i];
        if (quote == '"') {
            if (ch == '\\') ++i;
            else if (ch == '"') quote = 0;
            if (quote == 0) found.back().close = i;
            continue;
        }
        if (quote == '\'') {
            if (ch == '\'' && i + 1 < text.size() && text[i + 1] == '\'') ++i;
            else if (ch == '\'') quote = 0;
            if (quote == 0) found.back().close = i;
            continue;
        }
        if (ch == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n')) {
            i = std::min(text.find('\n', i), text.size()) - 1;
            continue;
        }
        if ((ch == '"' || ch == '\'') && std::string_view("\n:-[{,").find(before) != std::string_view::npos) {
            quote = ch;
            found.push_back({ch, i});
        }
        if (ch != ' ' && ch != '\t' && ch != '\r') before = ch;
    }
    return found;
}

int line_number_at(std::string_view text, std::size_t pos) {
    return static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

int column_at(std::string_view text, std::size_t pos) {
    const std::size_t line_start = pos == 0 ? 0 : text.rfind('\n', pos - 1) + 1;  // npos + 1 is 0: line 1
    return static_cast<int>(pos - line_start);
}

// A quote that does not close on its line and swallows the lines after it: to the end of the text
// (yaml-cpp 0.7 takes the rest of the file as the value instead of failing, and the error would
// surface later as a missing key), or to the next quote of the file, which closes it, so that
// yaml-cpp fails, if at all, lines below the mistake. A quoted value may span lines, so one that is
// closed counts as a runaway only when a line it swallowed reads as a `key:` line of its own.
// Only quotes opened before `limit` (yaml-cpp's error) are considered.
std::optional<Explained> runaway_quote(const Origin& origin, std::size_t limit = std::string_view::npos) {
    const std::string_view text = origin.text;
    for (const Quoted& q : quoted_scalars(text)) {
        if (q.open >= limit) break;
        const std::string_view quote_name = q.quote == '"' ? "'\"'" : "\"'\"";
        const auto at = [&](std::string message) {
            return Explained{line_number_at(text, q.open), column_at(text, q.open), std::move(message)};
        };
        if (q.close == std::string_view::npos)
            return at(fmt::format("this {} is never closed: the quoted value would run to the end of the text",
                                  quote_name));
        const std::size_t line_end = text.find('\n', q.open);
        if (line_end == std::string_view::npos || line_end > q.close) continue;  // closed on its line
        bool swallows_a_key = false;
        for (std::size_t pos = line_end + 1; pos <= q.close && !swallows_a_key;) {
            const std::size_t end = std::min(text.find('\n', pos), q.close);
            swallows_a_key = has_key_colon(text.substr(pos, end - pos));
            pos = end + 1;
        }
        if (!swallows_a_key) continue;
        const int close_line = line_number_at(text, q.close);
        return at(fmt::format("this {} is not closed on its line: the quoted value runs on to line {}, where the "
                              "next {} closes it (close the quote on this line)",
                              quote_name, close_line + 1 + origin.line_offset, quote_name));
    }
    return std::nullopt;
}

[[noreturn]] void fail_at(const Origin& origin, const Explained& x, const std::string& key_path) {
    fail({origin.file, x.line + 1 + origin.line_offset, x.column + 1 + (x.line == 0 ? origin.column_offset : 0)},
         key_path, x.message);
}

[[noreturn]] void fail_malformed(const Origin& origin, const YAML::Exception& e, const std::string& key_path) {
    if (dynamic_cast<const YAML::DeepRecursion*>(&e) != nullptr)
        fail(locate(origin, e.mark), key_path, "malformed YAML: nested too deeply");
    // A runaway quote comes first: yaml-cpp's own error, if any, is lines below it.
    const std::size_t at =
        e.mark.is_null() || e.mark.pos < 0 ? std::string_view::npos : static_cast<std::size_t>(e.mark.pos);
    if (const std::optional<Explained> x = runaway_quote(origin, at)) fail_at(origin, *x, key_path);
    if (const std::optional<Explained> x = explain(origin.text, e)) fail_at(origin, *x, key_path);
    fail(locate(origin, e.mark), key_path, "malformed YAML: " + printable(e.msg));
}

bool is_marker(std::string_view line, std::string_view marker) {
    return line.starts_with(marker) &&
           (line.size() == marker.size() || std::string_view(" \t\r").find(line[marker.size()]) != std::string_view::npos);
}

// Where the first line that is neither blank, a comment, a directive nor a bare document marker
// starts, if any.
std::optional<std::size_t> first_content(std::string_view text) {
    for (std::size_t pos = 0; pos < text.size();) {
        const std::size_t end = std::min(text.find('\n', pos), text.size());
        const std::string_view line = text.substr(pos, end - pos);
        const std::size_t start = line.find_first_not_of(" \t\r");
        const bool bare_marker = (is_marker(line, "---") || is_marker(line, "...")) &&
                                 line.find_first_not_of(" \t\r", 3) == std::string_view::npos;
        if (start != std::string_view::npos && line[start] != '#' && line[start] != '%' && !bare_marker)
            return pos + start;
        pos = end + 1;
    }
    return std::nullopt;
}

}  // namespace

void reject_invalid_utf8(const std::string& name, std::string_view text, int column_offset) {
    // Where a byte sits, as file:line:col.
    auto where = [&](std::size_t offset) {
        const std::string_view before = text.substr(0, offset);
        const std::size_t line_start = before.rfind('\n');
        const int line = 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
        const int column = 1 + static_cast<int>(offset - (line_start == std::string_view::npos ? 0 : line_start + 1)) +
                           (line == 1 ? column_offset : 0);
        return Location{name, line, column};
    };
    if (const std::optional<std::size_t> bad = first_invalid_utf8(text)) {
        fail(where(*bad), "",
             fmt::format("invalid UTF-8 byte 0x{:02X}: case files must be UTF-8 text",
                         static_cast<unsigned>(static_cast<unsigned char>(text[*bad]))));
    }
    // A NUL is valid UTF-8 but no YAML character, and yaml-cpp reads it unpredictably: skipped in a
    // name, the end of the text elsewhere, and alone a read past the end ("unknown escape character").
    if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
        fail(where(nul), "", "a NUL byte (0x00): case files must be text");
    }
}

Node parse_yaml(const YamlText& source, const std::string& key_path) {
    const Origin origin{source.file, source.text, source.column_offset, source.line_offset};
    try {
        const YAML::Node yaml = YAML::Load(std::string(source.text));
        if (const std::optional<Explained> x = runaway_quote(origin)) fail_at(origin, *x, key_path);
        return to_tree(yaml, origin, key_path);
    } catch (const YAML::Exception& e) {
        fail_malformed(origin, e, key_path);
    }
}

// The stream cut at its document markers ("---" and "..." at the start of a line, which YAML 1.2
// forbids inside any scalar), so that each document is parsed alone by YAML::Load: yaml-cpp 0.7's
// LoadAll loops forever, allocating, on some malformed streams such as ",  A:" (fixed upstream in
// 2024, after Debian 12's package).
std::vector<DocumentText> split_documents(std::string_view text) {
    std::vector<DocumentText> docs;
    std::size_t start = 0;
    int start_line = 0;
    int line_number = 0;
    auto close = [&](std::size_t end) {
        if (first_content(text.substr(start, end - start))) docs.push_back({text.substr(start, end - start), start_line});
    };
    for (std::size_t pos = 0; pos < text.size(); ++line_number) {
        const std::size_t end = std::min(text.find('\n', pos), text.size());
        const std::string_view line = text.substr(pos, end - pos);
        const std::size_t next = std::min(end + 1, text.size());
        if (is_marker(line, "---") && first_content(text.substr(start, pos - start))) {
            close(pos);
            start = pos;
            start_line = line_number;
        } else if (is_marker(line, "...")) {
            close(pos);
            start = next;
            start_line = line_number + 1;
        }
        pos = next;
    }
    close(text.size());
    return docs;
}

Node parse_document(const std::string& file, const DocumentText& doc) {
    Node tree = parse_yaml({file, doc.text, 0, doc.first_line}, "");
    if (tree.kind == Node::Kind::null && tree.text.empty()) {
        const std::size_t at = *first_content(doc.text);
        const std::string_view before = doc.text.substr(0, at);
        const std::size_t line_start = before.rfind('\n');
        tree.where = {file, doc.first_line + 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n')),
                      1 + static_cast<int>(at - (line_start == std::string_view::npos ? 0 : line_start + 1))};
        const std::string_view rest = doc.text.substr(at);
        tree.text = rest.substr(0, rest.find('\n'));
    }
    return tree;
}

}  // namespace phugoid::io
