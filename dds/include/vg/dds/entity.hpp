#pragma once
// Owns one DDS entity handle and deletes it (with its children) on destruction. Move-only.
#include <utility>

#include <dds/dds.h>

namespace vg::dds {

class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) noexcept : handle_(handle) {}
  ~Entity() { reset(); }
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t get() const noexcept { return handle_; }
  explicit operator bool() const noexcept { return handle_ > 0; }
  // Gives up ownership without deleting (e.g. after an explicit dds_delete).
  dds_entity_t release() noexcept { return std::exchange(handle_, 0); }
  void reset() noexcept {
    // A child already deleted with its parent reports an error here; nothing to do then.
    if (handle_ > 0) (void)dds_delete(handle_);
    handle_ = 0;
  }

 private:
  dds_entity_t handle_{0};
};

}  // namespace vg::dds
