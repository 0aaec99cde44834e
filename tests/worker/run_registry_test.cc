// RunRegistry (worker/service/run_registry.h): which runs a worker serves, and what tasks
// of unknown or rejected runs get. Plain definition messages, no DDS.
#include "service/run_registry.h"

#include <gtest/gtest.h>

#include <set>

#include "test_run.h"
#include "util/hash.h"

namespace cgnp {
namespace {

using Change = RunRegistry::Change;
using Lookup = RunRegistry::Lookup;

RunRegistry Registry() { return RunRegistry(kBuildFingerprint, cgnp_WIRE_PROTOCOL_VERSION); }

// `msg` with another evaluation seed, hashed again as anyone can.
dds::RunDefinitionMsg Reseeded(dds::RunDefinitionMsg msg, std::uint64_t seed) {
  pb::RunDefinition definition;
  definition.ParseFromString(msg.definition);
  definition.set_evaluation_seed(seed);
  msg.definition = definition.SerializeAsString();
  msg.content_hash = Fnv1a64(msg.definition);
  return msg;
}

// A writer-liveness answer: the writers in `alive` are there.
RunRegistry::WriterAlive Alive(std::set<dds_instance_handle_t> alive) {
  return [alive](dds_instance_handle_t h) { return alive.count(h) > 0; };
}

TEST(RunRegistryTest, ARunIsLearnedOnceAndServedUnderItsHashOnly) {
  RunRegistry runs = Registry();
  const dds::RunDefinitionMsg msg = testing_run::DefinitionMsg("r1");
  EXPECT_EQ(runs.Find("r1", msg.content_hash).error, "unknown run r1");
  const Change learned = runs.Apply(msg);
  EXPECT_EQ(learned.kind, Change::kLearned);
  EXPECT_NE(learned.text.find("run r1 (definition " + Hex64(msg.content_hash) + ") 'unit test': "), std::string::npos)
      << learned.text;
  EXPECT_EQ(runs.Apply(msg).kind, Change::kNone) << "the same definition again";
  const Lookup ready = runs.Find("r1", msg.content_hash);
  EXPECT_EQ(ready.kind, Lookup::kReady);
  ASSERT_NE(ready.evaluator, nullptr);
  const Lookup other = runs.Find("r1", 0x1234);
  EXPECT_EQ(other.kind, Lookup::kUnknown);
  EXPECT_EQ(other.error, "run definition 0000000000001234 not known");
}

TEST(RunRegistryTest, ADisposedRunIsForgottenOnce) {
  RunRegistry runs = Registry();
  const dds::RunDefinitionMsg msg = testing_run::DefinitionMsg("r1");
  runs.Apply(msg);
  const dds::RunDefinitionMsg gone{.run_id = "r1", .alive = false};
  EXPECT_EQ(runs.Apply(gone).kind, Change::kForgotten);
  EXPECT_EQ(runs.Apply(gone).kind, Change::kNone);
  EXPECT_EQ(runs.Find("r1", msg.content_hash).kind, Lookup::kUnknown);
  EXPECT_EQ(runs.Apply(dds::RunDefinitionMsg{.run_id = "r2"}).kind, Change::kNone) << "a state change without data";
}

TEST(RunRegistryTest, AnotherBuildOrProtocolIsRejectedWithTheReason) {
  RunRegistry runs = Registry();
  dds::RunDefinitionMsg build = testing_run::DefinitionMsg("r1");
  build.build_fingerprint = "elsewhere";
  const Change rejected = runs.Apply(build);
  EXPECT_EQ(rejected.kind, Change::kRejected);
  EXPECT_NE(rejected.text.find("needs build 'elsewhere'; this worker is '"), std::string::npos) << rejected.text;
  const Lookup lookup = runs.Find("r1", build.content_hash);
  EXPECT_EQ(lookup.kind, Lookup::kRejected) << "tasks get error results at once, not after a wait";
  EXPECT_EQ(lookup.error, rejected.text);

  dds::RunDefinitionMsg protocol = testing_run::DefinitionMsg("r2");
  protocol.protocol_version = cgnp_WIRE_PROTOCOL_VERSION + 1;
  EXPECT_NE(runs.Apply(protocol).text.find("needs protocol " + std::to_string(cgnp_WIRE_PROTOCOL_VERSION + 1)),
            std::string::npos);
}

TEST(RunRegistryTest, BadDefinitionsAreRejected) {
  RunRegistry runs = Registry();
  dds::RunDefinitionMsg garbage = testing_run::DefinitionMsg("r1");
  garbage.definition = "\xff\xff\xff";
  garbage.content_hash = Fnv1a64(garbage.definition);
  EXPECT_NE(runs.Apply(garbage).text.find(": the definition does not parse"), std::string::npos);

  dds::RunDefinitionMsg misnamed = testing_run::DefinitionMsg("r2");
  misnamed.run_id = "r3";
  EXPECT_NE(runs.Apply(misnamed).text.find(": the definition names run 'r2'"), std::string::npos);

  dds::RunDefinitionMsg length = testing_run::DefinitionMsg("r4");
  pb::RunDefinition definition;
  ASSERT_TRUE(definition.ParseFromString(length.definition));
  definition.set_genome_length(3);
  length.definition = definition.SerializeAsString();
  length.content_hash = Fnv1a64(length.definition);
  const Change wrong_length = runs.Apply(length);
  EXPECT_EQ(wrong_length.kind, Change::kRejected);
  EXPECT_NE(wrong_length.text.find("genome_length 3, but the network has"), std::string::npos) << wrong_length.text;
  EXPECT_EQ(runs.Find("r4", length.content_hash).kind, Lookup::kRejected);
}

TEST(RunRegistryTest, ANewDefinitionReplacesTheOld) {
  RunRegistry runs = Registry();
  dds::RunDefinitionMsg bad = testing_run::DefinitionMsg("r1");
  bad.build_fingerprint = "elsewhere";
  runs.Apply(bad);
  const dds::RunDefinitionMsg good = testing_run::DefinitionMsg("r1");
  EXPECT_EQ(runs.Apply(good).kind, Change::kNone) << "same hash as the rejected one: nothing new";
  dds::RunDefinitionMsg fixed = Reseeded(good, 2);
  EXPECT_EQ(runs.Apply(fixed).kind, Change::kLearned);
  EXPECT_EQ(runs.Find("r1", fixed.content_hash).kind, Lookup::kReady);
  EXPECT_EQ(runs.Find("r1", good.content_hash).kind, Lookup::kUnknown);
}

TEST(RunRegistryTest, ADefinitionWhoseBytesDoNotHashToItsHashIsDroppedAndCounted) {
  RunRegistry runs = Registry();
  dds::RunDefinitionMsg tampered = Reseeded(testing_run::DefinitionMsg("r1"), 7);
  tampered.content_hash = testing_run::DefinitionMsg("r1").content_hash;   // the real run's hash, other bytes
  const Change change = runs.Apply(tampered);
  EXPECT_EQ(change.kind, Change::kMismatch);
  EXPECT_NE(change.text.find("its bytes hash to " + Hex64(Fnv1a64(tampered.definition))), std::string::npos);
  EXPECT_EQ(runs.mismatched_definitions(), 1u);
  EXPECT_EQ(runs.Find("r1", tampered.content_hash).kind, Lookup::kUnknown) << "never learned";
}

TEST(RunRegistryTest, ARunIsBoundToItsFirstPublisherWhileItsWriterLives) {
  RunRegistry runs = Registry();
  dds::RunDefinitionMsg real = testing_run::DefinitionMsg("r1");
  real.publication_handle = 1;
  ASSERT_EQ(runs.Apply(real, "coordinator", Alive({1, 2})).kind, Change::kLearned);

  dds::RunDefinitionMsg forged = Reseeded(real, 7);   // a valid hash: anyone can compute it
  forged.publication_handle = 2;
  EXPECT_EQ(runs.Apply(forged, "rogue", Alive({1, 2})).kind, Change::kForeign);
  const dds::RunDefinitionMsg dispose{.run_id = "r1", .alive = false, .publication_handle = 2};
  EXPECT_EQ(runs.Apply(dispose, "rogue", Alive({1, 2})).kind, Change::kForeign);
  EXPECT_EQ(runs.foreign_definitions(), 2u);
  EXPECT_EQ(runs.Find("r1", real.content_hash, "coordinator").kind, Lookup::kReady) << "unchanged";
  EXPECT_EQ(runs.Find("r1", real.content_hash, "rogue").kind, Lookup::kForeign) << "its tasks are not served";
  EXPECT_EQ(runs.Find("r1", forged.content_hash, "rogue").kind, Lookup::kForeign);

  // Once the publisher's writer is gone, the run is forgotten and its id free again.
  const auto gone = runs.ForgetGone(Alive({2}));
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0].first, "r1");
  EXPECT_EQ(runs.Apply(forged, "rogue", Alive({2})).kind, Change::kLearned);
}

TEST(RunRegistryTest, OnlyThePublishersDisposeForgetsTheRun) {
  RunRegistry runs = Registry();
  dds::RunDefinitionMsg real = testing_run::DefinitionMsg("r1");
  real.publication_handle = 1;
  runs.Apply(real, "coordinator", Alive({1}));
  const dds::RunDefinitionMsg own_dispose{.run_id = "r1", .alive = false, .publication_handle = 1};
  const Change change = runs.Apply(own_dispose, "", Alive({1}));
  EXPECT_EQ(change.kind, Change::kForgotten);
  EXPECT_NE(change.forgotten, nullptr) << "its queued tasks are dropped";
}

TEST(RunRegistryTest, BeyondItsRunsANewRunIsDroppedAndCountedAndNoKnownRunIsDisplaced) {
  RunRegistry runs = Registry();
  for (size_t i = 0; i < RunRegistry::kMaxRuns; ++i) {
    dds::RunDefinitionMsg garbage = testing_run::DefinitionMsg("r" + std::to_string(i));
    garbage.definition = "\xff\xff\xff";   // rejected runs take a place too
    garbage.content_hash = Fnv1a64(garbage.definition);
    ASSERT_EQ(runs.Apply(garbage).kind, Change::kRejected);
  }
  const Change full = runs.Apply(testing_run::DefinitionMsg("late"));
  EXPECT_EQ(full.kind, Change::kFull);
  EXPECT_NE(full.text.find("knows 64 runs already"), std::string::npos) << full.text;
  EXPECT_EQ(runs.full_definitions(), 1u);
  EXPECT_EQ(runs.Find("late", testing_run::DefinitionMsg("late").content_hash).kind, Lookup::kUnknown);

  dds::RunDefinitionMsg gone = testing_run::DefinitionMsg("r0");
  gone.alive = false;
  ASSERT_EQ(runs.Apply(gone).kind, Change::kForgotten);
  EXPECT_EQ(runs.Apply(testing_run::DefinitionMsg("late")).kind, Change::kLearned) << "room once a run ended";
}

}  // namespace
}  // namespace cgnp
