#ifndef CGNP_DDS_SAMPLE_LIMITS_H_
#define CGNP_DDS_SAMPLE_LIMITS_H_

#include <cstddef>

namespace cgnp::dds {

// The bounds that keep a worker's memory under 512 MB whatever any participant on the
// domain sends it (issue 13; WorkerMemoryTest measures it). A worker holds samples in
// four places, each bounded here:
//   1. one sample on the wire, reassembled from its fragments: kMaxSampleBytes, which the
//      worker gives Cyclone as Internal/MaxSampleSize (LimitSampleSize, dds_config.h), so a
//      larger sample is dropped from its first fragment on, before any of it is stored;
//   2. samples in its readers' histories, not taken yet: kReaderMaxSamples per reader;
//   3. the C++ copies one take makes of them: as many;
//   4. the genomes it holds, waiting for their run's definition, queued or running:
//      kMaxHeldGenomeBytes, beyond which task batches are dropped unanswered (counted).
// The coordinator never needs more: it refuses a run definition larger than
// kMaxSampleBytes (exit 2), and splits task batches so that none is larger.
inline constexpr std::size_t kMaxSampleBytes = std::size_t{4} << 20;
inline constexpr int kReaderMaxSamples = 32;
inline constexpr std::size_t kMaxHeldGenomeBytes = std::size_t{64} << 20;

// What a task batch costs on the wire beyond its genomes' doubles: the header and strings
// (worker and run ids are short; a generous bound) and each task's id and sequence length.
inline constexpr std::size_t kBatchOverheadBytes = 4096;
inline constexpr std::size_t kTaskOverheadBytes = 24;   // id, genome length, shot block

// The serialised size of a batch of `tasks` genomes of `genes` doubles, at most.
constexpr std::size_t TaskBatchBytes(std::size_t tasks, std::size_t genes) {
  return kBatchOverheadBytes + tasks * (kTaskOverheadBytes + genes * sizeof(double));
}

// The most tasks of `genes` doubles one batch may carry within kMaxSampleBytes (at least 1;
// the plan refuses a genome that does not fit alone).
constexpr std::size_t MaxBatchTasks(std::size_t genes) {
  const std::size_t n = (kMaxSampleBytes - kBatchOverheadBytes) / (kTaskOverheadBytes + genes * sizeof(double));
  return n > 0 ? n : 1;
}

}  // namespace cgnp::dds

#endif  // CGNP_DDS_SAMPLE_LIMITS_H_
