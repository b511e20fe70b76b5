// io/AtomicFile.h: a set of files lands whole or not at all. A rename that fails half-way (the
// last target is a directory) leaves every earlier target as it was (its old bytes, or absent),
// and no temporary file behind; a file that cannot even be written (no such folder) commits none.

#include "io/AtomicFile.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace apsida::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
    const fs::path p =
        fs::temp_directory_path() / ("apsida-atomic-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void write(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

std::size_t entries(const fs::path& dir) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir))
        ++n;
    return n;
}

TEST(AtomicFileSet, EveryFileLands) {
    const fs::path dir = scratch("all");
    write(dir / "a.txt", "old a");
    AtomicFileSet set;
    set.add((dir / "a.txt").string(), "new a");
    set.add((dir / "b.txt").string(), "new b");
    set.commit();
    EXPECT_EQ(read(dir / "a.txt"), "new a");
    EXPECT_EQ(read(dir / "b.txt"), "new b");
    EXPECT_EQ(entries(dir), 2U) << "a temporary or backup file was left";
    fs::remove_all(dir);
}

TEST(AtomicFileSet, AFailedRenamePutsEveryTargetBack) {
    const fs::path dir = scratch("rollback");
    write(dir / "a.txt", "old a");
    fs::create_directories(dir / "c.txt" / "inside");  // a directory: the rename over it fails
    AtomicFileSet set;
    set.add((dir / "a.txt").string(), "new a");
    set.add((dir / "b.txt").string(), "new b");
    set.add((dir / "c.txt").string(), "new c");
    EXPECT_THROW(set.commit(), std::runtime_error);
    EXPECT_EQ(read(dir / "a.txt"), "old a");
    EXPECT_FALSE(fs::exists(dir / "b.txt"));
    EXPECT_TRUE(fs::is_directory(dir / "c.txt"));
    EXPECT_EQ(entries(dir), 2U) << "a temporary or backup file was left";
    fs::remove_all(dir);
}

TEST(AtomicFileSet, AFileThatCannotBeWrittenCommitsNone) {
    const fs::path dir = scratch("unwritable");
    {
        AtomicFileSet set;
        set.add((dir / "a.txt").string(), "new a");
        EXPECT_THROW(set.add((dir / "no-such-folder" / "b.txt").string(), "new b"),
                     std::runtime_error);
    }  // destroyed without commit
    EXPECT_EQ(entries(dir), 0U);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace apsida::io
