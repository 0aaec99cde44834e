// The message round trip (common/dds/message_conversion.h): plain message -> generated IDL
// struct -> plain message gives the message back, field for field, and key-only samples
// give the key and liveliness only. No DDS entity.
#include "dds/message_conversion.h"

#include <cmath>

#include <gtest/gtest.h>

namespace cgnp::dds {
namespace {

dds_sample_info_t Info(bool valid_data = true, dds_instance_state_t state = DDS_IST_ALIVE,
                       dds_instance_handle_t writer = 42) {
  dds_sample_info_t info{};
  info.valid_data = valid_data;
  info.instance_state = state;
  info.publication_handle = writer;
  return info;
}

TEST(MessageConversionTest, RunDefinitionRoundTrips) {
  RunDefinitionMsg m{"run-1", 0xfedcba9876543210ull, "build x", 7, std::string("bin\0ary", 7), true, 42};
  EXPECT_EQ(FromIdl(ToIdl(m), Info()), m);
}

TEST(MessageConversionTest, TaskBatchRoundTripsWithEveryGenomeBitForBit) {
  TaskBatchMsg m{"worker:1", "run-1", 99, {{1, {0.1, -0.0, 1e308}}, {2, {}}, {3, {5e-324}, 4, 9}}, 42};   // 3: a shot slice
  const IdlTaskBatch idl(m);
  const TaskBatchMsg back = FromIdl(idl.sample(), Info());
  EXPECT_EQ(back, m);
  EXPECT_TRUE(std::signbit(back.tasks[0].genome[1])) << "-0.0 kept";
}

TEST(MessageConversionTest, ResultBatchRoundTripsAndTakesItsWriterFromTheSampleInfo) {
  ResultBatchMsg m{"run-1", "worker:1",
                   {{1, true, 0.25, "", 0.5, {{"saves", 3}, {"goals", 1}}},
                    {2, false, 0, "bad genome", 0.01, {}},
                    {3, true, 0, "", 0.1, {}, {0.5, -0.0, 5e-324}}},   // a shot slice's records
                   77};
  const IdlResultBatch idl(m);
  const ResultBatchMsg back = FromIdl(idl.sample(), Info(true, DDS_IST_ALIVE, 77));
  EXPECT_EQ(back, m);
  EXPECT_EQ(back.results[0].metrics[0].first, "saves") << "metrics keep their order";
}

TEST(MessageConversionTest, WorkerStatusRoundTrips) {
  WorkerStatusMsg m{"worker:1", "host", 1234, 4, 128, 17, 100000000000ull, "build x", 2, true, 42, 7, "excess 7"};
  EXPECT_EQ(FromIdl(ToIdl(m), Info()), m);
}

TEST(MessageConversionTest, ProgressRoundTrips) {
  const Progress m{.run_id = "run-1",
                   .name = "defending",
                   .phase = "ga",
                   .generation = 3,
                   .generations = 40,
                   .best = 0.75,
                   .mean = 0.5,
                   .evaluations_done = 1200,
                   .evaluations_total = 4800,
                   .workers_alive = 8,
                   .elapsed_s = 12.5,
                   .eta_s = -1,
                   .message = "ok",
                   .samples_dropped = 5,
                   .publication_handle = 42,
                   .worker_samples_dropped = 6};
  EXPECT_EQ(FromIdl(ToIdl(m), Info()), m);
}

TEST(MessageConversionTest, GenerationRoundTrips) {
  const GenerationMsg m{.run_id = "run-1",
                        .generation = 42,
                        .phase = "hill_climbing",
                        .best = 0.75,
                        .mean = -0.5,
                        .min = -1e300,
                        .evaluations = 123456789012ull,
                        .publication_handle = 42};
  EXPECT_EQ(FromIdl(ToIdl(m), Info()), m);
}

TEST(MessageConversionTest, AKeyOnlySampleGivesTheKeyAndLivelinessOnly) {
  WorkerStatusMsg status{"worker:1", "host", 1, 2, 3, 4, 5, "build", 2, true, 0};
  const WorkerStatusMsg gone = FromIdl(ToIdl(status), Info(false, DDS_IST_NOT_ALIVE_DISPOSED, 9));
  EXPECT_EQ(gone, (WorkerStatusMsg{.worker_id = "worker:1", .alive = false, .publication_handle = 9}));

  RunDefinitionMsg run{"run-1", 5, "build", 2, "def", true};
  const RunDefinitionMsg ended = FromIdl(ToIdl(run), Info(false, DDS_IST_NOT_ALIVE_NO_WRITERS));
  EXPECT_EQ(ended, (RunDefinitionMsg{.run_id = "run-1", .alive = false, .publication_handle = 42}));

  cgnp_Progress bare{};   // a key-only sample may come without any string
  const Progress p = FromIdl(bare, Info(false, DDS_IST_NOT_ALIVE_DISPOSED));
  EXPECT_EQ(p.run_id, "");
  EXPECT_FALSE(p.alive);
}

}  // namespace
}  // namespace cgnp::dds
