#ifndef CGNP_TASK_TASK_RESULT_H_
#define CGNP_TASK_TASK_RESULT_H_

#include <map>
#include <string>
#include <vector>

namespace cgnp {

// The outcome of evaluating one genome, as worker and coordinator share it: computed by
// RunEvaluator (worker/scenarios), carried over DDS in a ResultBatch, placed by task id by
// the coordinator's evaluators. A genome that cannot be evaluated (wrong length, a value
// outside its allele set, an exception, a fitness that is not a number) gives ok = false
// and the reason, never a crash.
struct TaskResult {
  bool ok = false;
  double fitness = 0;
  std::string error;
  std::map<std::string, double> metrics;
  double seconds = 0;   // wall time taken: for deadlines only, never part of a result
  std::string worker;   // who computed it, as the coordinator saw it ("" in-process)
  // The answer to a task of a shot block (task/shot_block.h): its runs' records, in run
  // order (fitness and metrics unset until the coordinator reduces every block).
  std::vector<double> block_records;
  // A result reduced from blocks: every block's worker, distinct, in block order (`worker`
  // is the first); empty for a result computed whole.
  std::vector<std::string> block_workers;
};

}  // namespace cgnp

#endif  // CGNP_TASK_TASK_RESULT_H_
