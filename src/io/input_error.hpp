// An error in what the user gave us (a file, a --set, a command-line value), located precisely.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace phugoid::io {

// Where an input value came from. Lines and columns are 1-based (yaml-cpp's Mark is 0-based).
struct Location {
    std::string file;  // a path, "<stdin>" or "--set"
    int line = 0;      // 0 when unknown
    int column = 0;
};

// Formats as "file:line:col: key.path: message", e.g.
// "mirage.yaml:4:14: aircraft.wing_area: expected an area such as \"36 m^2\", got \"-36 m^2\" (must be > 0)".
class InputError : public std::runtime_error {
public:
    InputError(Location where, std::string key_path, std::string message);

    const Location& where() const noexcept { return where_; }
    const std::string& key_path() const noexcept { return key_path_; }
    const std::string& message() const noexcept { return message_; }

private:
    Location where_;
    std::string key_path_;
    std::string message_;
};

// `text` made safe to print in a message: control characters and invalid UTF-8 escaped (\xNN) and
// cut to about 80 characters, so that garbage input cannot garble the terminal.
std::string printable(std::string_view text);
// The same in double quotes, with quotes and backslashes escaped: got "-36 m^2".
std::string in_quotes(std::string_view text);

// "; did you mean \"name\"?" for the name closest to `word` (Levenshtein distance, ignoring
// case) when it is close enough to be a likely typo, else empty.
std::string did_you_mean(std::string_view word, const std::vector<std::string_view>& names);

// The offset of the first byte that is not part of well-formed UTF-8, if any.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

// A failure to read or write a file (exit code 1), as opposed to bad content (exit code 2).
class IoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The C library's text of an errno value ("No such file or directory"), in English and ASCII
// whatever the locale: error messages do not change with the language. strerror would follow
// LANGUAGE=pt_BR, which the Portuguese report sets, and glibc would spell its Portuguese in the
// "C" character set of a process that never calls setlocale: "Arquivo ou diret?rio inexistente".
std::string system_error_text(int error);

}  // namespace phugoid::io
