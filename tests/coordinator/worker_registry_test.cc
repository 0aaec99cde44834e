// WorkerRegistry (coordinator/worker_registry.h): which workers may be given tasks, and
// which tasks they give back when they go or are quarantined. Plain statuses, no DDS.
#include "worker_registry.h"

#include <gtest/gtest.h>

#include <set>

namespace cgnp {
namespace {

constexpr char kBuild[] = "build-1";
constexpr int kProtocol = 4;

dds::WorkerStatusMsg Status(const std::string& id, dds_instance_handle_t writer = 1) {
  dds::WorkerStatusMsg s;
  s.worker_id = id;
  s.threads = 2;
  s.capacity = 64;
  s.build_fingerprint = kBuild;
  s.protocol_version = kProtocol;
  s.publication_handle = writer;
  return s;
}

dds::WorkerStatusMsg Gone(const std::string& id, dds_instance_handle_t writer = 1) {
  dds::WorkerStatusMsg s;
  s.worker_id = id;
  s.alive = false;
  s.publication_handle = writer;
  return s;
}

// Every writer is there, or only those in `alive`.
bool AllAlive(dds_instance_handle_t) { return true; }
WorkerRegistry::WriterAlive Only(std::set<dds_instance_handle_t> alive) {
  return [alive](dds_instance_handle_t h) { return alive.count(h) > 0; };
}

auto Participant(const std::string& guid, int* calls = nullptr) {
  return [guid, calls] {
    if (calls) ++*calls;
    return guid;
  };
}

TEST(WorkerRegistryTest, AMatchingWorkerJoinsOnceAndIsEligible) {
  WorkerRegistry registry(kBuild, kProtocol);
  int lookups = 0;
  EXPECT_TRUE(registry.Observe(Status("a"), Participant("P", &lookups), AllAlive).joined);
  EXPECT_FALSE(registry.Observe(Status("a"), Participant("P", &lookups), AllAlive).joined) << "a heartbeat is no join";
  EXPECT_EQ(lookups, 1) << "the participant is looked up for the first status of a writer only";
  ASSERT_NE(registry.Find("a"), nullptr);
  EXPECT_TRUE(WorkerRegistry::Eligible(*registry.Find("a")));
  EXPECT_EQ(registry.Find("a")->participant, "P");
  EXPECT_EQ(registry.eligible_count(), 1);
}

TEST(WorkerRegistryTest, AnotherBuildOrProtocolIsIgnoredAndSaidOnce) {
  WorkerRegistry registry(kBuild, kProtocol);
  dds::WorkerStatusMsg other_build = Status("b");
  other_build.build_fingerprint = "build-2";
  const WorkerRegistry::Change first = registry.Observe(other_build, Participant("P"), AllAlive);
  EXPECT_FALSE(first.joined);
  EXPECT_EQ(first.ignored, "build \"build-2\" differs from \"build-1\"");
  EXPECT_EQ(registry.Observe(other_build, Participant("P"), AllAlive).ignored, "") << "said once";

  dds::WorkerStatusMsg other_protocol = Status("c");
  other_protocol.protocol_version = 3;
  EXPECT_EQ(registry.Observe(other_protocol, Participant("Q"), AllAlive).ignored, "protocol 3, not 4");

  dds::WorkerStatusMsg no_capacity = Status("d");
  no_capacity.capacity = 0;
  EXPECT_FALSE(registry.Observe(no_capacity, Participant("R"), AllAlive).joined);
  EXPECT_EQ(registry.eligible_count(), 0);
  EXPECT_EQ(registry.ignored_count(), 3u);
}

TEST(WorkerRegistryTest, AWorkerThatGoesReleasesItsTasksAndIsUnmatched) {
  WorkerRegistry registry(kBuild, kProtocol);
  registry.Observe(Status("a"), Participant("P"), AllAlive);
  WorkerRegistry::Worker& w = *registry.Find("a");
  w.matched = true;
  w.in_flight = {3, 5};
  const WorkerRegistry::Change change = registry.Observe(Gone("a"), Participant("unused"), AllAlive);
  EXPECT_TRUE(change.gone);
  EXPECT_EQ(change.released, (std::set<std::uint64_t>{3, 5}));
  EXPECT_TRUE(w.in_flight.empty());
  EXPECT_FALSE(w.matched) << "its reader went with it";
  EXPECT_FALSE(WorkerRegistry::Eligible(w));
  EXPECT_FALSE(registry.Observe(Gone("a"), Participant("unused"), AllAlive).gone) << "gone once";
  EXPECT_TRUE(registry.Observe(Status("a"), Participant("P"), AllAlive).joined) << "back";
}

TEST(WorkerRegistryTest, ARestartUnderTheSameIdWaitsForItsNewReader) {
  WorkerRegistry registry(kBuild, kProtocol);
  registry.Observe(Status("a", 1), Participant("P"), AllAlive);
  registry.Find("a")->matched = true;
  registry.Observe(Status("a", 1), Participant("P"), AllAlive);
  EXPECT_TRUE(registry.Find("a")->matched) << "same writer, same participant";
  registry.Observe(Status("a", 2), Participant("P2"), Only({2}));
  EXPECT_FALSE(registry.Find("a")->matched) << "a new participant: no task before its reader matches";
  EXPECT_EQ(registry.Find("a")->participant, "P2");
}

TEST(WorkerRegistryTest, AStateChangeWithoutDataChangesNothingButLiveliness) {
  WorkerRegistry registry(kBuild, kProtocol);
  registry.Observe(Status("a"), Participant("P"), AllAlive);
  dds::WorkerStatusMsg bare;
  bare.worker_id = "a";
  EXPECT_FALSE(registry.Observe(bare, Participant("other"), AllAlive).joined);
  EXPECT_TRUE(WorkerRegistry::Eligible(*registry.Find("a")));
  EXPECT_EQ(registry.Find("a")->participant, "P");
}

TEST(WorkerRegistryTest, QuarantineIsForGoodAndReleasesTasks) {
  WorkerRegistry registry(kBuild, kProtocol);
  registry.Observe(Status("a"), Participant("P"), AllAlive);
  registry.Observe(Status("b"), Participant("Q"), AllAlive);
  registry.Find("b")->in_flight = {7};
  std::set<std::uint64_t> released;
  ASSERT_TRUE(registry.Quarantine("b", released));
  EXPECT_EQ(released, (std::set<std::uint64_t>{7}));
  EXPECT_FALSE(registry.Quarantine("b", released)) << "already";
  ASSERT_TRUE(registry.Quarantine("never-seen", released));
  EXPECT_TRUE(released.empty());
  EXPECT_EQ(registry.quarantined(), (std::vector<std::string>{"b", "never-seen"})) << "in the order caught";
  registry.Observe(Status("b"), Participant("Q"), AllAlive);
  EXPECT_FALSE(WorkerRegistry::Eligible(*registry.Find("b"))) << "a new status does not lift it";
  EXPECT_EQ(registry.eligible_count(), 1);
}

TEST(WorkerRegistryTest, AnotherWriterClaimingALiveWorkersIdChangesNothing) {
  WorkerRegistry registry(kBuild, kProtocol);
  registry.Observe(Status("a", 1), Participant("P"), AllAlive);
  registry.Find("a")->matched = true;
  registry.Find("a")->in_flight = {7};
  const WorkerRegistry::Change hijack = registry.Observe(Status("a", 2), Participant("ROGUE"), Only({1, 2}));
  EXPECT_TRUE(hijack.impostor);
  EXPECT_FALSE(registry.Observe(Gone("a", 2), Participant("ROGUE"), Only({1, 2})).gone) << "its dispose neither";
  const WorkerRegistry::Worker* w = registry.Find("a");
  EXPECT_EQ(w->participant, "P");
  EXPECT_TRUE(w->matched && w->alive);
  EXPECT_EQ(w->in_flight, std::set<std::uint64_t>{7});
  EXPECT_EQ(registry.impostor_statuses(), 2u);
}

TEST(WorkerRegistryTest, ARivalWriterIsKeptAndMayBePromoted) {
  WorkerRegistry registry(kBuild, kProtocol);
  registry.Observe(Status("a", 1), Participant("FLOOD"), AllAlive);
  dds::WorkerStatusMsg real = Status("a", 2);
  real.capacity = 16;
  registry.Observe(real, Participant("P"), Only({1, 2}));
  EXPECT_EQ(registry.Find("a")->rival_participant, "P");
  registry.Promote("a");
  const WorkerRegistry::Worker* w = registry.Find("a");
  EXPECT_EQ(w->participant, "P");
  EXPECT_EQ(w->status.capacity, 16);
  EXPECT_TRUE(w->rival_participant.empty());
  EXPECT_TRUE(registry.Observe(Status("a", 1), Participant("FLOOD"), Only({1, 2})).impostor) << "now the other is";
}

TEST(WorkerRegistryTest, AWorkerWhoseWriterWentWithoutAWordExpiresAndItsIdIsFreeAgain) {
  WorkerRegistry registry(kBuild, kProtocol);
  registry.Observe(Status("a", 1), Participant("P"), AllAlive);
  registry.Find("a")->in_flight = {7, 8};
  EXPECT_TRUE(registry.Expire(Only({1})).empty());
  const auto expired = registry.Expire(Only({}));
  ASSERT_EQ(expired.size(), 1u);
  EXPECT_EQ(expired[0].first, "a");
  EXPECT_EQ(expired[0].second.released, (std::set<std::uint64_t>{7, 8}));
  EXPECT_TRUE(registry.Expire(Only({})).empty()) << "once";
  EXPECT_TRUE(registry.Observe(Status("a", 2), Participant("P2"), Only({2})).joined) << "restarted under its id";
  EXPECT_EQ(registry.Find("a")->participant, "P2");
}

TEST(WorkerRegistryTest, AFullRegistryRefusesNewIdsAndMakesRoomFromGoneWorkersOnly) {
  WorkerRegistry registry(kBuild, kProtocol, 3);
  for (const char* id : {"a", "b", "c"}) registry.Observe(Status(id), Participant("P"), AllAlive);
  const WorkerRegistry::Change refused = registry.Observe(Status("d", 2), Participant("Q"), AllAlive);
  EXPECT_TRUE(refused.refused);
  EXPECT_EQ(registry.Find("d"), nullptr);
  EXPECT_EQ(registry.size(), 3u);
  EXPECT_EQ(registry.refused_statuses(), 1u);
  EXPECT_FALSE(registry.Observe(Gone("zz", 3), Participant("R"), AllAlive).refused) << "a dispose adds nothing";
  EXPECT_EQ(registry.Find("zz"), nullptr);

  // A worker that holds a task, or is quarantined, keeps its place when it goes; one that
  // holds nothing makes room.
  registry.Find("a")->in_flight.insert(7);
  std::set<std::uint64_t> released;
  ASSERT_TRUE(registry.Quarantine("b", released));
  registry.Observe(Gone("b"), Participant("P"), AllAlive);
  EXPECT_TRUE(registry.Observe(Status("d", 2), Participant("Q"), AllAlive).refused) << "nobody gone holds nothing";
  registry.Observe(Gone("c"), Participant("P"), AllAlive);
  EXPECT_TRUE(registry.Observe(Status("d", 2), Participant("Q"), AllAlive).joined);
  EXPECT_EQ(registry.Find("c"), nullptr) << "forgotten to make room";
  EXPECT_NE(registry.Find("a"), nullptr);
  EXPECT_TRUE(registry.Find("b")->quarantined);
  EXPECT_EQ(registry.refused_statuses(), 2u);
  EXPECT_TRUE(registry.Observe(Status("c"), Participant("P"), AllAlive).refused) << "full again";
}

}  // namespace
}  // namespace cgnp
