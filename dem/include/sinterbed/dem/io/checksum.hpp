// FNV-1a over raw bytes: the checkpoint's corruption check (which HDF5 itself
// would not catch) and the digest of an STL wall's vertices.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sinterbed::dem {

struct Checksum {
    std::uint64_t h = 1469598103934665603ull;
    void addBytes(const void* data, std::size_t n)
    {
        const auto* b = static_cast<const unsigned char*>(data);
        for (std::size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
    }
    /// The elements' bytes, then the element count (so that [a][b] differs from [ab]).
    template <class T>
    void add(const std::vector<T>& v)
    {
        addBytes(v.data(), v.size() * sizeof(T));
        const std::uint64_t n = v.size();
        addBytes(&n, sizeof n);
    }
    void add(const std::string& s) { add(std::vector<char>(s.begin(), s.end())); }
    void add(double x) { add(std::vector<double>{x}); }
    void add(std::uint64_t x) { add(std::vector<std::uint64_t>{x}); }
};

} // namespace sinterbed::dem
