#ifndef CGNP_WORKER_SERVICE_RUN_EVALUATOR_H_
#define CGNP_WORKER_SERVICE_RUN_EVALUATOR_H_

#include <map>
#include <memory>
#include <string>

#include "cgnp/genome.h"
#include "cgnp/network.h"
#include "proto/training.pb.h"

namespace cgnp {

// The outcome of evaluating one genome. A genome that cannot be evaluated (wrong length, a
// value outside its allele set, an exception, a fitness that is not a number) gives ok =
// false and the reason, never a crash.
struct TaskResult {
  bool ok = false;
  double fitness = 0;
  std::string error;
  std::map<std::string, double> metrics;
  double seconds = 0;   // wall time taken: for deadlines only, never part of a result
  std::string worker;   // who computed it, as the coordinator saw it ("" in-process)
};

// Evaluates genomes of one run: decodes each against the run's template and evaluates it in
// the run's scenario with the run's evaluation seed. Evaluate is const and thread-safe: any
// number of threads may evaluate at once, and results never depend on which or in what order.
class RunEvaluator {
 public:
  // Throws InputError when the definition's network or scenario does not build.
  explicit RunEvaluator(const pb::RunDefinition& definition);

  TaskResult Evaluate(const Genome& genome) const;

  int genome_length() const { return genome_length_; }
  const Network& network_template() const { return *template_; }

 private:
  pb::RunDefinition definition_;
  std::unique_ptr<Network> template_;
  int genome_length_;
};

}  // namespace cgnp

#endif  // CGNP_WORKER_SERVICE_RUN_EVALUATOR_H_
