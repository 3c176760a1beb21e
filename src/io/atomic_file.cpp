#include "io/atomic_file.hpp"

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/input_error.hpp"

namespace phugoid::io {
namespace {

// The temporary files a signal must remove: a fixed table, so the handler only reads memory that
// exists for the whole run (async-signal-safe: lock-free atomics, unlink, sigaction, raise).
constexpr int signal_slots = 16;
constexpr std::size_t max_temp_path = 4096;
enum SlotState : int { slot_free, slot_filling, slot_active };
struct TempSlot {
    std::atomic<int> state{slot_free};
    std::array<char, max_temp_path> path{};
};
std::array<TempSlot, signal_slots> temp_slots;
static_assert(std::atomic<int>::is_always_lock_free);

constexpr std::array<int, 3> cleanup_signals = {SIGINT, SIGTERM, SIGHUP};

extern "C" void remove_temp_files(int signal) {
    const int saved = errno;
    for (TempSlot& slot : temp_slots)
        if (slot.state.load(std::memory_order_acquire) == slot_active) ::unlink(slot.path.data());
    // The default disposition again, and the signal again: the exit status is the signal's.
    struct sigaction action {};
    action.sa_handler = SIG_DFL;
    sigemptyset(&action.sa_mask);
    ::sigaction(signal, &action, nullptr);
    errno = saved;
    ::raise(signal);
}

// Once per process: the handler for the signals that are not ignored (nohup's SIGHUP stays
// ignored) and have no handler of the program's own.
void install_handlers() {
    static std::once_flag once;
    std::call_once(once, [] {
        for (const int signal : cleanup_signals) {
            struct sigaction old {};
            if (::sigaction(signal, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
            struct sigaction action {};
            action.sa_handler = remove_temp_files;
            sigemptyset(&action.sa_mask);
            for (const int other : cleanup_signals) sigaddset(&action.sa_mask, other);
            ::sigaction(signal, &action, nullptr);
        }
    });
}

// The slot now holding path, or -1 when the table is full or the path too long (the file is then
// still written atomically, but an interrupted run leaves it behind).
int register_temp(const std::string& path) {
    if (path.size() >= max_temp_path) return -1;
    install_handlers();
    for (int i = 0; i < signal_slots; ++i) {
        TempSlot& slot = temp_slots[static_cast<std::size_t>(i)];
        int expected = slot_free;
        if (!slot.state.compare_exchange_strong(expected, slot_filling)) continue;
        std::memcpy(slot.path.data(), path.c_str(), path.size() + 1);
        slot.state.store(slot_active, std::memory_order_release);
        return i;
    }
    return -1;
}

void unregister_temp(int slot) {
    if (slot >= 0) temp_slots[static_cast<std::size_t>(slot)].state.store(slot_free, std::memory_order_release);
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
    struct stat target {};
    const bool exists = ::stat(path_.c_str(), &target) == 0;
    if (exists && !S_ISREG(target.st_mode)) {
        // Replacing a device or a FIFO by a renamed file would be wrong (and, as root, would
        // replace the device node).
        fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd_ < 0) fail(errno);
        return;
    }
    mode_ = 0666;
    if (exists) {
        mode_ = target.st_mode & 07777;
    } else {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        mode_ &= ~mask;
    }
    std::string name = path_ + ".tmp-XXXXXX";
    fd_ = ::mkstemp(name.data());
    if (fd_ < 0) fail(errno);
    temp_ = name;
    signal_slot_ = register_temp(temp_);
}

AtomicFile::~AtomicFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!temp_.empty()) ::unlink(temp_.c_str());
    unregister_temp(signal_slot_);
}

void AtomicFile::write(const char* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd_, data, size);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail(errno);
        }
        data += n;
        size -= static_cast<std::size_t>(n);
    }
}

void AtomicFile::commit(bool sync) {
    if (temp_.empty()) {
        if (::close(std::exchange(fd_, -1)) != 0) fail(errno);
        return;
    }
    // mkstemp creates the file 0600: give it the mode a new file would have, or the old file's.
    if (::fchmod(fd_, static_cast<mode_t>(mode_)) != 0) fail(errno);
    if (sync && ::fsync(fd_) != 0 && errno != EINVAL) fail(errno);
    if (::close(std::exchange(fd_, -1)) != 0) fail(errno);
    if (std::rename(temp_.c_str(), path_.c_str()) != 0) fail(errno);
    temp_.clear();
    unregister_temp(std::exchange(signal_slot_, -1));
}

void AtomicFile::fail(int error) const { throw IoError("cannot write " + path_ + ": " + system_error_text(error)); }

void write_file_atomically(const std::string& path, std::string_view text) {
    AtomicFile file(path);
    file.write(text.data(), text.size());
    file.commit(true);
}

}  // namespace phugoid::io
