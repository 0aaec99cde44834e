#include "cgnp/effective_genome.h"

#include <gtest/gtest.h>

#include <random>

#include "cgnp/variables.h"
#include "network_builder.h"

namespace cgnp {
namespace {

using testing::NetworkFromText;
using testing::RecordingTrace;

// Node 2 is unreachable while node 0's connections point at 0 and 1 only; node 1's nested
// network has an unreachable node of its own (its node 1).
constexpr char kNetwork[] = R"(
  optimize_start: true
  nodes { optimize_repeats: true max_repeats: 3 optimize_connections: true connections: [1, 0]
          if_statement { variable: "AbsTargetAngle" comparison: GREATER compare: 81 } }
  nodes { optimize_connections: true connections: 0 network { optimize: true inline {
            optimize_start: true
            nodes { optimize_connections: true connections: 0 set_wheels { speed_left: 0.5 speed_right: 0.25 } }
            nodes { optimize_connections: true connections: 0 set_wheels { speed_left: -0.5 speed_right: 1 } } } } }
  nodes { optimize_repeats: true max_repeats: 3 optimize_connections: true connections: [0, 1]
          if_statement { variable: "TargetDistance" comparison: LESS compare: 300 } })";

size_t GeneIndex(const Network& network, const std::string& name) {
  const auto genes = ListGenes(network);
  for (size_t i = 0; i < genes.size(); ++i)
    if (genes[i].name == name) return i;
  ADD_FAILURE() << "no gene " << name;
  return 0;
}

TEST(EffectiveGenomeTest, OnlyTheGenesOfUnreachableNodesChange) {
  auto network = NetworkFromText(kNetwork);
  const Genome genome = Encode(*network);
  const Genome effective = EffectiveGenome(*network).Of(genome);
  const auto genes = ListGenes(*network);
  ASSERT_EQ(effective.size(), genome.size());
  for (size_t i = 0; i < genes.size(); ++i) {
    const std::string& name = genes[i].name;
    const bool unreachable = name.rfind("nodes[2].", 0) == 0 || name.rfind("nodes[1].network.nodes[1].", 0) == 0;
    EXPECT_EQ(effective[i], unreachable ? genes[i].alleles.value(0) : genome[i]) << name;
  }
  EXPECT_NE(effective, genome);
}

TEST(EffectiveGenomeTest, ReachabilityIsTheGenomesOwn) {
  auto network = NetworkFromText(kNetwork);
  const EffectiveGenome effective(*network);
  Genome genome = Encode(*network);
  genome[GeneIndex(*network, "nodes[0].connections[1]")] = 2;   // node 2 is reachable now
  genome[GeneIndex(*network, "nodes[1].network.start")] = 1;    // and so is the nested node 1,
  genome[GeneIndex(*network, "nodes[1].network.nodes[1].connections[0]")] = 1;   // but not its node 0
  const Genome kept = effective.Of(genome);
  EXPECT_EQ(kept[GeneIndex(*network, "nodes[2].compare")], 300);
  EXPECT_EQ(kept[GeneIndex(*network, "nodes[1].network.nodes[1].speed_left")], -0.5);
  EXPECT_EQ(kept[GeneIndex(*network, "nodes[1].network.nodes[0].speed_left")],
            ListGenes(*network)[GeneIndex(*network, "nodes[1].network.nodes[0].speed_left")].alleles.value(0));
}

TEST(EffectiveGenomeTest, AGenomeWhoseNodesAreAllReachableIsItsOwn) {
  auto network = NetworkFromText(R"(
    nodes { optimize_connections: true connections: [1, 0]
            if_statement { variable: "AbsTargetAngle" comparison: GREATER compare: 81 } }
    nodes { optimize_connections: true connections: 0 set_wheels { speed_left: 0.5 speed_right: 0.25 } })");
  const Genome genome = Encode(*network);
  EXPECT_EQ(EffectiveGenome(*network).Of(genome), genome);
}

Genome RandomGenome(const std::vector<GeneInfo>& genes, std::mt19937_64& random) {
  Genome genome;
  for (const GeneInfo& gene : genes) genome.push_back(gene.alleles.value(random() % gene.alleles.size()));
  return genome;
}

// Executions of `network` in an environment whose variables change every execution, drawn
// from `seed`: every trace row and wheel command, in order.
std::vector<double> Behaviour(Network& network, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> value(-1000, 1000);
  FixedEnvironment env;
  RecordingTrace trace;
  std::vector<double> out;
  for (int step = 0; step < 200; ++step) {
    for (VariableId id = 0; id < static_cast<VariableId>(Variables().size()); ++id) env.Set(id, value(random));
    trace.rows.clear();
    ExecutionContext ctx{env, pb::TARGET_BALL, &trace, 1};
    network.Execute(ctx);
    for (const auto& row : trace.rows)
      out.insert(out.end(), {static_cast<double>(row.action), static_cast<double>(row.layer),
                             static_cast<double>(row.node), static_cast<double>(row.repeats_left),
                             static_cast<double>(row.time_left)});
    out.insert(out.end(), {env.left(), env.right(), static_cast<double>(env.wheel_commands())});
  }
  return out;
}

// The contract: a genome and its effective genome behave identically, step for step, and
// the effective genome is a fixed point. 300 random genomes, of which some must change.
TEST(EffectiveGenomeTest, AGenomeAndItsEffectiveGenomeBehaveIdentically) {
  auto network = NetworkFromText(kNetwork);
  const EffectiveGenome effective(*network);
  const auto genes = ListGenes(*network);
  std::mt19937_64 random(7);
  int changed = 0;
  for (int i = 0; i < 300; ++i) {
    const Genome genome = RandomGenome(genes, random);
    const Genome canonical = effective.Of(genome);
    EXPECT_EQ(effective.Of(canonical), canonical);
    changed += canonical != genome;
    auto raw = Decode(*network, genome), reduced = Decode(*network, canonical);
    ASSERT_EQ(Behaviour(*raw, i), Behaviour(*reduced, i)) << "genome " << i;
  }
  EXPECT_GT(changed, 100);
}

}  // namespace
}  // namespace cgnp
