// Sizing the arrays that the list rebuild refills every few steps. A vector that
// must grow is given 25 % headroom: the pour lengthens the lists a little at
// every rebuild, and an allocation of exactly the new size each time (what
// std::vector::assign does) is a fresh block whose pages the system faults in
// anew; at megabyte sizes that cost more than the rebuild's own work.
#pragma once
#include <cstddef>
#include <vector>

namespace sinterbed::dem::detail {

/// Capacity for n at least; a vector that must grow is emptied first (nothing to
/// copy into the new block) and given the headroom.
template <class T>
void reserveReusing(std::vector<T>& v, std::size_t n)
{
    if (v.capacity() < n) {
        v.clear();
        v.reserve(n + n / 4);
    }
}

/// v.size() == n afterwards; old contents are kept only where no growth was needed.
template <class T>
void resizeReusing(std::vector<T>& v, std::size_t n)
{
    reserveReusing(v, n);
    v.resize(n);
}

/// v = n copies of value, in the memory v already has where it is enough.
template <class T>
void assignReusing(std::vector<T>& v, std::size_t n, const T& value)
{
    reserveReusing(v, n);
    v.assign(n, value);
}

} // namespace sinterbed::dem::detail
