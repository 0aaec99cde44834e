#include "cgnp/genome.h"

#include <cmath>
#include <sstream>

#include "util/input_error.h"

namespace cgnp {

void VisitGenes(Network& network, GeneVisitor& visitor, const std::string& prefix) {
  const AlleleSet node_ids = AlleleSet::Integers(0, network.size() - 1);
  if (network.optimize_start()) visitor.Gene(prefix + "start", node_ids, network.mutable_start());
  for (int i = 0; i < network.size(); ++i) {
    Node& node = network.node(i);
    const std::string path = prefix + "nodes[" + std::to_string(i) + "].";
    NodeCommon& common = node.common;
    if (common.optimize_repeats)
      visitor.Gene(path + "repeats", AlleleSet::Integers(1, common.max_repeats), common.repeats);
    if (common.optimize_connections)
      for (size_t c = 0; c < common.connections.size(); ++c)
        visitor.Gene(path + "connections[" + std::to_string(c) + "]", node_ids,
                     common.connections[c]);
    node.VisitDataGenes(visitor, path);
  }
}

namespace {

// The walks below only read, so they may visit a const network.
Network& Readable(const Network& network) { return const_cast<Network&>(network); }

class GeneLister : public GeneVisitor {
 public:
  void Gene(const std::string& name, const AlleleSet& alleles, double&) override {
    genes.push_back({name, alleles});
  }
  void Gene(const std::string& name, const AlleleSet& alleles, int&) override {
    genes.push_back({name, alleles});
  }
  std::vector<GeneInfo> genes;
};

class GeneReader : public GeneVisitor {
 public:
  void Gene(const std::string&, const AlleleSet&, double& value) override { genome.push_back(value); }
  void Gene(const std::string&, const AlleleSet&, int& value) override { genome.push_back(value); }
  Genome genome;
};

class GeneWriter : public GeneVisitor {
 public:
  explicit GeneWriter(const Genome& genome) : genome_(genome) {}
  void Gene(const std::string& name, const AlleleSet& alleles, double& value) override {
    value = Next(name, alleles);
  }
  void Gene(const std::string& name, const AlleleSet& alleles, int& value) override {
    value = static_cast<int>(Next(name, alleles));
  }

 private:
  double Next(const std::string& name, const AlleleSet& alleles) {
    const size_t i = next_++;
    const double v = genome_[i];
    if (!alleles.Contains(v)) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "genome[" << i << "] (" << name << "): " << v << " is not in its allele set "
          << alleles.ToString();
      throw InputError(msg.str());
    }
    return v;
  }
  const Genome& genome_;
  size_t next_ = 0;
};

}  // namespace

std::vector<GeneInfo> ListGenes(const Network& network) {
  GeneLister lister;
  VisitGenes(Readable(network), lister);
  return std::move(lister.genes);
}

Genome Encode(const Network& network) {
  GeneReader reader;
  VisitGenes(Readable(network), reader);
  return std::move(reader.genome);
}

std::unique_ptr<Network> Decode(const Network& templ, const Genome& genome) {
  const size_t expected = ListGenes(templ).size();
  if (genome.size() != expected)
    throw InputError("genome has " + std::to_string(genome.size()) + " genes; the network needs " +
                     std::to_string(expected));
  auto network = std::make_unique<Network>(templ);
  GeneWriter writer(genome);
  VisitGenes(*network, writer);
  network->Reset();
  return network;
}

BigUint SolutionSpace(const std::vector<GeneInfo>& genes) {
  BigUint count(1);
  for (const auto& gene : genes) count *= gene.alleles.size();
  return count;
}

double SolutionSpaceLog10(const std::vector<GeneInfo>& genes) {
  double log10 = 0;
  for (const auto& gene : genes) log10 += std::log10(static_cast<double>(gene.alleles.size()));
  return log10;
}

}  // namespace cgnp
