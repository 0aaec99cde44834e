#ifndef CGNP_COORDINATOR_RESULT_VERIFIER_H_
#define CGNP_COORDINATOR_RESULT_VERIFIER_H_

#include <cstdint>

#include "evaluator.h"

namespace cgnp {

// Checks workers against each other (--verify-fraction). Evaluations are deterministic, so
// two honest workers give bit-identical results for a task; a worker that does not is
// broken or lying. Around an evaluator that farms tasks out (DdsDispatcher):
//   - every task is evaluated as usual; a fraction of them, chosen by task id (the same
//     choice in every run), is then evaluated again on a worker other than the first;
//   - when the two results differ (fitness or any metric, bit for bit), a third worker,
//     other than both, settles it: the worker in the minority is quarantined (no more
//     tasks, its results dropped), and if no two of the three agree the run stops
//     (RunFailure);
//   - every result of this call that came from a quarantined worker is evaluated again
//     elsewhere, so what EvaluateAll returns never holds a quarantined worker's result.
// Results of earlier calls from a worker caught now are the trainer's to redo
// (Trainer::RedoQuarantinedResults).
class ResultVerifier : public EvaluatorAround {
 public:
  ResultVerifier(Evaluator& inner, double fraction);

  std::vector<TaskResult> EvaluateAll(const std::vector<EvaluationTask>& tasks) override;
  nlohmann::json Counters() const override;

  // Whether task `task_id` is among those verified at `fraction`.
  static bool Chosen(std::uint64_t task_id, double fraction);

 private:
  // Copies of `tasks` under ids of their own (so that a late answer to the first copy can
  // never pass for the second), each kept from the workers that answered it already.
  std::vector<TaskResult> EvaluateCopies(const std::vector<EvaluationTask>& tasks,
                                         const std::vector<std::set<std::string>>& avoid, int copy);
  // Evaluates the chosen tasks again and settles any disagreement.
  void Verify(const std::vector<EvaluationTask>& tasks, std::vector<TaskResult>& results);
  // Third results for tasks whose first and second differ: quarantines the odd one out
  // and leaves the agreed result in *first.
  void Settle(const std::vector<EvaluationTask>& tasks, const std::vector<TaskResult*>& first,
              const std::vector<TaskResult>& second);
  // Evaluates again, elsewhere, every result in `results` from a quarantined worker.
  void RedoQuarantined(const std::vector<EvaluationTask>& tasks, std::vector<TaskResult>& results);

  double fraction_;
  std::uint64_t verified_ = 0, disagreements_ = 0;
};

// Whether two results of one task are the same, bit for bit (fitness, metrics and a shot
// slice's records).
bool SameResult(const TaskResult& a, const TaskResult& b);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_RESULT_VERIFIER_H_
