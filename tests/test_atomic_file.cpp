// The one --output writer: temporary file beside the target, renamed on success; the old file's
// mode or the umask's; devices and FIFOs written in place; every failure reported.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/types.h>

#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid;
using phugoid::test::empty_test_scratch_dir;
namespace fs = std::filesystem;

std::string contents(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::size_t entries(const fs::path& dir) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
    return n;
}

mode_t mode_of(const fs::path& file) {
    struct stat st {};
    EXPECT_EQ(::stat(file.c_str(), &st), 0);
    return st.st_mode & 07777;
}

TEST(AtomicFile, ReplacesTheFileAndKeepsItsMode) {
    const fs::path dir = empty_test_scratch_dir();
    const fs::path file = dir / "out.csv";
    std::ofstream(file) << "previous\n";
    ASSERT_EQ(::chmod(file.c_str(), 0640), 0);
    io::write_file_atomically(file.string(), "a,b\n1,2\n");
    EXPECT_EQ(contents(file), "a,b\n1,2\n");
    EXPECT_EQ(mode_of(file), 0640u);
    EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, NewFileGetsTheUmasksMode) {
    const fs::path dir = empty_test_scratch_dir();
    const mode_t old = ::umask(027);
    io::write_file_atomically((dir / "new.csv").string(), "x\n");
    ::umask(old);
    EXPECT_EQ(mode_of(dir / "new.csv"), 0640u);  // 0666 & ~027, not mkstemp's 0600
}

TEST(AtomicFile, TemporaryFileBesideTheTargetUntilCommitted) {
    const fs::path dir = empty_test_scratch_dir();
    const fs::path file = dir / "out.csv";
    std::ofstream(file) << "previous\n";
    {
        io::AtomicFile f(file.string());
        ASSERT_FALSE(f.temp_path().empty());
        EXPECT_EQ(fs::path(f.temp_path()).parent_path(), dir);
        f.write("partial", 7);
        EXPECT_EQ(contents(file), "previous\n");
        EXPECT_EQ(entries(dir), 2u);
    }  // destroyed without commit: a failed run
    EXPECT_EQ(contents(file), "previous\n");
    EXPECT_EQ(entries(dir), 1u);
    {
        io::AtomicFile f(file.string());
        f.write("whole\n", 6);
        f.commit(false);
        EXPECT_TRUE(f.temp_path().empty());
    }
    EXPECT_EQ(contents(file), "whole\n");
    EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, FifoIsWrittenInPlace) {
    const fs::path dir = empty_test_scratch_dir();
    const fs::path fifo = dir / "pipe";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::string received;
    std::thread reader([&] { received = contents(fifo); });
    io::write_file_atomically(fifo.string(), "through the pipe\n");
    reader.join();
    EXPECT_EQ(received, "through the pipe\n");
    EXPECT_TRUE(fs::is_fifo(fifo));
    EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, DevicesAreWrittenInPlaceAndAFullDiskIsReported) {
    // Regression guard: renaming a temporary file over /dev/null (as root) would replace the device.
    io::write_file_atomically("/dev/null", "nothing\n");
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
    if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
    try {
        io::AtomicFile f("/dev/full");
        EXPECT_TRUE(f.temp_path().empty());
        f.write("x\n", 2);
        f.commit(true);
        ADD_FAILURE() << "no error writing /dev/full";
    } catch (const io::IoError& e) {
        EXPECT_EQ(std::string(e.what()), std::string("cannot write /dev/full: ") + std::strerror(ENOSPC));
    }
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(AtomicFile, UnwritableDirectoryIsReported) {
    try {
        io::write_file_atomically("/nonexistent-dir/out.csv", "x\n");
        ADD_FAILURE() << "no error";
    } catch (const io::IoError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write /nonexistent-dir/out.csv: " + std::string(std::strerror(ENOENT)));
    }
}

}  // namespace
