#include "dds_training.h"

#include <spdlog/spdlog.h>

#include "dds/dds_config.h"
#include "dds/messages.h"
#include "dds/topics.h"

namespace cgnp {

DdsTraining::DdsTraining(const TrainingPlan& plan, const TrainOptions& options, const std::atomic<bool>* interrupted,
                         ProgressSink* console)
    : name_(plan.config.name()), console_(console) {
  spdlog::info("{}", dds::SelectDdsConfig(options.dds_config));
  participant_ = dds::CreateParticipant(options.domain);
  progress_topic_ = dds::CreateTopic(participant_.get(), dds::TopicKind::kProgress);
  progress_writer_ = dds::CreateWriter(participant_.get(), progress_topic_.get(), dds::TopicKind::kProgress);
  generation_topic_ = dds::CreateTopic(participant_.get(), dds::TopicKind::kGeneration);
  generation_writer_ = dds::CreateWriter(participant_.get(), generation_topic_.get(), dds::TopicKind::kGeneration);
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
  Report(dds::Progress{
      .phase = "waiting", .generations = plan.config.ga().generations(), .message = "waiting for workers"});
}

DdsTraining::~DdsTraining() {
  local_workers_.reset();   // stop them before the run is withdrawn
  verifier_.reset();
  dispatcher_.reset();
}

// The trainer's record as it is, with what only this side knows: the run's id, the config's
// name and the workers the dispatcher sees.
void DdsTraining::Report(const dds::Progress& progress) {
  if (console_ && progress.phase != "waiting") console_->Report(progress);
  dds::Progress published = progress;
  published.run_id = dispatcher_ ? dispatcher_->run_id() : "";
  published.name = name_;
  published.workers_alive = dispatcher_ ? dispatcher_->workers_alive() : 0;
  published.samples_dropped = dispatcher_ ? dispatcher_->samples_dropped() : 0;
  published.worker_samples_dropped = dispatcher_ ? dispatcher_->worker_samples_dropped() : 0;
  try {
    dds::Write(progress_writer_.get(), published);
    PublishGeneration(published);
  } catch (const std::exception& e) {
    spdlog::warn("publishing progress: {}", e.what());
  }
}

// Every ga and hill_climbing record is a new row of generations.csv (the trainer reports
// right after adding it): the same numbers, for curves.
void DdsTraining::PublishGeneration(const dds::Progress& published) {
  if (published.phase != "ga" && published.phase != "hill_climbing") return;
  dds::Write(generation_writer_.get(), dds::GenerationMsg{.run_id = published.run_id,
                                                          .generation = published.generation,
                                                          .phase = published.phase,
                                                          .best = published.best,
                                                          .mean = published.mean,
                                                          .min = published.min,
                                                          .evaluations = published.evaluations_done});
}

}  // namespace cgnp
