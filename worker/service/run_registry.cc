#include "service/run_registry.h"

#include <exception>

#include "proto/training.pb.h"
#include "util/hash.h"

namespace cgnp {

RunRegistry::RunRegistry(std::string fingerprint, int protocol_version)
    : fingerprint_(std::move(fingerprint)), protocol_version_(protocol_version) {}

RunRegistry::Entry RunRegistry::Build(const dds::RunDefinitionMsg& msg, const std::string& what, std::string* learned) {
  Entry entry{msg.content_hash, nullptr, "", "", 0};
  pb::RunDefinition definition;
  if (!definition.ParseFromString(msg.definition)) {
    entry.error = what + ": the definition does not parse";
    return entry;
  }
  if (!definition.run_id().empty() && definition.run_id() != msg.run_id) {
    entry.error = what + ": the definition names run '" + definition.run_id() + "'";
    return entry;
  }
  try {
    entry.evaluator = std::make_shared<const RunEvaluator>(definition);
    if (definition.genome_length() != 0 && definition.genome_length() != entry.evaluator->genome_length())
      entry.error = what + ": genome_length " + std::to_string(definition.genome_length()) +
                    ", but the network has " + std::to_string(entry.evaluator->genome_length()) + " genes";
  } catch (const std::exception& e) {
    entry.error = what + ": " + e.what();
  }
  if (!entry.error.empty()) {
    entry.evaluator.reset();
    return entry;
  }
  *learned = what + " '" + definition.name() + "': " + std::to_string(entry.evaluator->genome_length()) + " genes";
  return entry;
}

namespace {

bool Alive(const RunRegistry::WriterAlive& writer_alive, dds_instance_handle_t writer) {
  return !writer_alive || writer_alive(writer);
}

}  // namespace

RunRegistry::Entry RunRegistry::Judge(const dds::RunDefinitionMsg& msg, const std::string& what,
                                      std::string* learned) const {
  Entry entry{msg.content_hash, nullptr, "", "", 0};
  if (msg.build_fingerprint != fingerprint_) {
    entry.error = what + " needs build '" + msg.build_fingerprint + "'; this worker is '" + fingerprint_ + "'";
  } else if (msg.protocol_version != protocol_version_) {
    entry.error = what + " needs protocol " + std::to_string(msg.protocol_version) + "; this worker speaks " +
                  std::to_string(protocol_version_);
  } else {
    entry = Build(msg, what, learned);
  }
  return entry;
}

// A dispose, or the run's last writer gone: only the publisher's own, or after it went.
RunRegistry::Change RunRegistry::Withdraw(const dds::RunDefinitionMsg& msg, const WriterAlive& writer_alive) {
  const auto it = runs_.find(msg.run_id);
  if (it == runs_.end()) return {};
  if (it->second.writer != msg.publication_handle && Alive(writer_alive, it->second.writer)) {
    ++foreign_;
    return {Change::kForeign, "run " + msg.run_id + ": a dispose from another participant than its publisher", nullptr};
  }
  Change change{Change::kForgotten, "", it->second.evaluator};
  runs_.erase(it);
  return change;
}

RunRegistry::Change RunRegistry::Apply(const dds::RunDefinitionMsg& msg, const std::string& publisher,
                                       const WriterAlive& writer_alive) {
  if (!msg.alive) return Withdraw(msg, writer_alive);
  if (msg.definition.empty() && msg.build_fingerprint.empty()) return {};   // a state change without data
  const std::string what = "run " + msg.run_id + " (definition " + Hex64(msg.content_hash) + ")";
  if (const std::uint64_t actual = Fnv1a64(msg.definition); actual != msg.content_hash) {
    ++mismatched_;
    return {Change::kMismatch, what + ": its bytes hash to " + Hex64(actual) + "; dropped", nullptr};
  }
  const auto it = runs_.find(msg.run_id);
  if (it != runs_.end() && it->second.publisher != publisher && Alive(writer_alive, it->second.writer)) {
    ++foreign_;
    return {Change::kForeign, what + ": published by another participant than the run's; dropped", nullptr};
  }
  if (it == runs_.end() && runs_.size() >= kMaxRuns) {
    ++full_;
    return {Change::kFull, what + ": this worker knows " + std::to_string(kMaxRuns) + " runs already; dropped (" +
                               std::to_string(full_) + " so dropped)", nullptr};
  }
  if (it != runs_.end() && it->second.publisher == publisher && it->second.content_hash == msg.content_hash) {
    it->second.writer = msg.publication_handle;
    return {};   // the same definition again
  }
  std::string learned;
  Entry entry = Judge(msg, what, &learned);
  entry.publisher = publisher;
  entry.writer = msg.publication_handle;
  Change change = entry.error.empty() ? Change{Change::kLearned, learned, nullptr}
                                      : Change{Change::kRejected, entry.error, nullptr};
  runs_[msg.run_id] = std::move(entry);
  return change;
}

std::vector<std::pair<std::string, RunRegistry::Change>> RunRegistry::ForgetGone(const WriterAlive& writer_alive) {
  std::vector<std::pair<std::string, Change>> out;
  for (auto it = runs_.begin(); it != runs_.end();) {
    if (Alive(writer_alive, it->second.writer)) {
      ++it;
      continue;
    }
    out.emplace_back(it->first, Change{Change::kForgotten, "", it->second.evaluator});
    it = runs_.erase(it);
  }
  return out;
}

RunRegistry::Lookup RunRegistry::Find(const std::string& run_id, std::uint64_t content_hash,
                                      const std::string& sender) const {
  const auto it = runs_.find(run_id);
  if (it == runs_.end()) return {Lookup::kUnknown, nullptr, "unknown run " + run_id};
  if (it->second.publisher != sender)
    return {Lookup::kForeign, nullptr, "run " + run_id + " is another participant's"};
  if (it->second.content_hash != content_hash)
    return {Lookup::kUnknown, nullptr, "run definition " + Hex64(content_hash) + " not known"};
  if (!it->second.evaluator) return {Lookup::kRejected, nullptr, it->second.error};
  return {Lookup::kReady, it->second.evaluator, ""};
}

}  // namespace cgnp
