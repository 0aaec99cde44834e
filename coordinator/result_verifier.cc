#include "result_verifier.h"

#include <spdlog/spdlog.h>

#include "util/random.h"

namespace cgnp {
namespace {

constexpr std::uint64_t kVerifyStream = 0x766572696679;   // "verify"

// A copy of a task travels under the task's id with the copy's number in the top byte:
// task ids count up from 1 and never get there.
std::uint64_t CopyId(std::uint64_t task_id, int copy) { return task_id | (static_cast<std::uint64_t>(copy) << 56); }

constexpr int kSecondCopy = 1, kThirdCopy = 2, kRedoCopy = 3;

}  // namespace

bool SameResult(const TaskResult& a, const TaskResult& b) {
  return a.ok == b.ok && a.fitness == b.fitness && a.metrics == b.metrics && a.block_records == b.block_records;
}

ResultVerifier::ResultVerifier(Evaluator& inner, double fraction) : EvaluatorAround(inner), fraction_(fraction) {}

bool ResultVerifier::Chosen(std::uint64_t task_id, double fraction) {
  if (fraction <= 0) return false;
  if (fraction >= 1) return true;
  Random random(Random::Derive(task_id, kVerifyStream));
  return random.Uniform01() < fraction;
}

std::vector<TaskResult> ResultVerifier::EvaluateCopies(const std::vector<EvaluationTask>& tasks,
                                                       const std::vector<std::set<std::string>>& avoid, int copy) {
  std::vector<EvaluationTask> copies;
  for (size_t k = 0; k < tasks.size(); ++k)   // a shot slice's copy is of the same slice
    copies.push_back({CopyId(tasks[k].task_id, copy), tasks[k].genome, avoid[k], tasks[k].block});
  return inner_.EvaluateAll(copies);
}

std::vector<TaskResult> ResultVerifier::EvaluateAll(const std::vector<EvaluationTask>& tasks) {
  std::vector<TaskResult> results = inner_.EvaluateAll(tasks);
  Verify(tasks, results);
  RedoQuarantined(tasks, results);
  return results;
}

void ResultVerifier::Verify(const std::vector<EvaluationTask>& tasks, std::vector<TaskResult>& results) {
  std::vector<EvaluationTask> chosen;
  std::vector<std::set<std::string>> avoid;
  std::vector<TaskResult*> first;
  for (size_t i = 0; i < tasks.size(); ++i)
    if (Chosen(tasks[i].task_id, fraction_)) {
      chosen.push_back(tasks[i]);
      avoid.push_back({results[i].worker});
      first.push_back(&results[i]);
    }
  if (chosen.empty()) return;
  verified_ += chosen.size();
  const std::vector<TaskResult> second = EvaluateCopies(chosen, avoid, kSecondCopy);
  std::vector<EvaluationTask> disputed;
  std::vector<TaskResult*> disputed_first;
  std::vector<TaskResult> disputed_second;
  for (size_t k = 0; k < chosen.size(); ++k)
    if (!SameResult(*first[k], second[k])) {
      disputed.push_back(chosen[k]);
      disputed_first.push_back(first[k]);
      disputed_second.push_back(second[k]);
    }
  if (!disputed.empty()) Settle(disputed, disputed_first, disputed_second);
}

void ResultVerifier::Settle(const std::vector<EvaluationTask>& tasks, const std::vector<TaskResult*>& first,
                            const std::vector<TaskResult>& second) {
  std::vector<std::set<std::string>> both;
  for (size_t d = 0; d < tasks.size(); ++d) both.push_back({first[d]->worker, second[d].worker});
  const std::vector<TaskResult> third = EvaluateCopies(tasks, both, kThirdCopy);
  for (size_t d = 0; d < tasks.size(); ++d) {
    ++disagreements_;
    const std::string a = first[d]->worker, b = second[d].worker;
    std::string wrong;
    if (SameResult(*first[d], third[d])) {
      wrong = b;
    } else if (SameResult(second[d], third[d])) {
      wrong = a;
      *first[d] = second[d];
    } else {
      throw RunFailure("task " + std::to_string(tasks[d].task_id) + ": workers " + a + ", " + b + " and " +
                       third[d].worker + " all gave different results");
    }
    spdlog::warn("task {}: worker {} disagrees with {} and {}", tasks[d].task_id, wrong, wrong == a ? b : a,
                 third[d].worker);
    inner_.Quarantine(wrong);
  }
}

void ResultVerifier::RedoQuarantined(const std::vector<EvaluationTask>& tasks, std::vector<TaskResult>& results) {
  const std::vector<std::string> list = inner_.quarantined();
  const std::set<std::string> quarantined(list.begin(), list.end());
  std::vector<EvaluationTask> redo;
  std::vector<size_t> where;
  for (size_t i = 0; i < tasks.size(); ++i)
    if (quarantined.count(results[i].worker)) {
      redo.push_back(tasks[i]);
      where.push_back(i);
    }
  if (redo.empty()) return;
  const std::vector<TaskResult> again = EvaluateCopies(redo, std::vector<std::set<std::string>>(redo.size(), quarantined),
                                                       kRedoCopy);
  for (size_t k = 0; k < redo.size(); ++k) results[where[k]] = again[k];
}

nlohmann::json ResultVerifier::Counters() const {
  nlohmann::json counters = inner_.Counters();
  counters["verified_tasks"] = verified_;
  counters["disagreements"] = disagreements_;
  return counters;
}

}  // namespace cgnp
