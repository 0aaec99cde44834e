// DispatchSchedule (coordinator/dispatch_schedule.h): which task goes to which worker, and
// when it goes back to the queue. Plain tasks and statuses, time passed in: no DDS, no sleeps.
#include "dispatch_schedule.h"

#include <gtest/gtest.h>

namespace cgnp {
namespace {

using Clock = DispatchSchedule::Clock;
using namespace std::chrono_literals;

const Clock::time_point kT0 = Clock::time_point{} + 1000s;

pb::DispatchSettings Settings(int batch_size = 16, double reassign_bound_s = 5, double task_timeout_s = 0) {
  pb::DispatchSettings s;
  s.set_batch_size(batch_size);
  s.set_reassign_bound_s(reassign_bound_s);
  s.set_task_timeout_s(task_timeout_s);
  s.set_max_task_failures(3);
  return s;
}

std::vector<EvaluationTask> Tasks(int n) {
  std::vector<EvaluationTask> tasks;
  for (int i = 0; i < n; ++i) tasks.push_back({static_cast<std::uint64_t>(100 + i), {static_cast<double>(i)}});
  return tasks;
}

// A registry of eligible workers, each with `threads` threads and `capacity`.
WorkerRegistry Workers(const std::vector<std::string>& ids, int threads = 2, int capacity = 64) {
  WorkerRegistry registry("b", 1);
  for (const std::string& id : ids) {
    dds::WorkerStatusMsg s;
    s.worker_id = id;
    s.threads = threads;
    s.capacity = capacity;
    s.build_fingerprint = "b";
    s.protocol_version = 1;
    registry.Observe(s, [&] { return "participant of " + id; }, [](dds_instance_handle_t) { return true; });
  }
  return registry;
}

std::vector<size_t> TasksOf(const std::vector<DispatchSchedule::Assignment>& assignments, const std::string& worker) {
  std::vector<size_t> out;
  for (const auto& a : assignments)
    if (a.worker == worker) out.insert(out.end(), a.tasks.begin(), a.tasks.end());
  return out;
}

TEST(DispatchScheduleTest, ASmallCallIsSpreadOverEveryWorkerLowestTasksFirst) {
  DispatchSchedule schedule(Settings());
  WorkerRegistry registry = Workers({"a", "b"});
  const auto tasks = Tasks(4);
  schedule.Begin(tasks);
  const auto assignments = schedule.Assign(registry, {"a", "b"}, kT0);
  EXPECT_EQ(TasksOf(assignments, "a"), (std::vector<size_t>{0, 1}));
  EXPECT_EQ(TasksOf(assignments, "b"), (std::vector<size_t>{2, 3}));
  EXPECT_EQ(registry.Find("a")->in_flight, (std::set<std::uint64_t>{100, 101}));
  EXPECT_EQ(schedule.pending_count(), 0u);
  EXPECT_EQ(schedule.state(2).worker, "b");
  EXPECT_EQ(schedule.state(2).sent_to, (std::set<std::string>{"b"}));
}

TEST(DispatchScheduleTest, NoWorkerGetsMoreThanItsWindowOrABatchMoreThanBatchSize) {
  DispatchSchedule schedule(Settings(/*batch_size=*/3));
  WorkerRegistry registry = Workers({"a"}, /*threads=*/4, /*capacity=*/64);
  const auto tasks = Tasks(20);
  schedule.Begin(tasks);
  const auto assignments = schedule.Assign(registry, {"a"}, kT0);
  // No evaluation time known yet: 2 tasks per thread.
  EXPECT_EQ(schedule.Window(registry.Find("a")->status), 8);
  ASSERT_EQ(assignments.size(), 3u);
  EXPECT_EQ(assignments[0].tasks.size(), 3u);
  EXPECT_EQ(assignments[1].tasks.size(), 3u);
  EXPECT_EQ(assignments[2].tasks.size(), 2u);
  EXPECT_EQ(schedule.pending_count(), 12u);
  EXPECT_TRUE(schedule.Assign(registry, {"a"}, kT0).empty()) << "its window is full";
}

TEST(DispatchScheduleTest, TheWindowHoldsAbout20MsOfWorkPerThreadWithinTheCapacity) {
  DispatchSchedule schedule(Settings());
  dds::WorkerStatusMsg status;
  status.threads = 4;
  status.capacity = 128;
  EXPECT_EQ(schedule.Window(status), 8);
  schedule.RecordEvaluation(0.003);   // ceil(6.7) = 7 tasks per thread
  EXPECT_EQ(schedule.Window(status), 28);
  status.capacity = 20;
  EXPECT_EQ(schedule.Window(status), 20);
  status.capacity = 128;
  schedule.RecordEvaluation(1.0);     // mean 0.95 x 0.003 + 0.05 x 1: 1 a thread, so 2 a thread
  EXPECT_EQ(schedule.Window(status), 8);
}

TEST(DispatchScheduleTest, AvoidedWorkersGetNothingAndFailedOnesComeLast) {
  DispatchSchedule schedule(Settings());
  WorkerRegistry registry = Workers({"a", "b"});
  auto tasks = Tasks(2);
  tasks[0].avoid = {"a"};
  schedule.Begin(tasks);
  auto assignments = schedule.Assign(registry, {"a"}, kT0);
  EXPECT_EQ(TasksOf(assignments, "a"), (std::vector<size_t>{1}));
  EXPECT_TRUE(schedule.SomeWorkerForPending(registry)) << "b may take task 0";

  // Task 1 fails on a: it goes back to the queue, and to b rather than to a.
  EXPECT_EQ(schedule.Fail(1, "a"), 1);
  EXPECT_EQ(schedule.pending_count(), 2u);
  registry.Find("a")->in_flight.clear();
  assignments = schedule.Assign(registry, {"a"}, kT0);
  EXPECT_TRUE(assignments.empty()) << "a may not take 0 and failed 1";
  assignments = schedule.Assign(registry, {"a", "b"}, kT0);
  EXPECT_EQ(TasksOf(assignments, "b"), (std::vector<size_t>{0, 1}));

  // Failed on every worker known: any of them may try again.
  EXPECT_EQ(schedule.Fail(1, "b"), 2);
  registry.Find("b")->in_flight.clear();
  assignments = schedule.Assign(registry, {"a"}, kT0);
  EXPECT_EQ(TasksOf(assignments, "a"), (std::vector<size_t>{1}));
}

TEST(DispatchScheduleTest, NoWorkerForPendingWhenTheOnlyOneIsAvoided) {
  DispatchSchedule schedule(Settings());
  WorkerRegistry registry = Workers({"a"});
  auto tasks = Tasks(1);
  tasks[0].avoid = {"a"};
  schedule.Begin(tasks);
  EXPECT_FALSE(schedule.SomeWorkerForPending(registry));
}

TEST(DispatchScheduleTest, ATaskHeldPastTheDeadlineGoesBackButItsSlotStaysTaken) {
  DispatchSchedule schedule(Settings(16, /*reassign_bound_s=*/5));
  WorkerRegistry registry = Workers({"a", "b"});
  const auto tasks = Tasks(2);
  schedule.Begin(tasks);
  schedule.Assign(registry, {"a"}, kT0);
  EXPECT_DOUBLE_EQ(schedule.Deadline(), 5);
  EXPECT_TRUE(schedule.TakeBackOverdue(registry, kT0 + 5s).empty()) << "at the deadline: not yet";
  const auto overdue = schedule.TakeBackOverdue(registry, kT0 + 5001ms);
  ASSERT_EQ(overdue.size(), 2u);
  EXPECT_EQ(overdue[0].task_id, 100u);
  EXPECT_EQ(overdue[0].worker, "a");
  EXPECT_EQ(schedule.reassignments(), 2u);
  EXPECT_EQ(schedule.pending_count(), 2u);
  EXPECT_EQ(registry.Find("a")->in_flight.size(), 2u) << "the slow worker keeps its slots until it answers";
  EXPECT_TRUE(schedule.TakeBackOverdue(registry, kT0 + 60s).empty()) << "taken back once";

  // Given to b, the old holder's copy no longer counts.
  schedule.Assign(registry, {"b"}, kT0 + 6s);
  EXPECT_TRUE(schedule.TakeBackOverdue(registry, kT0 + 10s).empty());
}

TEST(DispatchScheduleTest, TheDeadlineFollowsTheSlowestEvaluationUnlessATimeoutIsSet) {
  DispatchSchedule adaptive(Settings(16, /*reassign_bound_s=*/5));
  adaptive.RecordEvaluation(2);
  EXPECT_DOUBLE_EQ(adaptive.Deadline(), 8);
  adaptive.RecordEvaluation(0.5);
  EXPECT_DOUBLE_EQ(adaptive.Deadline(), 8) << "the slowest, not the last";
  DispatchSchedule fixed(Settings(16, 5, /*task_timeout_s=*/1.5));
  fixed.RecordEvaluation(2);
  EXPECT_DOUBLE_EQ(fixed.Deadline(), 1.5);
}

TEST(DispatchScheduleTest, RequeueCountsOnlyTasksHeldInThisCall) {
  DispatchSchedule schedule(Settings());
  WorkerRegistry registry = Workers({"a"});
  const auto tasks = Tasks(3);
  schedule.Begin(tasks);
  schedule.Assign(registry, {"a"}, kT0);
  schedule.Complete(0, TaskResult{});
  EXPECT_FALSE(schedule.Requeue(100)) << "done";
  EXPECT_TRUE(schedule.Requeue(101));
  EXPECT_FALSE(schedule.Requeue(101)) << "waiting already";
  EXPECT_FALSE(schedule.Requeue(7)) << "not of this call";
  EXPECT_EQ(schedule.reassignments(), 1u);
}

TEST(DispatchScheduleTest, ResultsArePlacedByTaskNotByArrival) {
  DispatchSchedule schedule(Settings());
  WorkerRegistry registry = Workers({"a", "b"});
  const auto tasks = Tasks(3);
  schedule.Begin(tasks);
  schedule.Assign(registry, {"a", "b"}, kT0);
  for (size_t i : {2, 0, 1}) {
    EXPECT_FALSE(schedule.all_done());
    TaskResult r;
    r.ok = true;
    r.fitness = 10.0 * static_cast<double>(i);
    schedule.Complete(i, r);
  }
  EXPECT_TRUE(schedule.all_done());
  const std::vector<TaskResult> results = schedule.Finish();
  ASSERT_EQ(results.size(), 3u);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(results[i].fitness, 10.0 * static_cast<double>(i));
}

TEST(DispatchScheduleTest, ANewCallStartsAFreshTableButKeepsEvaluationTimes) {
  DispatchSchedule schedule(Settings(16, 1));
  WorkerRegistry registry = Workers({"a"});
  const auto first = Tasks(1);
  schedule.Begin(first);
  schedule.RecordEvaluation(3);
  schedule.Complete(0, TaskResult{});
  schedule.Finish();
  const auto second = Tasks(2);
  schedule.Begin(second);
  EXPECT_EQ(schedule.pending_count(), 2u);
  EXPECT_FALSE(schedule.all_done());
  EXPECT_DOUBLE_EQ(schedule.Deadline(), 12);
}

}  // namespace
}  // namespace cgnp
