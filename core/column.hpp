#pragma once
// Contiguous, 64-byte aligned per-particle arrays. Alignment is part of the
// determinism contract: the pair loops work in fixed-width lane blocks, and an
// aligned, padded array makes every block read the same memory pattern on every run.
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace mixsph {

template <class T, std::size_t Alignment = 64> struct AlignedAllocator {
    using value_type = T;
    AlignedAllocator() noexcept = default;
    template <class U> AlignedAllocator(const AlignedAllocator<U, Alignment>&) noexcept {}
    template <class U> struct rebind { using other = AlignedAllocator<U, Alignment>; };
    T* allocate(std::size_t n) {
        return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(Alignment)));
    }
    void deallocate(T* p, std::size_t) noexcept {
        ::operator delete(p, std::align_val_t(Alignment));
    }
    bool operator==(const AlignedAllocator&) const noexcept { return true; }
    bool operator!=(const AlignedAllocator&) const noexcept { return false; }
};

template <class T> using ColumnOf = std::vector<T, AlignedAllocator<T>>;
using RealColumn = ColumnOf<double>;
/// Single-precision mirrors of state, for the passes whose accuracy allows it
/// (docs/performance.md lists which).
using FloatColumn = ColumnOf<float>;
using IndexColumn = ColumnOf<std::int64_t>;

/// Lanes per block in the neighbour loops; also the padding every gathered array
/// carries past its last particle, so a block may read past the end safely.
inline constexpr int kLanes = 8;

/// Sizes a column for n particles and the padding, every entry `pad`.
template <class T> void assign_padded(ColumnOf<T>& c, std::size_t n, T pad) {
    c.assign(n + kLanes, pad);
}

} // namespace mixsph
