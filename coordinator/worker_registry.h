#ifndef CGNP_COORDINATOR_WORKER_REGISTRY_H_
#define CGNP_COORDINATOR_WORKER_REGISTRY_H_

#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <utility>
#include <string>
#include <vector>

#include "dds/messages.h"

namespace cgnp {

// What the coordinator knows of each worker on the domain, from the statuses it advertises
// on cgnp_worker_status, and which tasks each one holds. Plain data: no DDS calls (the
// participant of a status's writer is looked up by the caller, only when needed).
//
// - A worker is usable when its build fingerprint and protocol version are this build's
//   and it advertises a capacity; an unusable one is reported once (Change::ignored).
// - A worker is eligible for tasks when it is alive, usable and not quarantined.
// - A worker that loses liveliness, or is quarantined, releases every task it holds: the
//   caller gives those to others. Quarantine is for good (results are dropped from then on).
// - A worker id is bound to the status writer that first advertised it (and so to that
//   writer's participant) while that writer lives: a status or a dispose from any other
//   writer is an impostor's and changes nothing (counted). Once the bound writer is gone
//   (the worker stopped, or its participant's lease ran out), the id is free again, so a
//   worker restarted under its id is accepted. The last other live advertiser is kept as the
//   rival, which the transport promotes when only it has a task reader (Promote).
// - `matched` (its task reader is matched by our task writer) is the transport's flag; it
//   is reset here whenever the worker's participant changes or it goes, so that no task is
//   written before the new reader is there.
// - `in_flight` spans EvaluateAll calls: a task of an earlier call keeps its slot until
//   its worker answers.
// - At most `max_workers` ids are known at once, so that a flood of statuses under fresh
//   ids cannot grow the registry without bound. When it is full, the workers that are gone
//   and hold nothing (and are not quarantined) are forgotten to make room; if none are, a
//   status under a new id is refused (Change::refused, counted): the workers known keep
//   working, a new one is taken once room is made. A dispose of an id never seen adds nothing.
class WorkerRegistry {
 public:
  struct Worker {
    dds::WorkerStatusMsg status;
    bool alive = false;
    bool usable = false;              // matching fingerprint and protocol, capacity > 0
    bool quarantined = false;         // caught giving wrong results
    std::string participant;          // its participant's GUID, to tell impostors
    bool matched = false;             // our task writer has matched its task reader
    std::set<std::uint64_t> in_flight;   // ids of the tasks it holds
    // The last other live writer that advertised this id, and its participant: taken instead
    // (Promote) when the bound one never had a task reader and this one has (a coordinator
    // that started during a flood may have seen the flood's status first).
    dds::WorkerStatusMsg rival;
    std::string rival_participant;
  };

  // What one status changed.
  struct Change {
    bool joined = false;              // became alive and usable
    bool impostor = false;            // from another writer than the live one bound to the id
    bool gone = false;                // lost liveliness
    std::string ignored;              // the reason, the first time it is found unusable
    std::set<std::uint64_t> released; // the tasks it held when it went
    bool refused = false;             // a new id, and the registry is full of live workers
  };

  // Enough for the 10,000 workers a thesis run could use (issue 15), with room to spare.
  static constexpr size_t kMaxWorkers = 16384;

  // `fingerprint` and `protocol_version`: what a usable worker must advertise.
  WorkerRegistry(std::string fingerprint, int protocol_version, size_t max_workers = kMaxWorkers);

  // Whether the writer behind a publication handle is still there (matched).
  using WriterAlive = std::function<bool(dds_instance_handle_t)>;

  // Applies one status sample. `participant_of` returns the GUID of the participant that
  // wrote it; it is called only for a first status or one from a new writer.
  Change Observe(const dds::WorkerStatusMsg& status, const std::function<std::string()>& participant_of,
                 const WriterAlive& writer_alive);

  // The alive workers whose bound writer is gone without a word (its lease ran out while
  // another writer kept the status instance registered): each goes as if it had said so.
  std::vector<std::pair<std::string, Change>> Expire(const WriterAlive& writer_alive);

  // Binds `id` to its rival writer (Worker::rival); the caller checked that the rival's
  // participant has a task reader and the bound one has none.
  void Promote(const std::string& id);

  // Quarantines `id` (known or not) and returns the tasks it held; false when it already was.
  bool Quarantine(const std::string& id, std::set<std::uint64_t>& released);

  static bool Eligible(const Worker& w) { return w.alive && w.usable && !w.quarantined; }
  int eligible_count() const;

  // nullptr when `id` never advertised itself nor was quarantined.
  const Worker* Find(const std::string& id) const;
  Worker* Find(const std::string& id);
  // Every worker known, by id (the order tasks are handed out in).
  std::map<std::string, Worker>& workers() { return workers_; }
  const std::map<std::string, Worker>& workers() const { return workers_; }
  size_t size() const { return workers_.size(); }

  // Workers quarantined, in the order they were caught.
  const std::vector<std::string>& quarantined() const { return quarantined_; }
  size_t ignored_count() const { return ignored_.size(); }
  std::uint64_t impostor_statuses() const { return impostor_statuses_; }
  // Statuses under new ids refused because the registry was full.
  std::uint64_t refused_statuses() const { return refused_statuses_; }
  size_t max_workers() const { return max_workers_; }

 private:
  std::string Unusable(const dds::WorkerStatusMsg& s) const;
  // Marks `w` gone and hands back what it held.
  void Leave(Worker& w, Change& change);
  // Whether there is room for one more id, once the gone workers holding nothing are
  // forgotten (looked for only after a worker went since the last look).
  bool MakeRoom();

  std::string fingerprint_;
  int protocol_version_;
  std::map<std::string, Worker> workers_;
  std::set<std::string> ignored_;
  std::vector<std::string> quarantined_;
  std::uint64_t impostor_statuses_ = 0;
  size_t max_workers_;
  std::uint64_t refused_statuses_ = 0;
  bool may_make_room_ = true;   // a worker went since MakeRoom last looked
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_WORKER_REGISTRY_H_
