// TaskQueue (worker/service/task_queue.h): FIFO within a run, round-robin across runs.
#include "service/task_queue.h"

#include <gtest/gtest.h>

namespace cgnp {
namespace {

std::vector<std::string> Drain(TaskQueue& queue) {
  std::vector<std::string> out;
  while (!queue.empty()) {
    auto [run, job] = queue.Pop();
    out.push_back(run + ":" + std::to_string(job.task_id));
  }
  return out;
}

TEST(TaskQueueTest, RunsTakeTurnsAndEachKeepsItsOrder) {
  TaskQueue queue;
  for (std::uint64_t id : {1, 2, 3, 4}) queue.Push("a", {id, {}, nullptr});
  for (std::uint64_t id : {7, 8}) queue.Push("b", {id, {}, nullptr});
  queue.Push("c", {9, {}, nullptr});
  EXPECT_EQ(queue.size(), 7);
  EXPECT_EQ(Drain(queue), (std::vector<std::string>{"a:1", "b:7", "c:9", "a:2", "b:8", "a:3", "a:4"}));
  EXPECT_EQ(queue.size(), 0);
}

TEST(TaskQueueTest, TheTurnContinuesAfterTheRunServedLast) {
  TaskQueue queue;
  queue.Push("b", {1, {}, nullptr});
  EXPECT_EQ(queue.Pop().first, "b");
  queue.Push("a", {2, {}, nullptr});
  queue.Push("c", {3, {}, nullptr});
  EXPECT_EQ(queue.Pop().first, "c") << "after b comes c, though a sorts first";
  EXPECT_EQ(queue.Pop().first, "a");
}

TEST(TaskQueueTest, DroppingARunOrEverythingCountsWhatWasDropped) {
  TaskQueue queue;
  for (std::uint64_t id : {1, 2}) queue.Push("a", {id, {}, nullptr});
  queue.Push("b", {3, {}, nullptr});
  EXPECT_EQ(queue.DropRun("a", nullptr), 2);
  EXPECT_EQ(queue.DropRun("a", nullptr), 0);
  EXPECT_EQ(queue.size(), 1);
  EXPECT_EQ(queue.Clear(), 1);
  EXPECT_TRUE(queue.empty());
}

TEST(TaskQueueTest, CountsTheBytesOfTheGenomesItHolds) {
  TaskQueue queue;
  queue.Push("a", {1, Genome(10, 0.0), nullptr});
  queue.Push("a", {2, Genome(5, 0.0), nullptr});
  queue.Push("b", {3, Genome(2, 0.0), nullptr});
  EXPECT_EQ(queue.genome_bytes(), 17 * sizeof(double));
  EXPECT_EQ(queue.Pop().second.genome.size(), 10u);
  EXPECT_EQ(queue.genome_bytes(), 7 * sizeof(double));
  EXPECT_EQ(queue.DropRun("a", nullptr), 1);
  EXPECT_EQ(queue.genome_bytes(), 2 * sizeof(double));
  queue.Clear();
  EXPECT_EQ(queue.genome_bytes(), 0u);
}

}  // namespace
}  // namespace cgnp
