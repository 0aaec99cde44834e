#include "result_cache.h"

#include <algorithm>

namespace cgnp {

const ResultCache::Entry* ResultCache::Find(const Genome& genome) const {
  const auto it = entries_.find(genome);
  return it == entries_.end() ? nullptr : &it->second;
}

void ResultCache::Absorb(ResultCache&& other) {
  for (auto& [genome, entry] : other.entries_) entries_[genome] = std::move(entry);
  other.entries_.clear();
}

std::vector<Genome> ResultCache::From(const std::string& worker) const {
  std::vector<Genome> out;
  for (const auto& [genome, entry] : entries_)
    if (entry.worker == worker ||
        std::find(entry.block_workers.begin(), entry.block_workers.end(), worker) != entry.block_workers.end())
      out.push_back(genome);
  return out;
}

void ResultCache::SaveTo(google::protobuf::RepeatedPtrField<pb::CachedResult>* out) const {
  for (const auto& [genome, entry] : entries_) {
    pb::CachedResult* r = out->Add();
    r->mutable_genome()->Assign(genome.begin(), genome.end());
    r->set_fitness(entry.fitness);
    for (const auto& [name, value] : entry.metrics) (*r->mutable_metrics())[name] = value;
    r->set_worker(entry.worker);
    for (const std::string& w : entry.block_workers) r->add_block_workers(w);
  }
}

void ResultCache::LoadFrom(const google::protobuf::RepeatedPtrField<pb::CachedResult>& in) {
  entries_.clear();
  for (const pb::CachedResult& r : in) {
    Entry entry{r.fitness(), {}, r.worker(), {r.block_workers().begin(), r.block_workers().end()}};
    for (const auto& [name, value] : r.metrics()) entry.metrics[name] = value;
    entries_[Genome(r.genome().begin(), r.genome().end())] = std::move(entry);
  }
}

}  // namespace cgnp
