// Minimal RAII wrapper over the HDF5 C API: datasets of doubles and integers,
// scalar and string attributes. Every failure becomes a DemError naming the
// file and the object, never a half-read value.
#pragma once
#include "sinterbed/dem/types.hpp"

#include <hdf5.h>

#include <string>
#include <vector>

namespace sinterbed::dem {

class H5File {
public:
    static H5File create(const std::string& path);
    static H5File open(const std::string& path);
    /// Read and write an existing file.
    static H5File openForUpdate(const std::string& path);
    H5File(H5File&& o) noexcept : id_(o.id_), path_(std::move(o.path_)) { o.id_ = -1; }
    ~H5File();
    /// Flush and close, throwing DemError when either fails (a full disk): a file
    /// about to be renamed over another must be closed this way, since the
    /// destructor cannot report a failed close.
    void close();

    void group(const std::string& name);
    template <class T>
    void write(const std::string& name, const std::vector<T>& data, std::size_t cols = 1);
    template <class T>
    std::vector<T> read(const std::string& name, std::size_t cols = 1) const;
    bool exists(const std::string& name) const;
    bool hasAttr(const std::string& obj, const std::string& name) const;
    /// Delete a dataset or group, or an attribute; nothing when it is absent.
    void remove(const std::string& name);
    void removeAttr(const std::string& obj, const std::string& name);

    void attr(const std::string& obj, const std::string& name, double v);
    void attr(const std::string& obj, const std::string& name, std::uint64_t v);
    void attr(const std::string& obj, const std::string& name, const std::string& v);
    double attrDouble(const std::string& obj, const std::string& name) const;
    std::uint64_t attrUint(const std::string& obj, const std::string& name) const;
    std::string attrString(const std::string& obj, const std::string& name) const;
    const std::string& path() const { return path_; }

private:
    H5File(hid_t id, std::string path) : id_(id), path_(std::move(path)) {}
    static H5File openExisting(const std::string& path, unsigned flags, const char* why);
    hid_t id_;
    std::string path_;
};

} // namespace sinterbed::dem
