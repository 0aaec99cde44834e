#ifndef CGNP_COORDINATOR_RESULT_CACHE_H_
#define CGNP_COORDINATOR_RESULT_CACHE_H_

#include <map>
#include <string>
#include <vector>

#include "cgnp/genome.h"
#include "proto/training.pb.h"
#include "task/task_result.h"

namespace cgnp {

// Results by genome: identical genomes within a run (elites, duplicates, revisited
// neighbours) are evaluated once (the thesis's Section 8.2.8). Genomes compare bit for bit;
// the trainer keys it by effective genome (cgnp/effective_genome.h), so that genomes that
// differ only in nodes that never run share one result too.
class ResultCache {
 public:
  struct Entry {
    double fitness = 0;
    std::map<std::string, double> metrics;
    std::string worker;   // who computed it ("" in-process)
    std::vector<std::string> block_workers = {};   // of a result reduced from shot slices: every slice's

    static Entry Of(const TaskResult& r) { return {r.fitness, r.metrics, r.worker, r.block_workers}; }
    // The same value, bit for bit, whoever computed it.
    bool SameValue(const Entry& other) const { return fitness == other.fitness && metrics == other.metrics; }
  };

  const Entry* Find(const Genome& genome) const;
  void Put(const Genome& genome, Entry entry) { entries_[genome] = std::move(entry); }
  size_t size() const { return entries_.size(); }
  // Moves every entry of `other` in (replacing its own for the same genomes).
  void Absorb(ResultCache&& other);
  // The genomes whose results came (wholly or in part, a slice) from `worker`.
  std::vector<Genome> From(const std::string& worker) const;

  // For checkpoints, in genome order (so the bytes do not depend on insertion order).
  void SaveTo(google::protobuf::RepeatedPtrField<pb::CachedResult>* out) const;
  void LoadFrom(const google::protobuf::RepeatedPtrField<pb::CachedResult>& in);

 private:
  std::map<Genome, Entry> entries_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_RESULT_CACHE_H_
