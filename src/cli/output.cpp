#include "cli/output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include "io/input_error.hpp"

namespace phugoid::cli {
namespace {

bool ends_with(std::string_view s, std::string_view suffix) {
    return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

std::string errno_text() { return std::strerror(errno); }

// POSIX calls rather than std::ofstream: a failed write, close or rename must be detected and
// reported, and a temporary file must be created exclusively (mkstemp) beside the target.
void write_atomically(const std::string& text, const std::string& path) {
    std::string temp = path + ".tmp-XXXXXX";
    std::vector<char> name(temp.begin(), temp.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0) throw io::IoError("cannot write " + path + ": " + errno_text());
    temp = name.data();
    auto fail = [&](const std::string& what) {
        const std::string reason = errno_text();
        ::close(fd);
        ::unlink(temp.c_str());
        throw io::IoError("cannot write " + path + ": " + what + reason);
    };
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail("");
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fchmod(fd, 0644) != 0) fail("");
    if (::fsync(fd) != 0 && errno != EINVAL) fail("");
    if (::close(fd) != 0) {
        const std::string reason = errno_text();
        ::unlink(temp.c_str());
        throw io::IoError("cannot write " + path + ": " + reason);
    }
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        const std::string reason = errno_text();
        ::unlink(temp.c_str());
        throw io::IoError("cannot write " + path + ": " + reason);
    }
}

}  // namespace

void add_output_options(CLI::App& command, OutputOptions& options) {
    command.add_option("--format", options.format,
                       "table, csv or json (default: a table on a terminal, CSV when piped or redirected, "
                       "or as the --output file's extension says)")
        ->check(CLI::IsMember({"table", "csv", "json"}));
    command.add_option("-o,--output", options.path,
                       "write to this file instead of standard output; written atomically (a failed run "
                       "leaves no partial file)");
}

Format resolve_format(const OutputOptions& o, bool stdout_is_terminal) {
    if (o.format == "table") return Format::table;
    if (o.format == "csv") return Format::csv;
    if (o.format == "json") return Format::json;
    if (ends_with(o.path, ".csv")) return Format::csv;
    if (ends_with(o.path, ".json")) return Format::json;
    if (!o.path.empty()) return Format::table;
    return stdout_is_terminal ? Format::table : Format::csv;
}

double option_quantity(const std::string& option, const std::string& text, io::Dimension d) {
    const io::QuantityResult r = io::parse_quantity(text, d);
    if (!r.quantity) throw io::InputError({option, 0, 0}, "", r.error);
    return r.quantity->value_si;
}

void write_output(const std::string& text, const OutputOptions& o, std::ostream& out) {
    if (!o.path.empty()) {
        write_atomically(text, o.path);
        return;
    }
    out << text;
    out.flush();
    if (!out) throw io::IoError("cannot write to standard output");
}

}  // namespace phugoid::cli
