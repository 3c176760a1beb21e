// The one way phugoid writes an --output file: into a temporary file beside the target, renamed
// over it only once complete, so a failed or interrupted run leaves the previous file as it was.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace phugoid::io {

// A file being written. The new file gets the old file's mode, or the umask's for a new file.
// Something that is not a regular file (/dev/null, /dev/full, a FIFO) is written in place, never
// replaced. While a temporary file exists, SIGINT, SIGTERM and SIGHUP remove it before the process
// ends with the signal. Every failure (a full disk included) throws io::IoError naming the path.
class AtomicFile {
public:
    explicit AtomicFile(std::string path);
    // Without commit(), the temporary file is removed and the target left as it was.
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    void write(const char* data, std::size_t size);
    // Closes the file and renames it over the target; `sync` first flushes it to the disk
    // (fsync), for a crash of the machine as well as of the run.
    void commit(bool sync);

    // The temporary file's name; empty when the target is written in place.
    const std::string& temp_path() const { return temp_; }

private:
    [[noreturn]] void fail(int error) const;
    std::string path_;
    std::string temp_;  // empty: written in place
    int fd_ = -1;
    unsigned mode_ = 0644;
    int signal_slot_ = -1;  // the entry of the temporary file in the signal handler's table
};

// Writes all of text to path through an AtomicFile, with fsync.
void write_file_atomically(const std::string& path, std::string_view text);

}  // namespace phugoid::io
