#ifndef CGNP_WORKER_SERVICE_RUN_REGISTRY_H_
#define CGNP_WORKER_SERVICE_RUN_REGISTRY_H_

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dds/messages.h"
#include "scenarios/run_evaluator.h"

namespace cgnp {

// The runs a worker knows, from cgnp_run_definition samples: one RunEvaluator per run_id.
//
// - A definition whose bytes do not hash to the content_hash it states is dropped and
//   counted (tampering, or corruption): a run is never learned from it.
// - A run is bound to the participant that first published it, while that writer lives: a
//   definition or a dispose of the run from anyone else is dropped and counted, and task
//   batches of the run are served only when that participant sent them (Find). Anyone can
//   recompute the hash; only the publisher's own samples count. Once the publisher's writer
//   is gone the run is forgotten (ForgetGone), and its id is free again.
// - A new definition from the publisher replaces the old one; the same one again changes
//   nothing; its dispose forgets the run.
// - A run whose build fingerprint or protocol version differ from this worker's, or whose
//   definition does not parse, names another run, or does not build (or has another genome
//   length than it states), is kept as rejected, with the reason, so its tasks get error
//   results.
// - At most kMaxRuns runs are known at once (rejected ones too), so that no flood of
//   definitions under new run ids can fill the memory: a definition of a run beyond them is
//   dropped and counted (Change::kFull). Its run is not learned by this worker until it is
//   published again once others ended; a known run is never displaced.
class RunRegistry {
 public:
  // What one sample did.
  struct Change {
    enum Kind { kNone, kForgotten, kLearned, kRejected, kMismatch, kForeign, kFull } kind = kNone;
    // kLearned: "run R (definition H) 'name': N genes"; kRejected, kMismatch, kForeign, kFull: why.
    std::string text;
    std::shared_ptr<const RunEvaluator> forgotten;   // kForgotten: its queued tasks are dropped
  };
  // What tasks of a run get.
  struct Lookup {
    enum Kind { kReady, kRejected, kUnknown, kForeign } kind = kUnknown;
    std::shared_ptr<const RunEvaluator> evaluator;   // kReady
    // kRejected: why; kUnknown: "unknown run R" or "run definition H not known"; kForeign: the
    // run is another participant's (the batch is dropped unanswered).
    std::string error;
  };
  // Whether the writer behind a publication handle is still there (matched).
  using WriterAlive = std::function<bool(dds_instance_handle_t)>;

  static constexpr size_t kMaxRuns = 64;

  // `fingerprint` and `protocol_version`: this worker's.
  RunRegistry(std::string fingerprint, int protocol_version);

  // `publisher`: the participant GUID of the sample's writer. An empty `writer_alive` means
  // every writer lives.
  Change Apply(const dds::RunDefinitionMsg& msg, const std::string& publisher = "",
               const WriterAlive& writer_alive = {});
  // What a task batch of `run_id` under `content_hash`, sent by participant `sender`, gets.
  Lookup Find(const std::string& run_id, std::uint64_t content_hash, const std::string& sender = "") const;
  // Forgets the runs whose publisher's writer is gone (a coordinator that died without a
  // dispose, or whose dispose another writer's registration hid); returns (run_id, change).
  std::vector<std::pair<std::string, Change>> ForgetGone(const WriterAlive& writer_alive);

  std::uint64_t mismatched_definitions() const { return mismatched_; }
  std::uint64_t foreign_definitions() const { return foreign_; }
  std::uint64_t full_definitions() const { return full_; }

 private:
  struct Entry {
    std::uint64_t content_hash = 0;
    std::shared_ptr<const RunEvaluator> evaluator;   // null: rejected, see `error`
    std::string error;
    std::string publisher;                   // participant GUID of the writer it came from
    dds_instance_handle_t writer = 0;        // that writer
  };
  // Builds the entry for a definition of this build and protocol; `what` names it.
  static Entry Build(const dds::RunDefinitionMsg& msg, const std::string& what, std::string* learned);
  Entry Judge(const dds::RunDefinitionMsg& msg, const std::string& what, std::string* learned) const;
  Change Withdraw(const dds::RunDefinitionMsg& msg, const WriterAlive& writer_alive);

  std::string fingerprint_;
  int protocol_version_;
  std::map<std::string, Entry> runs_;   // by run_id
  std::uint64_t mismatched_ = 0, foreign_ = 0, full_ = 0;
};

}  // namespace cgnp

#endif  // CGNP_WORKER_SERVICE_RUN_REGISTRY_H_
