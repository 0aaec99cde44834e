// ResultAdmission (coordinator/result_admission.h): which results are believed, and what
// each does to the schedule. Plain messages, no DDS.
#include "result_admission.h"

#include <cmath>

#include <gtest/gtest.h>

namespace cgnp {
namespace {

using Verdict = ResultAdmission::Verdict;

const auto kT0 = DispatchSchedule::Clock::time_point{} + std::chrono::seconds(1000);

class ResultAdmissionTest : public testing::Test {
 protected:
  ResultAdmissionTest() : schedule_(Settings()), admission_("run-1", 2), registry_("b", 1) {
    for (const char* id : {"a", "b"}) {
      dds::WorkerStatusMsg s;
      s.worker_id = id;
      s.threads = 2;   // a window of 4: room for every task
      s.capacity = 8;
      s.build_fingerprint = "b";
      s.protocol_version = 1;
      registry_.Observe(s, [id] { return std::string("participant ") + id; }, [](dds_instance_handle_t) { return true; });
    }
    for (std::uint64_t id : {11, 12, 13}) tasks_.push_back({id, {1.0, 2.0}});
    schedule_.Begin(tasks_);
    schedule_.Assign(registry_, {"a"}, kT0);   // every task to a
  }

  static pb::DispatchSettings Settings() {
    pb::DispatchSettings s;
    s.set_batch_size(16);
    s.set_reassign_bound_s(5);
    return s;
  }

  static dds::ResultMsg Ok(std::uint64_t task_id, double fitness) {
    dds::ResultMsg r;
    r.task_id = task_id;
    r.ok = true;
    r.fitness = fitness;
    r.seconds = 0.5;
    r.metrics = {{"saves", 3}};
    return r;
  }

  static dds::ResultMsg Error(std::uint64_t task_id) {
    dds::ResultMsg r;
    r.task_id = task_id;
    r.error = "bad genome";
    return r;
  }

  Verdict Admit(const dds::ResultMsg& r, const std::string& worker) {
    return admission_.Admit(r, worker, registry_, schedule_);
  }

  nlohmann::json Counters() const {
    nlohmann::json counters = nlohmann::json::object();
    admission_.AddCounters(counters);
    return counters;
  }

  std::vector<EvaluationTask> tasks_;
  DispatchSchedule schedule_;
  ResultAdmission admission_;
  WorkerRegistry registry_;
};

TEST_F(ResultAdmissionTest, AnOkResultCompletesItsTaskInItsPlace) {
  EXPECT_EQ(Admit(Ok(12, 7.5), "a"), Verdict::kAccepted);
  EXPECT_EQ(registry_.Find("a")->in_flight, (std::set<std::uint64_t>{11, 13})) << "its slot is free again";
  EXPECT_TRUE(schedule_.state(1).done);
  EXPECT_EQ(Admit(Ok(11, 1), "a"), Verdict::kAccepted);
  EXPECT_EQ(Admit(Ok(13, 2), "a"), Verdict::kAccepted);
  const std::vector<TaskResult> results = schedule_.Finish();
  EXPECT_TRUE(results[1].ok);
  EXPECT_EQ(results[1].fitness, 7.5);
  EXPECT_EQ(results[1].worker, "a");
  EXPECT_EQ(results[1].metrics, (std::map<std::string, double>{{"saves", 3}}));
  EXPECT_DOUBLE_EQ(schedule_.Deadline(), 5) << "0.5 s evaluations keep the bound";
}

TEST_F(ResultAdmissionTest, TheFirstResultWinsLaterCopiesAreDuplicates) {
  EXPECT_EQ(Admit(Ok(11, 1), "a"), Verdict::kAccepted);
  EXPECT_EQ(Admit(Ok(11, 99), "a"), Verdict::kDuplicate);
  EXPECT_EQ(Counters()["duplicate_results"], 1);
  EXPECT_EQ(schedule_.Finish()[0].fitness, 1);
}

TEST_F(ResultAdmissionTest, MalformedUnknownAndUnsolicitedResultsAreDroppedAndCounted) {
  EXPECT_EQ(Admit(Ok(11, std::nan("")), "a"), Verdict::kMalformed);
  EXPECT_EQ(Admit(Ok(11, INFINITY), "a"), Verdict::kMalformed);
  dds::ResultMsg slice = Ok(11, 0);
  slice.block_records = {0.5, std::nan("")};
  EXPECT_EQ(Admit(slice, "a"), Verdict::kMalformed) << "a shot slice's record that is not finite";
  EXPECT_FALSE(schedule_.state(0).done) << "as if never received";
  EXPECT_EQ(Admit(Ok(99, 1), "a"), Verdict::kUnknownTask);
  EXPECT_EQ(Admit(Ok(12, 1), "b"), Verdict::kUnsolicited) << "12 was never sent to b";
  EXPECT_FALSE(schedule_.state(1).done);
  const nlohmann::json counters = Counters();
  EXPECT_EQ(counters["malformed_results"], 3);
  EXPECT_EQ(counters["unknown_task_results"], 1);
  EXPECT_EQ(counters["unsolicited_results"], 1);
  EXPECT_EQ(counters["failed_results"], 0);
}

TEST_F(ResultAdmissionTest, AnErrorResultRequeuesItsTaskUntilItFailsTooOften) {
  EXPECT_EQ(Admit(Error(11), "a"), Verdict::kFailed);
  EXPECT_EQ(schedule_.state(0).failures, 1);
  EXPECT_EQ(schedule_.pending(), (std::set<size_t>{0})) << "back in the queue";
  schedule_.Assign(registry_, {"b"}, kT0);
  EXPECT_THROW(Admit(Error(11), "b"), RunFailure) << "max_task_failures is 2";
  EXPECT_EQ(Counters()["failed_results"], 2);
}

TEST_F(ResultAdmissionTest, BatchesOfOtherRunsQuarantinedWorkersOrImpostorsAreDroppedWhole) {
  int lookups = 0;
  auto writer = [&](const std::string& guid) {
    return [&lookups, guid] {
      ++lookups;
      return guid;
    };
  };
  dds::ResultBatchMsg batch{"run-1", "a", {Ok(11, 1), Ok(12, 2)}, 5};
  EXPECT_TRUE(admission_.AdmitBatch(batch, registry_, writer("participant a")));
  EXPECT_FALSE(admission_.AdmitBatch(batch, registry_, writer("participant b"))) << "an impostor of a";

  dds::ResultBatchMsg foreign{"run-0", "a", {Ok(11, 1)}, 5};
  EXPECT_FALSE(admission_.AdmitBatch(foreign, registry_, writer("participant a")));

  dds::ResultBatchMsg stranger{"run-1", "never-advertised", {Ok(11, 1)}, 6};
  lookups = 0;
  EXPECT_TRUE(admission_.AdmitBatch(stranger, registry_, writer("x"))) << "judged result by result";
  EXPECT_EQ(lookups, 0) << "no participant to compare with";

  std::set<std::uint64_t> released;
  registry_.Quarantine("a", released);
  EXPECT_FALSE(admission_.AdmitBatch(batch, registry_, writer("participant a")));

  const nlohmann::json counters = Counters();
  EXPECT_EQ(counters["impostor_results"], 2);
  EXPECT_EQ(counters["foreign_run_results"], 1);
  EXPECT_EQ(counters["quarantined_results"], 2);
}

}  // namespace
}  // namespace cgnp
