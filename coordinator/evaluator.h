#ifndef CGNP_COORDINATOR_EVALUATOR_H_
#define CGNP_COORDINATOR_EVALUATOR_H_

#include <cstdint>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cgnp/genome.h"
#include "task/shot_block.h"
#include "task/task_result.h"

namespace cgnp {

struct EvaluationTask {
  std::uint64_t task_id;   // unique within the run
  Genome genome;
  std::set<std::string> avoid = {};   // workers that must not evaluate it (verification)
  std::optional<ShotBlock> block = {};  // a slice of the evaluation (shot_slicing.h); none: all of it
};

// The run cannot go on: a task failed too often, or no worker came. Exit status 3.
class RunFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The run was interrupted (SIGINT); the last checkpoint stands.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

// Evaluates genomes of one run: in-process on threads, or on workers over DDS. Results come
// back in task order, whatever order they were computed in.
class Evaluator {
 public:
  virtual ~Evaluator() = default;

  // Evaluates every task; throws RunFailure or Interrupted.
  virtual std::vector<TaskResult> EvaluateAll(const std::vector<EvaluationTask>& tasks) = 0;

  // Dispatch counters for summary.json (reassignments, dropped samples, ...).
  virtual nlohmann::json Counters() const { return nlohmann::json::object(); }
  // Workers that took part so far.
  virtual int workers_seen() const { return 0; }
  virtual int workers_alive() const { return 0; }

  // Workers caught giving wrong results, in the order they were caught; Quarantine adds
  // one: it gets no more tasks and its results are dropped from then on.
  virtual std::vector<std::string> quarantined() const { return {}; }
  virtual void Quarantine(const std::string& /*worker*/) {}
};

// An evaluator around another (ResultVerifier, SlicingEvaluator): what it does not override
// is the inner one's.
class EvaluatorAround : public Evaluator {
 public:
  explicit EvaluatorAround(Evaluator& inner) : inner_(inner) {}

  nlohmann::json Counters() const override { return inner_.Counters(); }
  int workers_seen() const override { return inner_.workers_seen(); }
  int workers_alive() const override { return inner_.workers_alive(); }
  std::vector<std::string> quarantined() const override { return inner_.quarantined(); }
  void Quarantine(const std::string& worker) override { inner_.Quarantine(worker); }

 protected:
  Evaluator& inner_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_EVALUATOR_H_
