#ifndef CGNP_COORDINATOR_DDS_TRAINING_H_
#define CGNP_COORDINATOR_DDS_TRAINING_H_

#include <atomic>
#include <memory>

#include "dds/entity.h"
#include "dds_dispatcher.h"
#include "local_workers.h"
#include "result_verifier.h"
#include "progress_sink.h"
#include "train_command.h"
#include "training_config.h"

namespace cgnp {

// Everything a run over DDS needs besides the trainer: the participant (on the chosen DDS
// config, loopback by default), the dispatcher, local workers when asked for, and the run's
// progress on the cgnp_progress topic (durable, so a monitor started late sees it at once),
// also passed on to the console, and each generation on cgnp_generation (durable too, one
// instance per generation, so a dashboard started late draws the whole curve).
class DdsTraining : public ProgressSink {
 public:
  DdsTraining(const TrainingPlan& plan, const TrainOptions& options, const std::atomic<bool>* interrupted,
              ProgressSink* console);
  ~DdsTraining() override;

  // The dispatcher, behind a ResultVerifier when dispatch.verify_fraction > 0.
  Evaluator& evaluator() { return verifier_ ? static_cast<Evaluator&>(*verifier_) : *dispatcher_; }
  void Report(const dds::Progress& progress) override;
  // The id the run publishes under (cgnp_run, cgnp_progress), from the start.
  const std::string& run_id() const { return dispatcher_->run_id(); }

 private:
  // Publishes a generation's record (ga or hill_climbing) on cgnp_generation too.
  void PublishGeneration(const dds::Progress& published);

  std::string name_;
  ProgressSink* console_;
  dds::Entity participant_;
  dds::Entity progress_topic_, progress_writer_;
  dds::Entity generation_topic_, generation_writer_;
  std::unique_ptr<DdsDispatcher> dispatcher_;
  std::unique_ptr<ResultVerifier> verifier_;
  std::unique_ptr<LocalWorkers> local_workers_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DDS_TRAINING_H_
