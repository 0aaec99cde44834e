#include "sample_json.h"

#include <cstdio>

namespace cgnp_fastdds {

namespace fdds = eprosima::fastdds::dds;

std::string WriterHex(const fdds::SampleInfo& info) {
  const auto& prefix = info.sample_identity.writer_guid().guidPrefix;
  std::string out;
  char digits[3];
  for (size_t i = 0; i < 8; ++i) {
    std::snprintf(digits, sizeof digits, "%02x", static_cast<unsigned>(prefix.value[i]));
    out += digits;
  }
  return out;
}

nlohmann::json SampleJson(const cgnp::Progress& p) {
  return {{"topic", "cgnp_progress"},
          {"run_id", p.run_id()},
          {"name", p.name()},
          {"phase", p.phase()},
          {"generation", p.generation()},
          {"generations", p.generations()},
          {"best", p.best()},
          {"mean", p.mean()},
          {"evaluations_done", p.evaluations_done()},
          {"evaluations_total", p.evaluations_total()},
          {"workers_alive", p.workers_alive()},
          {"elapsed_s", p.elapsed_s()},
          {"eta_s", p.eta_s()},
          {"message", p.message()},
          {"samples_dropped", p.samples_dropped()},
          {"worker_samples_dropped", p.worker_samples_dropped()}};
}

nlohmann::json SampleJson(const cgnp::WorkerStatus& s) {
  return {{"topic", "cgnp_worker_status"},
          {"worker_id", s.worker_id()},
          {"host", s.host()},
          {"pid", s.pid()},
          {"threads", s.threads()},
          {"capacity", s.capacity()},
          {"in_hand", s.in_hand()},
          {"tasks_done", s.tasks_done()},
          {"build_fingerprint", s.build_fingerprint()},
          {"protocol_version", s.protocol_version()},
          {"samples_dropped", s.samples_dropped()},
          {"drops", s.drops()}};
}

const char* KeyName(const cgnp::Progress&) { return "run_id"; }
const char* KeyName(const cgnp::WorkerStatus&) { return "worker_id"; }
const std::string& KeyOf(const cgnp::Progress& p) { return p.run_id(); }
const std::string& KeyOf(const cgnp::WorkerStatus& s) { return s.worker_id(); }

const char* InstanceStateName(fdds::InstanceStateKind state) {
  switch (state) {
    case fdds::ALIVE_INSTANCE_STATE: return "alive";
    case fdds::NOT_ALIVE_DISPOSED_INSTANCE_STATE: return "disposed";
    case fdds::NOT_ALIVE_NO_WRITERS_INSTANCE_STATE: return "no_writers";
    default: return "unknown";
  }
}

}  // namespace cgnp_fastdds
