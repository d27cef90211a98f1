// A move-only `void(Arg&)` callable in 24 bytes, for the kernel's handlers.
//
// Why not std::function (32 bytes): the kernel moves every handler into a
// slot and out again, and with a million pending events the slot table is
// the cache's problem. Here a handler is 16 bytes of storage plus one pointer
// to a static table of operations. Callables of at most 16 bytes that are
// trivially copyable and destructible (lambdas capturing a pointer or two,
// the common case) live inline; anything else lives on the heap and the
// storage holds its pointer. Either way a move is a 16-byte copy, so moving
// never throws and never calls out.
//
// Trap: a null function pointer or an empty std::function makes an empty
// handler (operator bool is false), never one that crashes when called.
#pragma once

#include <concepts>
#include <cstring>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace courier::detail {

template <class Arg>
class SmallHandler {
 public:
  SmallHandler() = default;

  template <class F>
  requires(!std::same_as<std::remove_cvref_t<F>, SmallHandler> &&
           std::invocable<std::remove_cvref_t<F>&, Arg&>)
      SmallHandler(F&& f) {  // NOLINT(google-explicit-constructor): as std::function
    using D = std::remove_cvref_t<F>;
    if constexpr (std::is_constructible_v<bool, const D&>)
      if (!static_cast<bool>(f)) return;
    if constexpr (kInline<D>) {
      ::new (static_cast<void*>(storage_)) D(std::forward<F>(f));
      ops_ = &kInlineOps<D>;
    } else {
      D* p = new D(std::forward<F>(f));
      std::memcpy(storage_, &p, sizeof p);
      ops_ = &kHeapOps<D>;
    }
  }

  SmallHandler(SmallHandler&& other) noexcept { take(other); }
  SmallHandler& operator=(SmallHandler&& other) noexcept {
    if (this != &other) {
      reset();
      take(other);
    }
    return *this;
  }
  SmallHandler(const SmallHandler&) = delete;
  SmallHandler& operator=(const SmallHandler&) = delete;
  ~SmallHandler() { reset(); }

  explicit operator bool() const { return ops_ != nullptr; }
  // Precondition: not empty.
  void operator()(Arg& arg) { ops_->invoke(storage_, arg); }

 private:
  struct Ops {
    void (*invoke)(void* storage, Arg& arg);
    void (*destroy)(void* storage);  // null: nothing to do
  };

  static constexpr std::size_t kSize = 16;
  template <class D>
  static constexpr bool kInline =
      sizeof(D) <= kSize && alignof(D) <= alignof(void*) &&
      std::is_trivially_copyable_v<D>&& std::is_trivially_destructible_v<D>;

  template <class D>
  static D* heap_object(void* storage) {
    D* p;
    std::memcpy(&p, storage, sizeof p);
    return p;
  }

  template <class D>
  static constexpr Ops kInlineOps{[](void* s, Arg& a) { (*std::launder(static_cast<D*>(s)))(a); },
                                  nullptr};
  template <class D>
  static constexpr Ops kHeapOps{[](void* s, Arg& a) { (*heap_object<D>(s))(a); },
                                [](void* s) { delete heap_object<D>(s); }};

  void take(SmallHandler& other) {
    std::memcpy(storage_, other.storage_, kSize);
    ops_ = std::exchange(other.ops_, nullptr);
  }
  void reset() {
    if (ops_ != nullptr && ops_->destroy != nullptr) ops_->destroy(storage_);
    ops_ = nullptr;
  }

  alignas(void*) unsigned char storage_[kSize];
  const Ops* ops_ = nullptr;
};

}  // namespace courier::detail
