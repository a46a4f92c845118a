#pragma once
// What a tick gives to leaves and predicates: typed access to objects the caller binds (for the soccer
// skills a read-only world view and the motion requests to write), without the engine knowing their types.

#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <vector>

namespace roost::behavior {

class Context {
 public:
  // Makes `object` reachable as get<T>(). Bind a `const T` to give read-only access. Rebinding a type
  // replaces the previous object. The object must outlive the ticks that use this context.
  template <class T>
  Context& bind(T& object) {
    const void* k = key<T>();
    for (auto& slot : slots_) {
      if (slot.key == k) {
        slot.object = const_cast<void*>(static_cast<const void*>(&object));
        return *this;
      }
    }
    slots_.push_back({k, const_cast<void*>(static_cast<const void*>(&object))});
    return *this;
  }

  // The bound object of type T, or nullptr. get<const T>() also finds an object bound as a mutable T.
  template <class T>
  T* find() const noexcept {
    if (void* p = lookup(key<T>())) return static_cast<T*>(p);
    if constexpr (std::is_const_v<T>) {
      if (void* p = lookup(key<std::remove_const_t<T>>())) return static_cast<T*>(p);
    }
    return nullptr;
  }

  // The bound object of type T; throws std::logic_error naming the type when nothing is bound.
  template <class T>
  T& get() const {
    if (T* p = find<T>()) return *p;
    throw std::logic_error(std::string("behavior::Context: nothing bound for type ") + typeid(T).name());
  }

  // Simulation time of the current tick in seconds; Tree::tick sets it.
  double time = 0.0;

 private:
  struct Slot {
    const void* key;
    void* object;
  };

  template <class T>
  static const void* key() noexcept {
    static const char k = 0;
    return &k;
  }

  void* lookup(const void* k) const noexcept {
    for (const auto& slot : slots_) {
      if (slot.key == k) return slot.object;
    }
    return nullptr;
  }

  std::vector<Slot> slots_;
};

}  // namespace roost::behavior
