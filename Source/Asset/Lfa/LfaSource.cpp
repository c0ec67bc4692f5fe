#include "Asset/Lfa/LfaSource.hpp"

#include "Core/Error.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace lf::lfa {

namespace {

class FileSource final : public ByteSource {
public:
    FileSource(int descriptor, std::uint64_t size, std::string name)
        : descriptor_(descriptor), size_(size), name_(std::move(name)) {}
    ~FileSource() override { ::close(descriptor_); }
    FileSource(const FileSource&) = delete;
    FileSource& operator=(const FileSource&) = delete;

    std::uint64_t size() const override { return size_; }

    void read(std::uint64_t offset, std::span<std::uint8_t> out, const std::string& what) const override {
        if (offset > size_ || out.size() > size_ - offset) {
            fail(Errc::BadAsset, name_, ": ", what, " (offset ", offset, ", ", out.size(),
                 " bytes) lies outside the file of ", size_, " bytes");
        }
        std::size_t done = 0;
        while (done < out.size()) {
            const ssize_t got =
                ::pread(descriptor_, out.data() + done, out.size() - done, off_t(offset + done));
            if (got < 0 && errno == EINTR) {
                continue;
            }
            if (got <= 0) {
                fail(Errc::BadAsset, name_, ": cannot read ", what, ": ",
                     got < 0 ? std::strerror(errno) : "the file got shorter");
            }
            done += std::size_t(got);
        }
    }

private:
    int descriptor_;
    std::uint64_t size_;
    std::string name_;
};

class MemorySource final : public ByteSource {
public:
    explicit MemorySource(std::vector<std::uint8_t> bytes) : bytes_(std::move(bytes)) {}
    std::uint64_t size() const override { return bytes_.size(); }
    void read(std::uint64_t offset, std::span<std::uint8_t> out, const std::string& what) const override {
        if (offset > bytes_.size() || out.size() > bytes_.size() - offset) {
            fail(Errc::BadAsset, what, " (offset ", offset, ", ", out.size(), " bytes) lies outside the ",
                 bytes_.size(), " bytes given");
        }
        std::copy_n(bytes_.begin() + std::ptrdiff_t(offset), out.size(), out.begin());
    }

private:
    std::vector<std::uint8_t> bytes_;
};

} // namespace

std::unique_ptr<ByteSource> openFileSource(const std::filesystem::path& path) {
    const std::string name = path.string();
    std::error_code error;
    if (!std::filesystem::exists(path, error)) {
        fail(Errc::BadAsset, "cannot read ", name, ": the file does not exist");
    }
    if (!std::filesystem::is_regular_file(path, error)) {
        fail(Errc::BadAsset, "cannot read ", name, ": it is not a regular file");
    }
    const int descriptor = ::open(name.c_str(), O_RDONLY | O_CLOEXEC);
    if (descriptor < 0) {
        fail(Errc::BadAsset, "cannot read ", name, ": ", std::strerror(errno));
    }
    struct stat info {};
    if (::fstat(descriptor, &info) != 0) {
        const int code = errno;
        ::close(descriptor);
        fail(Errc::BadAsset, "cannot read ", name, ": ", std::strerror(code));
    }
    return std::make_unique<FileSource>(descriptor, std::uint64_t(info.st_size), name);
}

std::unique_ptr<ByteSource> memorySource(std::vector<std::uint8_t> bytes) {
    return std::make_unique<MemorySource>(std::move(bytes));
}

} // namespace lf::lfa
