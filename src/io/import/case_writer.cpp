#include <fmt/format.h>

#include <algorithm>
#include <cstddef>

#include "io/case_schema.hpp"
#include "io/import/import_case.hpp"

namespace phugoid::io::import {
namespace {

// A YAML scalar for the name: double-quoted when plain would be misread or is not ASCII.
std::string yaml_name(std::string_view name) {
    bool quote = name.empty() || name.front() == '-' || name.front() == ' ' || name.back() == ' ';
    for (const char ch : name) {
        const auto u = static_cast<unsigned char>(ch);
        if (ch == ':' || ch == '#' || ch == '"' || ch == '\'' || ch == '[' || ch == '{' || ch == ']' || ch == '}' ||
            ch == ',' || ch == '&' || ch == '*' || ch == '!' || ch == '|' || ch == '>' || ch == '%' || ch == '@' ||
            ch == '`' || u >= 0x80 || u < 0x20)
            quote = true;
    }
    if (!quote) return std::string(name);
    std::string out = "\"";
    const std::optional<std::size_t> bad = first_invalid_utf8(name);
    for (std::size_t i = 0; i < name.size(); ++i) {
        const char ch = name[i];
        const auto u = static_cast<unsigned char>(ch);
        if (ch == '"' || ch == '\\') {
            out += '\\';
            out += ch;
        } else if (u < 0x20 || u == 0x7f || (bad && u >= 0x80)) {
            out += fmt::format("\\x{:02X}", u);
        } else {
            out += ch;
        }
    }
    return out + "\"";
}

// The length of the well-formed UTF-8 sequence at s[i], or 0.
std::size_t utf8_length(std::string_view s, std::size_t i) {
    const auto at = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
    const unsigned char lead = at(0);
    if (lead < 0x80) return 1;
    std::size_t n = 0;
    unsigned char lo = 0x80, hi = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) n = 2;
    else if (lead >= 0xE0 && lead <= 0xEF) n = 3, lo = lead == 0xE0 ? 0xA0 : 0x80, hi = lead == 0xED ? 0x9F : 0xBF;
    else if (lead >= 0xF0 && lead <= 0xF4) n = 4, lo = lead == 0xF0 ? 0x90 : 0x80, hi = lead == 0xF4 ? 0x8F : 0xBF;
    else return 0;
    if (i + n > s.size() || at(1) < lo || at(1) > hi) return 0;
    for (std::size_t k = 2; k < n; ++k)
        if ((at(k) & 0xC0) != 0x80) return 0;
    return n;
}

// Text from a source made safe for the case file (which must be UTF-8) and a terminal: control
// characters and bytes that are not UTF-8 as \xNN; newlines kept.
std::string safe(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t n = utf8_length(s, i);
        const auto u = static_cast<unsigned char>(s[i]);
        if (n == 0 || (n == 1 && ((u < 0x20 && s[i] != '\n') || u == 0x7f))) {
            out += fmt::format("\\x{:02X}", u);
            ++i;
            continue;
        }
        out.append(s.substr(i, n));
        i += n;
    }
    return out;
}

std::string padded(std::string line, std::string_view comment) {
    if (line.size() < 38) line.resize(40, ' ');
    else line += "  ";
    return line + "# " + std::string(comment);
}

// A valid value of each key that can be required, for the placeholders' text.
std::string placeholder(std::string_view key) {
    if (key == "mass") return "1 kg";
    if (key == "pitch_inertia") return "1 kg m^2";
    if (key == "engine") return "subsonic_jet";
    if (key == "speed") return "10 m/s";
    if (key == "altitude") return "0 m";
    return "1";
}

}  // namespace

WrittenCase write_case(const ImportedCase& c, const WriteOptions& o, bool placeholders) {
    auto set_value = [&](std::string_view path) -> const std::string* {
        const std::string* found = nullptr;
        for (const auto& [key, value] : o.sets)
            if (key == path) found = &value;
        return found;
    };
    auto path_of = [](const CaseEntry& e) { return e.section + "." + e.key; };

    // The keys a --set replaces by its alternative (condition.mach for speed).
    auto replaced_by = [&](const CaseEntry& e) -> std::string {
        if (const auto alt = alternative_to(e.key)) {
            const std::string p = e.section + "." + std::string(*alt);
            if (set_value(p) != nullptr) return p;
        }
        return "";
    };

    std::vector<std::string> missing;
    for (const CaseEntry& e : c.entries)
        if (e.required && !e.value && set_value(path_of(e)) == nullptr && replaced_by(e).empty())
            missing.push_back(path_of(e));
    if (!missing.empty() && !o.partial && !placeholders)
        throw InputError({c.file, 0, 0}, "",
                         fmt::format("the case needs {}, which {} does not provide: give {} with --set KEY=VALUE (or "
                                     "--partial)",
                                     fmt::join(missing, ", "), c.format, missing.size() == 1 ? "it" : "them"));

    WrittenCase out;
    // A warning about keys stays with the keys no --set gives; `in_file`: each kept warning's flag.
    std::vector<bool> in_file;
    for (const ImportWarning& w : c.warnings) {
        std::vector<std::string> keys;
        for (const std::string& k : w.keys) {
            bool is_set = false;
            for (const CaseEntry& e : c.entries)
                if (e.key == k && set_value(path_of(e)) != nullptr) is_set = true;
            if (!is_set) keys.push_back(k);
        }
        if (!w.keys.empty() && keys.empty()) continue;
        std::string text = w.keys.empty() ? w.text : fmt::format("{}{}", fmt::join(keys, ", "), w.text);
        out.warnings.push_back(safe(text));
        in_file.push_back(w.in_file);
    }
    if (!missing.empty() && o.partial)
        out.warnings.push_back(fmt::format("the case is partial: {} not provided by {} (give --set KEY=VALUE; analyze "
                                           "fails until then)",
                                           fmt::join(missing, ", "), c.format));

    std::string& t = out.text;
    t += "# " + o.command_line + "\n";
    t += "# " + c.description + "\n";
    t += "# Every number cites its source (file:line); review the assumptions listed under \"warnings\".\n";
    {
        std::vector<std::string> lines;
        // The file repeats the warnings that belong to it (all but the ones about the files' pairing).
        for (std::size_t k = 0; k < in_file.size(); ++k)
            if (in_file[k]) lines.push_back(out.warnings[k]);
        if (!missing.empty() && o.partial) lines.push_back(out.warnings.back());
        if (!lines.empty()) {
            t += "# warnings:\n";
            for (const std::string& l : lines) t += "#   " + l + "\n";
        }
    }
    std::string name = o.name;
    if (name.empty())
        if (const std::string* v = set_value("name")) name = *v;
    if (name.empty()) name = c.name;
    if (name.empty()) name = c.file;
    t += "name: " + yaml_name(name) + "\n";

    for (const std::string_view section : {"aircraft", "condition"}) {
        t += std::string(section) + ":\n";
        for (const CaseEntry& e : c.entries) {
            if (e.section != section) continue;
            const std::string line = "  " + e.key + ": ";
            if (const std::string* v = set_value(path_of(e))) {
                const std::string from = e.value && !e.source.empty()
                                             ? fmt::format("from --set ({}: {})", c.format, e.source)
                                             : std::string("from --set");
                t += padded(line + *v, from) + "\n";
                continue;
            }
            if (const std::string by = replaced_by(e); !by.empty()) {
                if (e.value) t += fmt::format("  # {}: {}  (replaced by --set {})\n", e.key, *e.value, by);
                continue;
            }
            if (e.value) {
                t += padded(line + *e.value, e.comment) + "\n";
            } else if (e.required && placeholders) {
                t += line + placeholder(e.key) + "\n";
            } else {
                t += fmt::format("  # {}: {}\n", e.key, e.comment);
            }
        }
        // --set keys of this section that the layout does not have.
        for (const auto& [key, value] : o.sets) {
            if (!key.starts_with(std::string(section) + ".")) continue;
            const std::string k = key.substr(section.size() + 1);
            const auto& layout = layout_keys(section);
            if (std::find(layout.begin(), layout.end(), k) != layout.end()) continue;
            bool later = false;  // the last --set of a key wins
            for (const auto& [other, v2] : o.sets)
                if (&other > &key && other == key) later = true;
            if (!later) t += padded("  " + k + ": " + value, "from --set") + "\n";
        }
    }
    if (!c.not_used.empty()) {
        t += "# not used by phugoid's model (kept for reference):\n";
        for (const std::string& l : c.not_used) t += "#   " + l + "\n";
    }
    t = safe(t);
    return out;
}

}  // namespace phugoid::io::import
