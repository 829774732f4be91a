#include "io/AtomicFile.h"
#include "util/Text.h"

#include <QCoreApplication>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace ib {

namespace {
struct AtomicFileText {
    Q_DECLARE_TR_FUNCTIONS(AtomicFile)
};

Status writeBytes(const std::filesystem::path &path, const unsigned char *data, size_t size)
{
    const std::filesystem::path tmp = temporarySiblingFor(path);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        return Status::failure(toStd(AtomicFileText::tr("Cannot write %1: %2")
                                         .arg(displayPath(path), QString::fromLocal8Bit(std::strerror(errno)))));
    }
    size_t written = 0;
    while (written < size) {
        const ssize_t n = ::write(fd, data + written, size - written);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            const int err = errno;
            ::close(fd);
            ::unlink(tmp.c_str());
            return Status::failure(toStd(AtomicFileText::tr("Cannot write %1: %2")
                                             .arg(displayPath(path), QString::fromLocal8Bit(std::strerror(err)))));
        }
        written += size_t(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        return Status::failure(toStd(AtomicFileText::tr("Cannot write %1: %2")
                                         .arg(displayPath(path), QString::fromLocal8Bit(std::strerror(err)))));
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        return Status::failure(toStd(AtomicFileText::tr("Cannot replace %1: %2")
                                         .arg(displayPath(path), QString::fromLocal8Bit(std::strerror(err)))));
    }
    return Status::success();
}
} // namespace

std::filesystem::path temporarySiblingFor(const std::filesystem::path &path)
{
    std::filesystem::path tmp = path;
    tmp += ".part";
    return tmp;
}

Status writeFileAtomic(const std::filesystem::path &path, const std::vector<unsigned char> &bytes)
{
    return writeBytes(path, bytes.data(), bytes.size());
}

Status writeFileAtomic(const std::filesystem::path &path, const std::string &bytes)
{
    return writeBytes(path, reinterpret_cast<const unsigned char *>(bytes.data()), bytes.size());
}

Result<std::vector<unsigned char>> readFileBytes(const std::filesystem::path &path)
{
    FILE *f = std::fopen(path.c_str(), "rb");
    if (!f) {
        return Status::badInput(toStd(AtomicFileText::tr("Cannot open %1: %2")
                                          .arg(displayPath(path), QString::fromLocal8Bit(std::strerror(errno)))));
    }
    std::vector<unsigned char> bytes;
    unsigned char buffer[1 << 16];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0)
        bytes.insert(bytes.end(), buffer, buffer + n);
    const bool failed = std::ferror(f);
    std::fclose(f);
    if (failed)
        return Status::badInput(toStd(AtomicFileText::tr("Cannot read %1").arg(displayPath(path))));
    return bytes;
}

} // namespace ib
