#include "sinterbed/dem/io/hdf5_file.hpp"

#include <fmt/core.h>

namespace sinterbed::dem {
namespace {

struct Silence {
    Silence() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
void silence()
{
    static Silence s;
}

template <class T>
hid_t h5type();
template <>
hid_t h5type<double>() { return H5T_NATIVE_DOUBLE; }
template <>
hid_t h5type<std::uint64_t>() { return H5T_NATIVE_UINT64; }
template <>
hid_t h5type<std::uint32_t>() { return H5T_NATIVE_UINT32; }
template <>
hid_t h5type<std::uint16_t>() { return H5T_NATIVE_UINT16; }
template <>
hid_t h5type<std::uint8_t>() { return H5T_NATIVE_UINT8; }

struct Handle {
    hid_t id;
    herr_t (*close)(hid_t);
    ~Handle()
    {
        if (id >= 0) close(id);
    }
};

} // namespace

H5File H5File::create(const std::string& path)
{
    silence();
    const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (id < 0) throw DemError(fmt::format("cannot create HDF5 file {}", path));
    return H5File(id, path);
}

H5File H5File::openExisting(const std::string& path, unsigned flags, const char* why)
{
    silence();
    if (H5Fis_hdf5(path.c_str()) <= 0)
        throw DemError(fmt::format("{} is not a readable HDF5 file (missing, truncated or corrupted)", path));
    const hid_t id = H5Fopen(path.c_str(), flags, H5P_DEFAULT);
    if (id < 0) throw DemError(fmt::format("cannot open HDF5 file {} {}", path, why));
    return H5File(id, path);
}

H5File H5File::open(const std::string& path) { return openExisting(path, H5F_ACC_RDONLY, "(truncated or corrupted)"); }

H5File H5File::openForUpdate(const std::string& path) { return openExisting(path, H5F_ACC_RDWR, "for writing"); }

H5File::~H5File()
{
    if (id_ >= 0) H5Fclose(id_);
}

void H5File::close()
{
    if (id_ < 0) return;
    const bool flushed = H5Fflush(id_, H5F_SCOPE_GLOBAL) >= 0;
    const bool closed = H5Fclose(id_) >= 0;
    id_ = -1;
    if (!flushed || !closed)
        throw DemError(fmt::format("{}: cannot be written to the end (is the disk full?)", path_));
}

void H5File::group(const std::string& name)
{
    Handle g{H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
    if (g.id < 0) throw DemError(fmt::format("{}: cannot create group {}", path_, name));
}

bool H5File::exists(const std::string& name) const { return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0; }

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

template <class T>
void H5File::write(const std::string& name, const std::vector<T>& data, std::size_t cols)
{
    const hsize_t dims[2] = {static_cast<hsize_t>(cols ? data.size() / cols : 0), static_cast<hsize_t>(cols)};
    Handle sp{H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr), H5Sclose};
    Handle ds{H5Dcreate2(id_, name.c_str(), h5type<T>(), sp.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
    if (ds.id < 0 || H5Dwrite(ds.id, h5type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
        throw DemError(fmt::format("{}: cannot write dataset {}", path_, name));
}

template <class T>
std::vector<T> H5File::read(const std::string& name, std::size_t cols) const
{
    if (!exists(name)) throw DemError(fmt::format("{}: dataset {} is missing", path_, name));
    Handle ds{H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose};
    if (ds.id < 0) throw DemError(fmt::format("{}: cannot open dataset {}", path_, name));
    Handle sp{H5Dget_space(ds.id), H5Sclose};
    hsize_t dims[2] = {0, 1};
    const int rank = H5Sget_simple_extent_dims(sp.id, dims, nullptr);
    if (rank < 1 || rank > 2 || (rank == 2 && dims[1] != cols) || (rank == 1 && cols != 1))
        throw DemError(fmt::format("{}: dataset {} has the wrong shape", path_, name));
    std::vector<T> out(dims[0] * cols);
    if (!out.empty() && H5Dread(ds.id, h5type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
        throw DemError(fmt::format("{}: dataset {} cannot be read (truncated or corrupted file)", path_, name));
    return out;
}

template void H5File::write(const std::string&, const std::vector<double>&, std::size_t);
template void H5File::write(const std::string&, const std::vector<std::uint64_t>&, std::size_t);
template void H5File::write(const std::string&, const std::vector<std::uint32_t>&, std::size_t);
template void H5File::write(const std::string&, const std::vector<std::uint16_t>&, std::size_t);
template void H5File::write(const std::string&, const std::vector<std::uint8_t>&, std::size_t);
template std::vector<double> H5File::read(const std::string&, std::size_t) const;
template std::vector<std::uint64_t> H5File::read(const std::string&, std::size_t) const;
template std::vector<std::uint32_t> H5File::read(const std::string&, std::size_t) const;
template std::vector<std::uint16_t> H5File::read(const std::string&, std::size_t) const;
template std::vector<std::uint8_t> H5File::read(const std::string&, std::size_t) const;

namespace {
template <class T>
void writeAttr(hid_t file, const std::string& path, const std::string& obj, const std::string& name, hid_t type,
               const T* v)
{
    Handle sp{H5Screate(H5S_SCALAR), H5Sclose};
    Handle a{H5Acreate_by_name(file, obj.c_str(), name.c_str(), type, sp.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose};
    if (a.id < 0 || H5Awrite(a.id, type, v) < 0)
        throw DemError(fmt::format("{}: cannot write attribute {}:{}", path, obj, name));
}
template <class T>
T readAttr(hid_t file, const std::string& path, const std::string& obj, const std::string& name, hid_t type)
{
    if (H5Aexists_by_name(file, obj.c_str(), name.c_str(), H5P_DEFAULT) <= 0)
        throw DemError(fmt::format("{}: attribute {}:{} is missing", path, obj, name));
    Handle a{H5Aopen_by_name(file, obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    T v{};
    if (a.id < 0 || H5Aread(a.id, type, &v) < 0)
        throw DemError(fmt::format("{}: attribute {}:{} cannot be read", path, obj, name));
    return v;
}
} // namespace

void H5File::attr(const std::string& obj, const std::string& name, double v)
{
    writeAttr(id_, path_, obj, name, H5T_NATIVE_DOUBLE, &v);
}
void H5File::attr(const std::string& obj, const std::string& name, std::uint64_t v)
{
    writeAttr(id_, path_, obj, name, H5T_NATIVE_UINT64, &v);
}
void H5File::attr(const std::string& obj, const std::string& name, const std::string& v)
{
    Handle t{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(t.id, std::max<std::size_t>(1, v.size()));
    H5Tset_strpad(t.id, H5T_STR_NULLPAD);
    Handle sp{H5Screate(H5S_SCALAR), H5Sclose};
    Handle a{H5Acreate_by_name(id_, obj.c_str(), name.c_str(), t.id, sp.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose};
    const std::string buf = v.empty() ? std::string(1, '\0') : v;
    if (a.id < 0 || H5Awrite(a.id, t.id, buf.data()) < 0)
        throw DemError(fmt::format("{}: cannot write attribute {}:{}", path_, obj, name));
}
double H5File::attrDouble(const std::string& obj, const std::string& name) const
{
    return readAttr<double>(id_, path_, obj, name, H5T_NATIVE_DOUBLE);
}
std::uint64_t H5File::attrUint(const std::string& obj, const std::string& name) const
{
    return readAttr<std::uint64_t>(id_, path_, obj, name, H5T_NATIVE_UINT64);
}
std::string H5File::attrString(const std::string& obj, const std::string& name) const
{
    if (H5Aexists_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT) <= 0)
        throw DemError(fmt::format("{}: attribute {}:{} is missing", path_, obj, name));
    Handle a{H5Aopen_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    Handle t{H5Aget_type(a.id), H5Tclose};
    const std::size_t n = H5Tget_size(t.id);
    std::string s(n, '\0');
    Handle mt{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(mt.id, n);
    H5Tset_strpad(mt.id, H5T_STR_NULLPAD);
    if (a.id < 0 || H5Aread(a.id, mt.id, s.data()) < 0)
        throw DemError(fmt::format("{}: attribute {}:{} cannot be read", path_, obj, name));
    while (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
}

} // namespace sinterbed::dem
