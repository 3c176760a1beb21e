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

[[noreturn]] void fail_write(const std::string& path, int error) {
    throw io::IoError("cannot write " + path + ": " + std::strerror(error));
}

// Writes all of text to fd, or returns the errno of the failure.
int write_all(int fd, const std::string& text) {
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        written += static_cast<std::size_t>(n);
    }
    return 0;
}

// Something that is not a regular file (/dev/stdout, a FIFO, /dev/full) is written in place:
// replacing it by a renamed file would be wrong (and, as root, would replace the device node).
void write_in_place(const std::string& text, const std::string& path) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) fail_write(path, errno);
    const int error = write_all(fd, text);
    if (::close(fd) != 0 && error == 0) fail_write(path, errno);
    if (error != 0) fail_write(path, error);
}

// POSIX calls rather than std::ofstream: a failed write, close or rename must be detected and
// reported, and the temporary file must be created exclusively (mkstemp) beside the target, so the
// rename is atomic and a failed run leaves the previous file as it was.
void write_atomically(const std::string& text, const std::string& path) {
    struct stat target {};
    const bool exists = ::stat(path.c_str(), &target) == 0;
    if (exists && !S_ISREG(target.st_mode)) {
        write_in_place(text, path);
        return;
    }
    std::string temp = path + ".tmp-XXXXXX";
    std::vector<char> name(temp.begin(), temp.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0) fail_write(path, errno);
    temp = name.data();
    auto fail = [&](int error) {
        ::close(fd);
        ::unlink(temp.c_str());
        fail_write(path, error);
    };
    if (const int error = write_all(fd, text); error != 0) fail(error);
    // mkstemp creates the file 0600: give it the mode a new file would have, or the old file's.
    mode_t mode = 0666;
    if (exists) {
        mode = target.st_mode & 07777;
    } else {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        mode &= ~mask;
    }
    if (::fchmod(fd, mode) != 0) fail(errno);
    if (::fsync(fd) != 0 && errno != EINVAL) fail(errno);
    if (::close(fd) != 0) {
        const int error = errno;
        ::unlink(temp.c_str());
        fail_write(path, error);
    }
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        const int error = errno;
        ::unlink(temp.c_str());
        fail_write(path, error);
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
    errno = 0;
    out << text;
    out.flush();
    if (!out) {
        const int error = errno;
        throw io::IoError(std::string("cannot write to standard output") + (error != 0 ? ": " + std::string(std::strerror(error)) : ""));
    }
}

}  // namespace phugoid::cli
