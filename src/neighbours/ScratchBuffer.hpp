// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Growable array of a plain (trivially destructible) T that never value-initialises and keeps its
///   capacity when cleared: per-thread scratch of the neighbour search, reused between builds
///   so that a rebuild touches no fresh pages (page faults are the dominant cost otherwise).
///
/// Usage
///   ScratchBuffer<std::uint32_t> buffer;
///   buffer.clear();
///   buffer.resize(buffer.size() + m);   // contents beyond the old size are garbage

#include <algorithm>
#include <cstddef>
#include <memory>
#include <type_traits>

namespace era {

template <class T>
class ScratchBuffer {
    static_assert(std::is_trivially_destructible_v<T>);

public:
    ScratchBuffer() = default;
    /// Copies start empty: the contents are scratch, meaningful only during one computation.
    ScratchBuffer(const ScratchBuffer&) {}
    ScratchBuffer& operator=(const ScratchBuffer&) {
        size_ = 0;
        return *this;
    }
    ScratchBuffer(ScratchBuffer&&) noexcept = default;
    ScratchBuffer& operator=(ScratchBuffer&&) noexcept = default;

    T* data() { return data_.get(); }
    const T* data() const { return data_.get(); }
    std::size_t size() const { return size_; }
    std::size_t capacity() const { return capacity_; }
    void clear() { size_ = 0; }
    /// New size; on growth past the capacity the capacity at least doubles (contents kept).
    void resize(std::size_t size) {
        if (size > capacity_) {
            const std::size_t capacity = std::max(size, 2 * capacity_ + 1024);
            std::unique_ptr<T[]> grown(new T[capacity]);
            std::copy(data_.get(), data_.get() + size_, grown.get());
            data_ = std::move(grown);
            capacity_ = capacity;
        }
        size_ = size;
    }
    /// Empty, with room for at least `capacity` entries (contents dropped, not copied).
    void clearAndReserve(std::size_t capacity) {
        size_ = 0;
        if (capacity <= capacity_) return;
        data_.reset();
        data_.reset(new T[capacity]);
        capacity_ = capacity;
    }
    /// Give the memory back.
    void release() {
        data_.reset();
        size_ = capacity_ = 0;
    }

private:
    std::unique_ptr<T[]> data_;
    std::size_t size_ = 0;
    std::size_t capacity_ = 0;
};

}  // namespace era
