// Nested networks with alternatives (common/cgnp/nodes/sub_network.h): the seeds of an
// earlier stage offered to the stage that nests them, one gene choosing which runs.
#include "cgnp/nodes/sub_network.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "cgnp/effective_genome.h"
#include "cgnp/genome.h"
#include "cgnp/network_io.h"
#include "command_runner.h"
#include "network_builder.h"
#include "util/input_error.h"

namespace cgnp {
namespace {

using cgnp::testing::TempDir;

std::string Wheels(double speed) {
  return "nodes { connections: 0 set_wheels { speed_left: " + std::to_string(speed) +
         " speed_right: " + std::to_string(speed) + " } }";
}

// A stage folder as `train --seeds 3` leaves it: the chosen seed's network as best.textproto
// (a copy of seed_1's) and every seed's in seed_<S>/.
struct StageFolder {
  StageFolder() {
    for (const char* seed : {"seed_1", "seed_2", "seed_3"}) std::filesystem::create_directories(dir / seed);
    dir.File("best.textproto", Wheels(0.5));
    dir.File("seed_1/best.textproto", Wheels(0.5));
    dir.File("seed_2/best.textproto", Wheels(-0.25));
    dir.File("seed_3/best.textproto", Wheels(0.5));   // the same network as seed_1: dropped
  }
  std::string Parent(const std::string& network_fields) const {
    return dir.File("parent.textproto", "nodes { connections: 0 network { " + network_fields + " } }");
  }
  TempDir dir;
};

double LeftWheelAfterOneExecution(const Network& templ, const Genome& genome) {
  auto network = Decode(templ, genome);
  FixedEnvironment env;
  ExecutionContext ctx{env, pb::TARGET_BALL, nullptr, 1};
  network->Execute(ctx);
  return env.left();
}

TEST(SubNetworkTest, DistinctAlternativesAddOneChoiceGeneThatPicksTheNetworkThatRuns) {
  StageFolder stage;
  auto templ = LoadNetwork(stage.Parent(R"(file: "best.textproto" alternative_files: "seed_*/best.textproto")"));
  const std::vector<GeneInfo> genes = ListGenes(*templ);
  ASSERT_EQ(genes.size(), 1u);
  EXPECT_EQ(genes[0].name, "nodes[0].network.choice");
  EXPECT_EQ(genes[0].alleles.size(), 2u);   // the source and seed_2; seed_1 and seed_3 equal the source
  EXPECT_EQ(Encode(*templ), Genome{0});
  EXPECT_DOUBLE_EQ(LeftWheelAfterOneExecution(*templ, {0}), 0.5);
  EXPECT_DOUBLE_EQ(LeftWheelAfterOneExecution(*templ, {1}), -0.25);
}

TEST(SubNetworkTest, APatternMatchingNothingIsNoGene) {
  StageFolder stage;
  auto templ = LoadNetwork(stage.Parent(R"(file: "best.textproto" alternative_files: "seed_*/none.textproto")"));
  EXPECT_TRUE(ListGenes(*templ).empty());
}

TEST(SubNetworkTest, ASavedNetworkCarriesItsAlternativesAndItsChoice) {
  StageFolder stage;
  auto templ = LoadNetwork(stage.Parent(R"(file: "best.textproto" alternative_files: "seed_*/best.textproto")"));
  auto trained = Decode(*templ, {1});
  // Written out in full, as run definitions and trained networks are: readable anywhere.
  const std::string saved = stage.dir.File("saved.textproto", NetworkToText(NetworkToProto(*trained, true)));
  std::filesystem::remove_all(stage.dir / "seed_2");
  auto reloaded = LoadNetwork(saved);
  EXPECT_EQ(Encode(*reloaded), Genome{1});
  EXPECT_DOUBLE_EQ(LeftWheelAfterOneExecution(*reloaded, {1}), -0.25);
  // With references kept, the patterns and the choice are written as given.
  const std::string text = NetworkToText(NetworkToProto(*trained, false));
  EXPECT_NE(text.find("alternative_files: \"seed_*/best.textproto\""), std::string::npos) << text;
  EXPECT_NE(text.find("choice: 1"), std::string::npos) << text;
}

TEST(SubNetworkTest, AnUnreachableNodesChoiceCountsAsTheSource) {
  StageFolder stage;
  const std::string parent = stage.dir.File("parent.textproto", R"(
    nodes { connections: [1, 2] optimize_connections: true branch { take: 0 } }
    nodes { connections: 0 network { file: "best.textproto" alternative_files: "seed_*/best.textproto" } }
    nodes { connections: 0 network { file: "best.textproto" alternative_files: "seed_*/best.textproto" } })");
  auto templ = LoadNetwork(parent);
  ASSERT_EQ(ListGenes(*templ).size(), 4u);   // node 0's two connections, then the two choices
  const EffectiveGenome effective(*templ);
  EXPECT_EQ(effective.Of({1, 1, 1, 1}), (Genome{1, 1, 1, 0}));
  EXPECT_EQ(effective.Of({2, 2, 1, 1}), (Genome{2, 2, 0, 1}));
}

TEST(SubNetworkTest, BadAlternativesNameTheField) {
  StageFolder stage;
  auto error_of = [&](const std::string& fields) -> std::string {
    try {
      LoadNetwork(stage.Parent(fields));
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_NE(error_of(R"(file: "best.textproto" alternative_files: "seed_*/best.textproto" optimize: true)")
                .find("nodes[0].network: alternatives are for pre-trained networks"),
            std::string::npos);
  EXPECT_NE(error_of(R"(file: "best.textproto" alternative_files: "seed_*/best.textproto" choice: 2)")
                .find("nodes[0].network.choice: 2 is not in 0..1"),
            std::string::npos);
  EXPECT_NE(error_of(R"(file: "best.textproto" alternative_files: "seed_*/best.textproto"
                        alternatives { nodes { connections: 0 set_wheels {} } })")
                .find("nodes[0].network: give alternatives or alternative_files, not both"),
            std::string::npos);
  EXPECT_NE(error_of(R"(file: "best.textproto" alternative_files: "${CGNP_NOT_SET_ANYWHERE}/x")")
                .find("nodes[0].network.alternative_files[0]"),
            std::string::npos);
}

}  // namespace
}  // namespace cgnp
