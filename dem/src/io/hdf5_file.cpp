#include "sinterbed/dem/io/hdf5_file.hpp"

#include <fmt/core.h>

#include <cerrno>
#include <cstring>
#include <memory>

#include <fcntl.h>
#include <sys/mman.h>
#include <libgen.h>
#include <unistd.h>

#include "hdf5_detail.hpp"

namespace sinterbed::dem {
using namespace hdf5_detail;

void writeFileReplacing(const std::string& path, const void* data, std::size_t size)
{
    const std::string tmp = path + ".tmp";
    auto fail = [&](const char* what, int err, int fd) {
        if (fd >= 0) ::close(fd);
        ::unlink(tmp.c_str());
        throw DemError(fmt::format("cannot write {}: {} {} failed: {} (errno {}); {} is left as it was", path, what,
                                   tmp, std::strerror(err), err, path));
    };
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) fail("creating", errno, -1);
    const char* p = static_cast<const char*>(data);
    std::size_t left = size;
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) fail("writing", errno, fd);
        if (n == 0) fail("writing", EIO, fd);
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    // The data must be on the disk before the rename makes it the file (a crash between
    // the two must not leave an empty PATH behind).
    if (::fsync(fd) != 0) fail("flushing", errno, fd);
    if (::close(fd) != 0) fail("closing", errno, -1);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("renaming", errno, -1);
    std::string dir = path;
    const int dfd = ::open(::dirname(dir.data()), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) { // the rename itself made durable; a failure here loses nothing written
        ::fsync(dfd);
        ::close(dfd);
    }
}

// The file's bytes, allocated through HDF5's file image callbacks: the core driver keeps the
// whole file in one buffer, and at its close hands over the finished file instead of freeing
// it, so close() writes it without a copy. The buffer is mapped memory, grown with mremap:
// no growth step copies it or leaves an old copy behind in the heap.
struct H5File::MemoryImage {
    struct Block {
        void* data;
        std::size_t size;
    };
    std::vector<Block> blocks; ///< what HDF5 holds (one buffer in practice)
    bool keepAtClose = false;  ///< set by close(): the buffer HDF5 frees at its close is kept
    Block kept{nullptr, 0};

    ~MemoryImage()
    {
        for (const Block& b : blocks) ::munmap(b.data, b.size);
        if (kept.data) ::munmap(kept.data, kept.size);
    }
    static std::size_t mapped(std::size_t size) { return std::max<std::size_t>(1, size); }
    Block* find(void* p)
    {
        for (Block& b : blocks)
            if (b.data == p) return &b;
        return nullptr;
    }
    static void* allocate(std::size_t size, H5FD_file_image_op_t, void* udata)
    {
        auto* m = static_cast<MemoryImage*>(udata);
        void* p = ::mmap(nullptr, mapped(size), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED) return nullptr;
        m->blocks.push_back({p, mapped(size)});
        return p;
    }
    static void* copy(void* dest, const void* src, std::size_t size, H5FD_file_image_op_t, void*)
    {
        return std::memcpy(dest, src, size);
    }
    static void* resize(void* ptr, std::size_t size, H5FD_file_image_op_t op, void* udata)
    {
        auto* m = static_cast<MemoryImage*>(udata);
        if (!ptr) return allocate(size, op, udata);
        Block* b = m->find(ptr);
        if (!b) return nullptr;
        void* p = ::mremap(b->data, b->size, mapped(size), MREMAP_MAYMOVE);
        if (p == MAP_FAILED) return nullptr;
        *b = {p, mapped(size)};
        return p;
    }
    static herr_t release(void* ptr, H5FD_file_image_op_t op, void* udata)
    {
        auto* m = static_cast<MemoryImage*>(udata);
        Block* b = m->find(ptr);
        if (!b) return ptr ? -1 : 0;
        const Block block = *b;
        m->blocks.erase(m->blocks.begin() + (b - m->blocks.data()));
        if (op == H5FD_FILE_IMAGE_OP_FILE_CLOSE && m->keepAtClose && !m->kept.data) m->kept = block;
        else ::munmap(block.data, block.size);
        return 0;
    }
    static void* share(void* udata) { return udata; }
    static herr_t unshare(void*) { return 0; }
};

namespace {
// The length of a finished HDF5 file image: its superblock's end-of-file address (HDF5 file
// format specification, section II.A; versions 0 and 1 store it after the base and free-space
// addresses, versions 2 and 3 after the base and superblock-extension addresses). The core
// driver's buffer is longer, grown in whole increments. 0 when the image has no superblock.
std::size_t imageLength(const unsigned char* d, std::size_t size)
{
    static const unsigned char signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
    if (size < 48 || std::memcmp(d, signature, 8) != 0) return 0;
    const unsigned version = d[8];
    const std::size_t offsetSize = version <= 1 ? d[13] : d[9];
    const std::size_t at = version == 0 ? 24 : version == 1 ? 28 : 12; // the base address
    if (version > 3 || offsetSize < 2 || offsetSize > 8 || at + 4 * offsetSize > size) return 0;
    auto address = [&](std::size_t k) {
        std::uint64_t a = 0;
        for (std::size_t b = 0; b < offsetSize; ++b) a |= std::uint64_t(d[at + k * offsetSize + b]) << (8 * b);
        return a;
    };
    const std::uint64_t end = address(0) + address(2); // base + end-of-file address
    return end <= size ? static_cast<std::size_t>(end) : 0;
}

// The file is grown in steps of this many bytes in memory (each step an mremap, which moves
// no data; the core driver zero-fills the new part of a step).
constexpr std::size_t kMemoryIncrement = std::size_t(1) << 20;
} // namespace

H5File::H5File(hid_t id, std::string path, std::unique_ptr<MemoryImage> image)
    : id_(id), path_(std::move(path)), image_(std::move(image))
{
}

H5File::H5File(H5File&& o) noexcept
    : id_(o.id_), path_(std::move(o.path_)), image_(std::move(o.image_)), layout_(o.layout_)
{
    o.id_ = -1;
}

H5File H5File::inMemory(const std::string& path, Layout layout, bool create)
{
    silence();
    auto image = std::make_unique<MemoryImage>();
    const Handle fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
    H5FD_file_image_callbacks_t cb{&MemoryImage::allocate, &MemoryImage::copy, &MemoryImage::resize,
                                   &MemoryImage::release, &MemoryImage::share, &MemoryImage::unshare, image.get()};
    if (fapl.id < 0 || H5Pset_fapl_core(fapl.id, kMemoryIncrement, 0) < 0 ||
        H5Pset_file_image_callbacks(fapl.id, &cb) < 0 ||
        (layout == Layout::Checked && H5Pset_libver_bounds(fapl.id, H5F_LIBVER_V18, H5F_LIBVER_V18) < 0))
        throw DemError(fmt::format("{}: HDF5 cannot set up the file in memory", path));
    const hid_t id = create ? H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id)
                            : H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.id);
    if (id < 0)
        throw DemError(create ? fmt::format("cannot create HDF5 file {} (in memory)", path)
                              : fmt::format("cannot open HDF5 file {} for writing (truncated or corrupted)", path));
    H5File f(id, path, std::move(image));
    f.layout_ = layout;
    return f;
}

H5File H5File::create(const std::string& path, Layout layout) { return inMemory(path, layout, true); }

H5File H5File::open(const std::string& path)
{
    silence();
    if (H5Fis_hdf5(path.c_str()) <= 0)
        throw DemError(fmt::format("{} is not a readable HDF5 file (missing, truncated or corrupted)", path));
    const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0) throw DemError(fmt::format("cannot open HDF5 file {} (truncated or corrupted)", path));
    return H5File(id, path, nullptr);
}

H5File H5File::openForUpdate(const std::string& path)
{
    silence();
    if (H5Fis_hdf5(path.c_str()) <= 0)
        throw DemError(fmt::format("{} is not a readable HDF5 file (missing, truncated or corrupted)", path));
    if (::access(path.c_str(), W_OK) != 0)
        throw DemError(fmt::format("{} cannot be updated: {}", path, std::strerror(errno)));
    return inMemory(path, Layout::Shared, false);
}

H5File::~H5File()
{
    if (id_ >= 0) H5Fclose(id_); // a file in memory is discarded: nothing is written
}

void H5File::close()
{
    if (id_ < 0) return;
    const hid_t id = id_;
    id_ = -1;
    if (!image_) {
        H5Fclose(id);
        return;
    }
    image_->keepAtClose = true;
    const bool closed = H5Fclose(id) >= 0; // in memory: no disk to fail on
    const auto& kept = image_->kept;
    const std::size_t length =
        closed && kept.data ? imageLength(static_cast<const unsigned char*>(kept.data), kept.size) : 0;
    if (length == 0) throw DemError(fmt::format("cannot write {}: HDF5 did not finish the file in memory", path_));
    writeFileReplacing(path_, kept.data, length);
}

void H5File::group(const std::string& name)
{
    Handle g{H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
    if (g.id < 0) throw DemError(fmt::format("{}: cannot create group {}", path_, name));
}

bool H5File::exists(const std::string& name) const { return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0; }

std::vector<std::string> H5File::members(const std::string& group) const
{
    Handle g{exists(group) ? H5Gopen2(id_, group.c_str(), H5P_DEFAULT) : -1, H5Gclose};
    H5G_info_t info;
    if (g.id < 0 || H5Gget_info(g.id, &info) < 0) throw DemError(fmt::format("{}: group {} is missing", path_, group));
    std::vector<std::string> names;
    for (hsize_t k = 0; k < info.nlinks; ++k) {
        const ssize_t n = H5Lget_name_by_idx(g.id, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
        if (n < 0) throw DemError(fmt::format("{}: the members of {} cannot be read", path_, group));
        std::string name(static_cast<std::size_t>(n) + 1, '\0');
        H5Lget_name_by_idx(g.id, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(), H5P_DEFAULT);
        name.resize(static_cast<std::size_t>(n));
        names.push_back(std::move(name));
    }
    return names;
}

bool H5File::hasAttr(const std::string& obj, const std::string& name) const
{
    return H5Aexists_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

void H5File::remove(const std::string& name)
{
    if (exists(name) && H5Ldelete(id_, name.c_str(), H5P_DEFAULT) < 0)
        throw DemError(fmt::format("{}: cannot delete {}", path_, name));
}

void H5File::removeAttr(const std::string& obj, const std::string& name)
{
    if (hasAttr(obj, name) && H5Adelete_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT) < 0)
        throw DemError(fmt::format("{}: cannot delete attribute {}:{}", path_, obj, name));
}

} // namespace sinterbed::dem
