#pragma once
// std::allocator, except that resize(n) and vector(n) leave new trivial elements
// default-initialized (that is, not written) instead of zeroed.
//
// For the big per-frame buffers (framebuffers, read-back images) that are filled completely
// right after allocation, and in parallel: zeroing them first would write every byte twice,
// the first time on one thread, taking every page fault there.
#include <memory>
#include <utility>

namespace baryviz {

template <class T>
struct DefaultInitAllocator : std::allocator<T> {
    using value_type = T;
    template <class U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    DefaultInitAllocator() noexcept = default;
    template <class U>
    DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}

    template <class U>
    void construct(U* p) noexcept(noexcept(::new (static_cast<void*>(p)) U)) {
        ::new (static_cast<void*>(p)) U;  // default-initialization: no write for trivial U
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        std::construct_at(p, std::forward<Args>(args)...);
    }
};

template <class T, class U>
bool operator==(const DefaultInitAllocator<T>&, const DefaultInitAllocator<U>&) noexcept {
    return true;
}

}  // namespace baryviz
