#include "cgnp/genome.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cgnp/network_io.h"
#include "network_builder.h"
#include "util/input_error.h"

namespace cgnp {
namespace {

using testing::NetworkFromText;
using testing::SourcePath;

std::vector<std::string> GeneNames(const Network& network) {
  std::vector<std::string> names;
  for (const auto& gene : ListGenes(network)) names.push_back(gene.name);
  return names;
}

std::string Text(const Network& network) { return NetworkToText(NetworkToProto(network, true)); }

constexpr char kEverythingOptimised[] = R"(
  optimize_start: true
  nodes { optimize_repeats: true max_repeats: 4 optimize_connections: true connections: [1, 0]
          if_statement { variable: "AbsTargetAngle" comparison: GREATER compare: 81 } }
  nodes { connections: 0 optimize_connections: true
          set_wheels { speed_left: 0.25 speed_right: -0.5 } })";

TEST(GenomeTest, GenesFollowTheThesisOrder) {
  auto network = NetworkFromText(kEverythingOptimised);
  EXPECT_EQ(GeneNames(*network),
            (std::vector<std::string>{"start", "nodes[0].repeats", "nodes[0].connections[0]",
                                      "nodes[0].connections[1]", "nodes[0].comparison",
                                      "nodes[0].compare", "nodes[1].connections[0]",
                                      "nodes[1].speed_left", "nodes[1].speed_right"}));
  EXPECT_EQ(Encode(*network), (Genome{0, 1, 1, 0, 1, 81, 0, 0.25, -0.5}));
}

TEST(GenomeTest, FixedGenesStayOutOfTheGenome) {
  auto network = NetworkFromText(R"(
    nodes { connections: [1, 0] if_statement { variable: "AbsTargetAngle" optimize_comparison: false } }
    nodes { connections: 0 set_wheels { optimize_left: false optimize_right: false } })");
  EXPECT_EQ(GeneNames(*network), (std::vector<std::string>{"nodes[0].compare"}));
}

TEST(GenomeTest, SymmetricWheelsShareOneGene) {
  auto network = NetworkFromText(R"(nodes { connections: 0 set_wheels { speed_left: 0.3 movement: ROTATE } })");
  EXPECT_EQ(GeneNames(*network), (std::vector<std::string>{"nodes[0].speed"}));
}

TEST(GenomeTest, DecodeOfEncodeGivesTheSameNetwork) {
  for (const char* file : {"configs/thesis/appendix_a_target_pursuit.xml",
                           "configs/thesis/appendix_b_target_rotation.xml",
                           "configs/thesis/appendix_c_goal_defending.xml",
                           "configs/thesis/appendix_d_goal_keeper.xml"}) {
    auto network = LoadNetwork(SourcePath(file));
    EXPECT_EQ(Text(*Decode(*network, Encode(*network))), Text(*network)) << file;
  }
  auto network = NetworkFromText(kEverythingOptimised);
  EXPECT_EQ(Text(*Decode(*network, Encode(*network))), Text(*network));
}

TEST(GenomeTest, DecodeSetsEveryGene) {
  auto network = NetworkFromText(kEverythingOptimised);
  const Genome genome = {1, 4, 0, 1, 0, 12, 1, -1, 1};
  auto decoded = Decode(*network, genome);
  EXPECT_EQ(Encode(*decoded), genome);
  EXPECT_EQ(decoded->start(), 1);
  EXPECT_EQ(decoded->current(), 1);  // reset to its new start
  EXPECT_EQ(decoded->node(0).common.repeats, 4);
  EXPECT_EQ(Encode(*network)[0], 0);  // the template is untouched
}

TEST(GenomeTest, DecodeRejectsTheWrongLength) {
  auto network = NetworkFromText(kEverythingOptimised);
  EXPECT_THROW(Decode(*network, Genome(8, 0.0)), InputError);
  EXPECT_THROW(Decode(*network, Genome(10, 0.0)), InputError);
}

TEST(GenomeTest, DecodeRejectsValuesOutsideTheirAlleleSets) {
  auto network = NetworkFromText(kEverythingOptimised);
  const Genome good = Encode(*network);
  struct Case { size_t gene; double value; const char* name; };
  for (const Case& c : {Case{0, 2, "start"}, Case{1, 5, "nodes[0].repeats"},
                        Case{1, 0, "nodes[0].repeats"}, Case{2, 0.5, "nodes[0].connections[0]"},
                        Case{4, 2, "nodes[0].comparison"}, Case{5, 181, "nodes[0].compare"},
                        Case{5, 80.5, "nodes[0].compare"}, Case{7, 1.0005, "nodes[1].speed_left"},
                        Case{8, std::nan(""), "nodes[1].speed_right"}}) {
    Genome bad = good;
    bad[c.gene] = c.value;
    try {
      Decode(*network, bad);
      ADD_FAILURE() << c.name << " accepted " << c.value;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.name), std::string::npos) << e.what();
    }
  }
}

TEST(GenomeTest, OptimisedSubNetworksJoinTheGenome) {
  const char* text = R"(
    nodes { connections: 0 network { %s inline {
      nodes { connections: 0 set_wheels { speed_left: 0.5 movement: ROTATE } } } } })";
  char fixed[512], optimised[512];
  std::snprintf(fixed, sizeof fixed, text, "");
  std::snprintf(optimised, sizeof optimised, text, "optimize: true");
  EXPECT_TRUE(GeneNames(*NetworkFromText(fixed)).empty());
  EXPECT_EQ(GeneNames(*NetworkFromText(optimised)),
            (std::vector<std::string>{"nodes[0].network.nodes[0].speed"}));
}

TEST(GenomeTest, TargetPursuitSolutionSpaceIsTheThesisFigure) {
  auto network = LoadNetwork(SourcePath("configs/thesis/appendix_a_target_pursuit.xml"));
  const auto genes = ListGenes(*network);
  EXPECT_EQ(genes.size(), 3u);
  EXPECT_EQ(SolutionSpace(genes).ToDecimal(), "724362");  // 2001 x 2 x 181, Section 7.1.3
  EXPECT_NEAR(SolutionSpaceLog10(genes), std::log10(724362.0), 1e-12);
}

TEST(GenomeTest, OptimisingTheVariableNeedsExplicitCompareAlleles) {
  EXPECT_THROW(NetworkFromText(R"(nodes { connections: [0, 0] if_statement { variable: "TargetAngle" optimize_variable: true } })"),
               InputError);
  auto network = NetworkFromText(R"(
    nodes { connections: [0, 0] if_statement { variable: "TargetAngle" optimize_variable: true
            compare_alleles { min: 0 max: 100 increment: 10 } } })");
  const auto genes = ListGenes(*network);
  ASSERT_EQ(genes.size(), 3u);
  EXPECT_EQ(genes[0].name, "nodes[0].variable");
  EXPECT_EQ(genes[0].alleles.size(), Variables().size());
  EXPECT_EQ(genes[2].alleles.size(), 11u);
}

}  // namespace
}  // namespace cgnp
