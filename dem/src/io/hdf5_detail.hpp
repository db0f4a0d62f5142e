// HDF5 C API helpers shared by the file's lifecycle (hdf5_file.cpp) and its datasets and
// attributes (hdf5_data.cpp): error silencing, native types, handle closing, UTF-8 strings.
#pragma once
#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <string>

namespace sinterbed::dem::hdf5_detail {

struct Silence {
    Silence() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
inline void silence()
{
    static Silence s;
}

template <class T>
hid_t h5type();
template <>
inline hid_t h5type<double>() { return H5T_NATIVE_DOUBLE; }
template <>
inline hid_t h5type<std::uint64_t>() { return H5T_NATIVE_UINT64; }
template <>
inline hid_t h5type<std::uint32_t>() { return H5T_NATIVE_UINT32; }
template <>
inline hid_t h5type<std::uint16_t>() { return H5T_NATIVE_UINT16; }
template <>
inline hid_t h5type<std::uint8_t>() { return H5T_NATIVE_UINT8; }

struct Handle {
    hid_t id;
    herr_t (*close)(hid_t);
    ~Handle()
    {
        if (id >= 0) close(id);
    }
};

// A variable-length UTF-8 string type (what h5py writes for a str, and reads back as one).
inline hid_t utf8Type()
{
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    H5Tset_cset(t, H5T_CSET_UTF8);
    return t;
}

// A fixed-length UTF-8 string type of N bytes, padded with NULs.
inline hid_t fixedUtf8Type(std::size_t n)
{
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, n);
    H5Tset_cset(t, H5T_CSET_UTF8);
    H5Tset_strpad(t, H5T_STR_NULLPAD);
    return t;
}

// A string attribute or dataset, variable-length or fixed-length, read whole.
template <class Read>
bool readStringValue(hid_t fileType, Read read, std::string& out)
{
    if (H5Tget_class(fileType) != H5T_STRING) return false;
    // The memory type takes the file's character set: HDF5 converts no string between sets.
    const H5T_cset_t cset = H5Tget_cset(fileType);
    if (H5Tis_variable_str(fileType) > 0) {
        Handle mt{utf8Type(), H5Tclose};
        H5Tset_cset(mt.id, cset);
        char* s = nullptr;
        if (read(mt.id, &s) < 0) return false;
        out = s ? std::string(s) : std::string();
        if (s) H5free_memory(s);
        return true;
    }
    const std::size_t n = H5Tget_size(fileType);
    std::string s(n, '\0');
    Handle mt{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(mt.id, std::max<std::size_t>(1, n));
    H5Tset_strpad(mt.id, H5T_STR_NULLPAD);
    H5Tset_cset(mt.id, cset);
    if (read(mt.id, s.data()) < 0) return false;
    while (!s.empty() && s.back() == '\0') s.pop_back();
    out = std::move(s);
    return true;
}

} // namespace sinterbed::dem::hdf5_detail
