#include "worker_registry.h"

namespace cgnp {

WorkerRegistry::WorkerRegistry(std::string fingerprint, int protocol_version, size_t max_workers)
    : fingerprint_(std::move(fingerprint)), protocol_version_(protocol_version), max_workers_(max_workers) {}

std::string WorkerRegistry::Unusable(const dds::WorkerStatusMsg& s) const {
  if (s.protocol_version != protocol_version_)
    return "protocol " + std::to_string(s.protocol_version) + ", not " + std::to_string(protocol_version_);
  return "build \"" + s.build_fingerprint + "\" differs from \"" + fingerprint_ + "\"";
}

void WorkerRegistry::Leave(Worker& w, Change& change) {
  may_make_room_ = true;
  w.alive = false;
  w.matched = false;   // its reader is gone with it; matched again when it is back
  change.gone = true;
  change.released = std::move(w.in_flight);
  w.in_flight.clear();
}

WorkerRegistry::Change WorkerRegistry::Observe(const dds::WorkerStatusMsg& s,
                                               const std::function<std::string()>& participant_of,
                                               const WriterAlive& writer_alive) {
  Change change;
  if (workers_.find(s.worker_id) == workers_.end()) {
    if (!s.alive) return change;   // a dispose of an id never seen: nothing to forget
    if (workers_.size() >= max_workers_ && !MakeRoom()) {
      ++refused_statuses_;
      change.refused = true;
      return change;
    }
  }
  Worker& w = workers_[s.worker_id];
  if (!w.participant.empty() && s.publication_handle != w.status.publication_handle &&
      writer_alive(w.status.publication_handle)) {
    ++impostor_statuses_;   // another writer claims a live worker's id: a hijack, or a dispose flood
    change.impostor = true;
    if (s.alive && !s.build_fingerprint.empty()) {
      if (s.publication_handle != w.rival.publication_handle) w.rival_participant = participant_of();
      w.rival = s;
    }
    return change;
  }
  const bool was_alive = w.alive;
  w.alive = s.alive;
  // A sample without a fingerprint only says the instance changed state.
  if (s.alive && !s.build_fingerprint.empty()) {
    if (w.participant.empty() || s.publication_handle != w.status.publication_handle) {
      // A first status, or a worker restarted under the same id: a new participant.
      const std::string participant = participant_of();
      if (participant != w.participant) w.matched = false;
      w.participant = participant;
    }
    w.status = s;
    w.usable = s.build_fingerprint == fingerprint_ && s.protocol_version == protocol_version_ && s.capacity > 0;
    if (!w.usable && ignored_.insert(s.worker_id).second) change.ignored = Unusable(s);
    change.joined = !was_alive && w.usable;
  }
  if (was_alive && !w.alive) Leave(w, change);
  return change;
}

std::vector<std::pair<std::string, WorkerRegistry::Change>> WorkerRegistry::Expire(const WriterAlive& writer_alive) {
  std::vector<std::pair<std::string, Change>> out;
  for (auto& [id, w] : workers_) {
    if (!w.alive || w.participant.empty() || writer_alive(w.status.publication_handle)) continue;
    Change change;
    Leave(w, change);
    out.emplace_back(id, std::move(change));
  }
  return out;
}

bool WorkerRegistry::MakeRoom() {
  if (may_make_room_) {
    may_make_room_ = false;
    for (auto it = workers_.begin(); it != workers_.end();) {
      const Worker& w = it->second;
      if (w.alive || w.quarantined || !w.in_flight.empty()) {
        ++it;
        continue;
      }
      ignored_.erase(it->first);
      it = workers_.erase(it);
    }
  }
  return workers_.size() < max_workers_;
}

void WorkerRegistry::Promote(const std::string& id) {
  Worker& w = workers_[id];
  w.status = w.rival;
  w.participant = w.rival_participant;
  w.usable = w.status.build_fingerprint == fingerprint_ && w.status.protocol_version == protocol_version_ &&
             w.status.capacity > 0;
  w.rival = {};
  w.rival_participant.clear();
}

bool WorkerRegistry::Quarantine(const std::string& id, std::set<std::uint64_t>& released) {
  Worker& w = workers_[id];
  if (w.quarantined) return false;
  w.quarantined = true;
  quarantined_.push_back(id);
  released = std::move(w.in_flight);
  w.in_flight.clear();
  return true;
}

int WorkerRegistry::eligible_count() const {
  int n = 0;
  for (const auto& [id, w] : workers_) n += Eligible(w);
  return n;
}

const WorkerRegistry::Worker* WorkerRegistry::Find(const std::string& id) const {
  const auto it = workers_.find(id);
  return it == workers_.end() ? nullptr : &it->second;
}

WorkerRegistry::Worker* WorkerRegistry::Find(const std::string& id) {
  const auto it = workers_.find(id);
  return it == workers_.end() ? nullptr : &it->second;
}

}  // namespace cgnp
