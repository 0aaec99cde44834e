#include "service/task_evaluator.h"

#include <exception>

namespace cgnp {

TaskResult RunTaskEvaluator::Evaluate(const Task& task) const {
  try {
    return task.run.Evaluate(task.genome, task.block);
  } catch (const std::exception& e) {
    TaskResult r;
    r.error = std::string("evaluation failed: ") + e.what();
    return r;
  }
}

}  // namespace cgnp
