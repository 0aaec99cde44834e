#ifndef CGNP_DDS_PROGRESS_H_
#define CGNP_DDS_PROGRESS_H_

#include <cstdint>
#include <string>

namespace cgnp::dds {

// Where a run stands, after each generation or hill-climbing round: the one definition of a
// progress record. The trainer fills it, every ProgressSink takes it (the console, the DDS
// publisher, which adds the run's id), and `monitor` reads it back off the cgnp_progress
// topic. Its wire form is the IDL's Progress (idl/cgnp.idl); message_conversion.cc is the
// only place that converts between the two. Plain C++, so in-process runs use it too.
struct Progress {
  std::string run_id = {};      // the dispatcher's run id: set by the DDS publisher
  std::string name = {};        // the config's name: set by the DDS publisher
  std::string phase = {};       // waiting, ga, hill_climbing, done, failed, interrupted
  int generation = 0;           // GA generation, or G + hill-climbing round
  int generations = 0;          // G
  double best = 0;
  double mean = 0;
  // The generation's worst: not on cgnp_progress (whose type stays as it was), but on
  // cgnp_generation, which the DDS publisher writes from each ga and hill_climbing record.
  double min = 0;
  std::uint64_t evaluations_done = 0;
  std::uint64_t evaluations_total = 0;   // P x (G + 1), the GA's share
  int workers_alive = 0;
  double elapsed_s = 0;
  double eta_s = -1;            // -1: unknown
  std::string message = {};
  // Samples the dispatcher dropped so far: results of other runs, unknown tasks, impostors,
  // unsolicited or malformed results, impostor statuses, definitions re-asserted. Set by the
  // DDS publisher, so that `monitor` shows an attack while it goes on.
  std::uint64_t samples_dropped = 0;
  // Read off the topic only (never sent): the writer of the sample, to tell who wrote a record.
  std::uint64_t publication_handle = 0;
  // Read off the topic only (never sent): false once the run's writer disposed it or is
  // gone; the record then carries only its run_id.
  bool alive = true;
  // The sum of the samples_dropped its live workers advertise (WorkerStatus): what the
  // workers themselves dropped (task batches beyond their bounds, other participants'
  // definitions and batches). Set by the DDS publisher.
  std::uint64_t worker_samples_dropped = 0;

  bool operator==(const Progress&) const = default;
};

}  // namespace cgnp::dds

#endif  // CGNP_DDS_PROGRESS_H_
