#include "dds_training.h"

#include <spdlog/spdlog.h>

#include "dds/dds_config.h"
#include "dds/topics.h"

namespace cgnp {

DdsTraining::DdsTraining(const TrainingPlan& plan, const TrainOptions& options, const std::atomic<bool>* interrupted,
                         ProgressSink* console)
    : name_(plan.config.name()), console_(console) {
  spdlog::info("{}", dds::SelectDdsConfig(options.dds_config));
  participant_ = dds::CreateParticipant(options.domain);
  progress_topic_ = dds::CreateTopic(participant_.get(), dds::TopicKind::kProgress);
  progress_writer_ = dds::CreateWriter(participant_.get(), progress_topic_.get(), dds::TopicKind::kProgress);
  dispatcher_ = std::make_unique<DdsDispatcher>(participant_.get(), plan.definition, plan.config.dispatch(), interrupted);
  spdlog::info("DDS domain {}; tasks go to every matching worker on it", options.domain);
  if (const double fraction = plan.config.dispatch().verify_fraction(); fraction > 0) {
    verifier_ = std::make_unique<ResultVerifier>(*dispatcher_, fraction);
    spdlog::info("verifying {:.3g} of the tasks on a second worker", fraction);
  }
  if (options.local_workers > 0) {
    const std::string binary = options.worker_binary.empty() ? LocalWorkers::DefaultBinary() : options.worker_binary;
    local_workers_ = std::make_unique<LocalWorkers>(binary, options.local_workers, options.domain, options.dds_config);
  }
  ProgressReport waiting;
  waiting.phase = "waiting";
  waiting.generations = plan.config.ga().generations();
  waiting.message = "waiting for workers";
  Report(waiting);
}

DdsTraining::~DdsTraining() {
  local_workers_.reset();   // stop them before the run is withdrawn
  verifier_.reset();
  dispatcher_.reset();
}

void DdsTraining::Report(const ProgressReport& r) {
  if (console_ && r.phase != "waiting") console_->Report(r);
  dds::ProgressMsg msg;
  msg.run_id = dispatcher_ ? dispatcher_->run_id() : "";
  msg.name = name_;
  msg.phase = r.phase;
  msg.generation = r.generation;
  msg.generations = r.generations;
  msg.best = r.best;
  msg.mean = r.mean;
  msg.evaluations_done = r.evaluations_done;
  msg.evaluations_total = r.evaluations_total;
  msg.workers_alive = dispatcher_ ? dispatcher_->workers_alive() : 0;
  msg.elapsed_s = r.elapsed_s;
  msg.eta_s = r.eta_s;
  msg.message = r.message;
  try {
    dds::Write(progress_writer_.get(), msg);
  } catch (const std::exception& e) {
    spdlog::warn("publishing progress: {}", e.what());
  }
}

}  // namespace cgnp
