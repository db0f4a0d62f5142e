#include "sinterbed/dem/io/hdf5_file.hpp"

#include "hdf5_detail.hpp"

#include <fmt/core.h>

#include <cstring>

namespace sinterbed::dem {
using namespace hdf5_detail;

template <class T>
void H5File::write(const std::string& name, const std::vector<T>& data, std::size_t cols)
{
    const hsize_t dims[2] = {static_cast<hsize_t>(cols ? data.size() / cols : 0), static_cast<hsize_t>(cols)};
    Handle sp{H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr), H5Sclose};
    Handle ds{H5Dcreate2(id_, name.c_str(), h5type<T>(), sp.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
    if (ds.id < 0 || H5Dwrite(ds.id, h5type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
        throw DemError(fmt::format("{}: cannot write dataset {}", path_, name));
}

std::size_t H5File::rows(const std::string& name) const
{
    if (!exists(name)) throw DemError(fmt::format("{}: dataset {} is missing", path_, name));
    Handle ds{H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose};
    if (ds.id < 0) throw DemError(fmt::format("{}: cannot open dataset {}", path_, name));
    Handle sp{H5Dget_space(ds.id), H5Sclose};
    hsize_t dims[H5S_MAX_RANK] = {0};
    const int rank = H5Sget_simple_extent_ndims(sp.id);
    if (rank < 1 || rank > H5S_MAX_RANK || H5Sget_simple_extent_dims(sp.id, dims, nullptr) < 0)
        throw DemError(fmt::format("{}: dataset {} is not an array", path_, name));
    return static_cast<std::size_t>(dims[0]);
}

template <class T>
std::vector<T> H5File::read(const std::string& name, std::size_t cols) const
{
    if (!exists(name)) throw DemError(fmt::format("{}: dataset {} is missing", path_, name));
    Handle ds{H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose};
    if (ds.id < 0) throw DemError(fmt::format("{}: cannot open dataset {}", path_, name));
    Handle sp{H5Dget_space(ds.id), H5Sclose};
    hsize_t dims[2] = {0, 1};
    const int rank = H5Sget_simple_extent_ndims(sp.id);
    if (rank < 1 || rank > 2 || (rank == 1 && cols != 1))
        throw DemError(fmt::format("{}: dataset {} has the wrong shape (rank {}, expected {})", path_, name, rank,
                                   cols == 1 ? 1 : 2));
    H5Sget_simple_extent_dims(sp.id, dims, nullptr);
    if (rank == 2 && dims[1] != cols)
        throw DemError(fmt::format("{}: dataset {} has {} columns, expected {}", path_, name, dims[1], cols));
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

void H5File::writeString(const std::string& name, const std::string& v)
{
    const std::string buf = v.empty() ? std::string(1, '\0') : v;
    const char* p = v.c_str();
    Handle t{layout_ == Layout::Shared ? utf8Type() : fixedUtf8Type(buf.size()), H5Tclose};
    Handle sp{H5Screate(H5S_SCALAR), H5Sclose};
    Handle ds{H5Dcreate2(id_, name.c_str(), t.id, sp.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
    const void* data = layout_ == Layout::Shared ? static_cast<const void*>(&p) : buf.data();
    if (ds.id < 0 || H5Dwrite(ds.id, t.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
        throw DemError(fmt::format("{}: cannot write string dataset {}", path_, name));
}

void H5File::writeStrings(const std::string& name, const std::vector<std::string>& v)
{
    std::vector<const char*> p;
    for (const auto& s : v) p.push_back(s.c_str());
    const hsize_t n = p.size();
    Handle t{utf8Type(), H5Tclose};
    Handle sp{H5Screate_simple(1, &n, nullptr), H5Sclose};
    Handle ds{H5Dcreate2(id_, name.c_str(), t.id, sp.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
    if (ds.id < 0 || (n > 0 && H5Dwrite(ds.id, t.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()) < 0))
        throw DemError(fmt::format("{}: cannot write string dataset {}", path_, name));
}

std::string H5File::readString(const std::string& name) const
{
    if (!exists(name)) throw DemError(fmt::format("{}: dataset {} is missing", path_, name));
    Handle ds{H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose};
    Handle sp{ds.id >= 0 ? H5Dget_space(ds.id) : -1, H5Sclose};
    Handle t{ds.id >= 0 ? H5Dget_type(ds.id) : -1, H5Tclose};
    std::string out;
    const bool ok = ds.id >= 0 && H5Sget_simple_extent_type(sp.id) == H5S_SCALAR &&
                    readStringValue(t.id, [&](hid_t mt, void* buf) { return H5Dread(ds.id, mt, H5S_ALL, H5S_ALL,
                                                                                    H5P_DEFAULT, buf); }, out);
    if (!ok) throw DemError(fmt::format("{}: dataset {} is not a readable string", path_, name));
    return out;
}

namespace {
template <class T>
void writeAttr(hid_t file, const std::string& path, const std::string& obj, const std::string& name, hid_t type,
               hid_t space, const T* v)
{
    Handle a{H5Acreate_by_name(file, obj.c_str(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose};
    if (a.id < 0 || H5Awrite(a.id, type, v) < 0)
        throw DemError(fmt::format("{}: cannot write attribute {}:{}", path, obj, name));
}
template <class T>
void writeScalarAttr(hid_t file, const std::string& path, const std::string& obj, const std::string& name, hid_t type,
                     const T* v)
{
    Handle sp{H5Screate(H5S_SCALAR), H5Sclose};
    writeAttr(file, path, obj, name, type, sp.id, v);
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
    writeScalarAttr(id_, path_, obj, name, H5T_NATIVE_DOUBLE, &v);
}
void H5File::attr(const std::string& obj, const std::string& name, std::uint64_t v)
{
    writeScalarAttr(id_, path_, obj, name, H5T_NATIVE_UINT64, &v);
}
void H5File::attr(const std::string& obj, const std::string& name, const std::string& v)
{
    if (layout_ == Layout::Checked) {
        const std::string buf = v.empty() ? std::string(1, '\0') : v;
        Handle t{fixedUtf8Type(buf.size()), H5Tclose};
        writeScalarAttr(id_, path_, obj, name, t.id, buf.data());
        return;
    }
    Handle t{utf8Type(), H5Tclose};
    const char* p = v.c_str();
    writeScalarAttr(id_, path_, obj, name, t.id, &p);
}
void H5File::attr(const std::string& obj, const std::string& name, const std::vector<std::string>& v)
{
    std::vector<const char*> p;
    for (const auto& s : v) p.push_back(s.c_str());
    const hsize_t n = p.size();
    Handle t{utf8Type(), H5Tclose};
    Handle sp{H5Screate_simple(1, &n, nullptr), H5Sclose};
    writeAttr(id_, path_, obj, name, t.id, sp.id, p.data());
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
    Handle sp{a.id >= 0 ? H5Aget_space(a.id) : -1, H5Sclose};
    Handle t{a.id >= 0 ? H5Aget_type(a.id) : -1, H5Tclose};
    std::string out;
    const bool ok = a.id >= 0 && H5Sget_simple_extent_type(sp.id) == H5S_SCALAR &&
                    readStringValue(t.id, [&](hid_t mt, void* buf) { return H5Aread(a.id, mt, buf); }, out);
    if (!ok) throw DemError(fmt::format("{}: attribute {}:{} is not a readable string", path_, obj, name));
    return out;
}

} // namespace sinterbed::dem
