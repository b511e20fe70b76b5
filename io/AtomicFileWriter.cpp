#include "AtomicFileWriter.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace apsida::io {

namespace {
constexpr std::size_t kBufferSize = std::size_t{1} << 20;
}

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
    const std::filesystem::path target(path_);
    std::filesystem::path dir = target.parent_path();
    if (dir.empty())
        dir = ".";
    std::string base(".");  // built by appending: GCC 12 warns falsely on the '+' chain
    base.append(target.filename().string());
    base.append(".tmp-XXXXXX");
    const std::string pattern = (dir / base).string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    fd_ = ::mkstemp(name.data());
    if (fd_ < 0)
        throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
    tempPath_ = name.data();
    ::fchmod(fd_, 0644);  // mkstemp makes 0600; a log is for everyone to read
    buffer_.reserve(kBufferSize);
}

AtomicFileWriter::~AtomicFileWriter() {
    if (!committed_)
        discard();
}

void AtomicFileWriter::discard() noexcept {
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
    if (!tempPath_.empty()) {
        ::unlink(tempPath_.c_str());
        tempPath_.clear();
    }
}

void AtomicFileWriter::fail(const std::string& what) {
    const std::string reason = std::strerror(errno);
    discard();
    throw std::runtime_error(path_ + ": cannot write: " + what + ": " + reason);
}

void AtomicFileWriter::write(std::string_view bytes) {
    if (fd_ < 0)
        throw std::logic_error(path_ + ": write after commit or failure");
    if (buffer_.size() + bytes.size() > kBufferSize)
        flushBuffer();
    if (bytes.size() >= kBufferSize) {
        buffer_.assign(bytes);
        flushBuffer();
        return;
    }
    buffer_.append(bytes);
}

void AtomicFileWriter::flushBuffer() {
    const char* p = buffer_.data();
    std::size_t left = buffer_.size();
    while (left > 0) {
        const ssize_t n = ::write(fd_, p, left);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            fail("write");
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    buffer_.clear();
}

void AtomicFileWriter::finish() {
    if (finished_)
        return;
    if (fd_ < 0)
        throw std::logic_error(path_ + ": finish after commit or failure");
    flushBuffer();
    if (::fsync(fd_) != 0)
        fail("fsync");
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0)
        fail("close");
    finished_ = true;
}

void AtomicFileWriter::commit() {
    if (committed_)
        throw std::logic_error(path_ + ": commit after commit");
    finish();
    if (std::rename(tempPath_.c_str(), path_.c_str()) != 0)
        fail("rename");
    committed_ = true;
    tempPath_.clear();
}

}  // namespace apsida::io
