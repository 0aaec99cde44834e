#ifndef CGNP_DDS_ENTITY_H_
#define CGNP_DDS_ENTITY_H_

#include <dds/dds.h>

#include <stdexcept>
#include <string>
#include <utility>

namespace cgnp::dds {

// Owns one Cyclone DDS entity (participant, topic, reader, writer, waitset, condition) and
// deletes it, with its children, when it goes.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity() { Reset(); }
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      Reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t get() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }

  void Reset() {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = 0;
  }

 private:
  dds_entity_t handle_ = 0;
};

// Returns `rc` when it is a handle or success; throws std::runtime_error naming `what` and
// Cyclone's reason otherwise.
inline dds_entity_t Check(dds_entity_t rc, const char* what) {
  if (rc == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY)
    throw std::runtime_error(std::string(what) + ": " + dds_strretcode(rc) +
                             " (this participant's DDS Security permissions do not allow it)");
  if (rc < 0) throw std::runtime_error(std::string(what) + ": " + dds_strretcode(rc));
  return rc;
}

}  // namespace cgnp::dds

#endif  // CGNP_DDS_ENTITY_H_
