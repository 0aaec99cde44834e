#ifndef CGNP_COORDINATOR_DASHBOARD_DOMAIN_READERS_H_
#define CGNP_COORDINATOR_DASHBOARD_DOMAIN_READERS_H_

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "dds/entity.h"
#include "dds/messages.h"

namespace cgnp {

// What the dashboard reads off the domain besides cgnp_progress (ProgressReader, whose
// participant it shares): every run's generations (cgnp_generation) and every worker's
// status (cgnp_worker_status), both durable, so a dashboard started late gets the curves
// and the workers at once. Both readers are bounded: cgnp_generation's resource limits
// (dds/topics.h) and 16 samples per generation, so that forged samples under a run's id and
// generation cannot push the real one out before it is taken; 1024 statuses not yet taken.
class DomainReaders {
 public:
  explicit DomainReaders(dds_entity_t participant);

  std::vector<dds::GenerationMsg> TakeGenerations();
  // The GUID (dds::GuidText) of the participant that wrote `sample`, "" once its writer is
  // gone; looked up once per writer (a flood costs a map lookup per sample).
  std::string GenerationParticipant(const dds::GenerationMsg& sample);

  std::vector<dds::WorkerStatusMsg> TakeStatuses();
  std::string StatusParticipant(const dds::WorkerStatusMsg& status) const;
  // Whether the status writer behind `publication` is still matched (its lease holds).
  bool StatusWriterAlive(dds_instance_handle_t publication) const;

 private:
  static constexpr std::size_t kMaxWritersCached = 1024;

  dds::Entity generation_topic_, generation_reader_;
  dds::Entity status_topic_, status_reader_;
  std::map<dds_instance_handle_t, std::string> generation_writers_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_DOMAIN_READERS_H_
