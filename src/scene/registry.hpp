// An ECS-style registry: entities are ids, each component type has its own sparse-set storage, and
// views iterate the entities that have every component of a set. Entity ids are never reused while
// the registry lives, so a command can remove an entity and bring it back under the same id (undo).
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <tuple>
#include <typeindex>
#include <unordered_map>
#include <vector>

namespace airclay {

using Entity = std::uint32_t;
inline constexpr Entity kNoEntity = 0;

class Registry {
 public:
  Registry() = default;
  Registry(Registry&&) noexcept = default;
  Registry& operator=(Registry&&) noexcept = default;
  // Copies every component (meshes stay shared through their pointers).
  Registry(const Registry& other) : next_(other.next_), alive_(other.alive_) {
    for (const auto& [type, pool] : other.pools_) pools_.emplace(type, pool->clone());
  }
  Registry& operator=(const Registry& other) {
    if (this != &other) *this = Registry(other);
    return *this;
  }

  Entity create() {
    const Entity e = next_++;
    alive_.push_back(e);
    return e;
  }
  // Brings back an entity id that was destroyed before (for undo). The id must have been issued.
  void revive(Entity e) {
    if (!alive(e)) alive_.push_back(e);
  }
  void destroy(Entity e) {
    for (auto& [type, pool] : pools_) pool->remove(e);
    alive_.erase(std::remove(alive_.begin(), alive_.end(), e), alive_.end());
  }
  bool alive(Entity e) const { return std::find(alive_.begin(), alive_.end(), e) != alive_.end(); }
  const std::vector<Entity>& entities() const { return alive_; }

  template <class T>
  T& emplace(Entity e, T value) {
    return pool<T>().set(e, std::move(value));
  }
  template <class T>
  void remove(Entity e) {
    pool<T>().remove(e);
  }
  template <class T>
  bool has(Entity e) const {
    const auto* p = find_pool<T>();
    return p && p->contains(e);
  }
  template <class T>
  T* get(Entity e) {
    auto* p = find_pool<T>();
    return p ? p->find(e) : nullptr;
  }
  template <class T>
  const T* get(Entity e) const {
    const auto* p = find_pool<T>();
    return p ? p->find(e) : nullptr;
  }

  // Calls fn(entity, components&...) for every entity with all of Ts, in the order of the first pool.
  template <class First, class... Rest, class Fn>
  void each(Fn&& fn) {
    auto& first = pool<First>();
    for (std::size_t i = 0; i < first.entities.size(); ++i) {
      const Entity e = first.entities[i];
      if ((has<Rest>(e) && ...)) fn(e, first.values[i], *get<Rest>(e)...);
    }
  }
  // Entities having every component of Ts.
  template <class... Ts>
  std::vector<Entity> view() {
    std::vector<Entity> out;
    each<Ts...>([&](Entity e, Ts&...) { out.push_back(e); });
    return out;
  }

 private:
  struct PoolBase {
    virtual ~PoolBase() = default;
    virtual void remove(Entity e) = 0;
    virtual std::unique_ptr<PoolBase> clone() const = 0;
  };
  template <class T>
  struct Pool : PoolBase {
    std::vector<Entity> entities;
    std::vector<T> values;
    std::unordered_map<Entity, std::size_t> index;
    std::unique_ptr<PoolBase> clone() const override { return std::make_unique<Pool<T>>(*this); }
    T& set(Entity e, T v) {
      if (auto it = index.find(e); it != index.end()) return values[it->second] = std::move(v);
      index[e] = values.size();
      entities.push_back(e);
      values.push_back(std::move(v));
      return values.back();
    }
    void remove(Entity e) override {
      auto it = index.find(e);
      if (it == index.end()) return;
      const std::size_t i = it->second, last = values.size() - 1;
      if (i != last) {
        values[i] = std::move(values[last]);
        entities[i] = entities[last];
        index[entities[i]] = i;
      }
      values.pop_back();
      entities.pop_back();
      index.erase(e);
    }
    bool contains(Entity e) const { return index.count(e) != 0; }
    T* find(Entity e) {
      auto it = index.find(e);
      return it == index.end() ? nullptr : &values[it->second];
    }
    const T* find(Entity e) const {
      auto it = index.find(e);
      return it == index.end() ? nullptr : &values[it->second];
    }
  };

  template <class T>
  Pool<T>& pool() {
    auto& slot = pools_[std::type_index(typeid(T))];
    if (!slot) slot = std::make_unique<Pool<T>>();
    return static_cast<Pool<T>&>(*slot);
  }
  template <class T>
  Pool<T>* find_pool() {
    auto it = pools_.find(std::type_index(typeid(T)));
    return it == pools_.end() ? nullptr : static_cast<Pool<T>*>(it->second.get());
  }
  template <class T>
  const Pool<T>* find_pool() const {
    auto it = pools_.find(std::type_index(typeid(T)));
    return it == pools_.end() ? nullptr : static_cast<const Pool<T>*>(it->second.get());
  }

  Entity next_ = 1;
  std::vector<Entity> alive_;
  std::unordered_map<std::type_index, std::unique_ptr<PoolBase>> pools_;
};

}  // namespace airclay
