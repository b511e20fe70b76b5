#include "AtomicFile.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace apsida::io {

namespace {

std::string temporaryName(const std::string& target) {
    static std::atomic<unsigned> counter{0};
    return target + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

[[noreturn]] void fail(const std::string& path, const char* what, int error) {
    throw std::runtime_error(path + ": " + what + ": " + std::strerror(error));
}

}  // namespace

AtomicFileSet::~AtomicFileSet() {
    for (const Staged& s : staged_)
        std::remove(s.temporary.c_str());
}

void AtomicFileSet::add(const std::string& path, std::string_view content) {
    const std::string tmp = temporaryName(path);
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (f == nullptr)
        fail(path, "cannot write", errno);
    staged_.push_back({path, tmp});
    const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size() &&
                         std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
    const int error = errno;
    if (std::fclose(f) != 0 || !written)
        fail(path, "cannot write", written ? errno : error);
}

void AtomicFileSet::commit() {
    for (std::size_t i = 0; i < staged_.size(); ++i) {
        if (std::rename(staged_[i].temporary.c_str(), staged_[i].target.c_str()) != 0) {
            const int error = errno;
            staged_.erase(staged_.begin(), staged_.begin() + static_cast<std::ptrdiff_t>(i));
            fail(staged_.front().target, "cannot replace", error);
        }
    }
    staged_.clear();
}

void writeFileAtomically(const std::string& path, std::string_view content) {
    AtomicFileSet set;
    set.add(path, content);
    set.commit();
}

}  // namespace apsida::io
