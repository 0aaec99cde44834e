#ifndef CGNP_DDS_MESSAGE_CONVERSION_H_
#define CGNP_DDS_MESSAGE_CONVERSION_H_

#include <vector>

#include <dds/dds.h>

#include "cgnp.h"
#include "dds/messages.h"

namespace cgnp::dds {

// Conversion between the plain messages (messages.h, progress.h) and the structs idlc
// generates from idl/cgnp.idl: the only place that knows the generated field names. No DDS
// entity is needed, so a round trip is a unit test.
//
// To*: the generated struct BORROWS the message's strings and sequences (nothing is
// copied): it is valid only while the message lives unchanged, and must never be freed
// with the generated free functions. Messages with nested sequences give an object that
// also holds the borrowed element arrays; it cannot be copied or moved.
//
// From*: copies everything out of a sample Cyclone lent. `info` supplies what is not in
// the sample: liveliness (`alive` is false for a disposed or writerless instance, whose
// sample then only carries the key) and the writer's publication handle. Strings a
// key-only sample lacks come out empty.

cgnp_RunDefinition ToIdl(const RunDefinitionMsg& msg);
cgnp_WorkerStatus ToIdl(const WorkerStatusMsg& msg);
cgnp_Progress ToIdl(const Progress& progress);
cgnp_GenerationStats ToIdl(const GenerationMsg& msg);

class IdlTaskBatch {
 public:
  explicit IdlTaskBatch(const TaskBatchMsg& msg);
  IdlTaskBatch(const IdlTaskBatch&) = delete;
  IdlTaskBatch& operator=(const IdlTaskBatch&) = delete;
  const cgnp_TaskBatch& sample() const { return sample_; }

 private:
  std::vector<cgnp_Task> tasks_;
  cgnp_TaskBatch sample_;
};

class IdlResultBatch {
 public:
  explicit IdlResultBatch(const ResultBatchMsg& msg);
  IdlResultBatch(const IdlResultBatch&) = delete;
  IdlResultBatch& operator=(const IdlResultBatch&) = delete;
  const cgnp_ResultBatch& sample() const { return sample_; }

 private:
  std::vector<std::vector<cgnp_Metric>> metrics_;
  std::vector<cgnp_Result> results_;
  cgnp_ResultBatch sample_;
};

RunDefinitionMsg FromIdl(const cgnp_RunDefinition& s, const dds_sample_info_t& info);
TaskBatchMsg FromIdl(const cgnp_TaskBatch& s, const dds_sample_info_t& info);
ResultBatchMsg FromIdl(const cgnp_ResultBatch& s, const dds_sample_info_t& info);
WorkerStatusMsg FromIdl(const cgnp_WorkerStatus& s, const dds_sample_info_t& info);
Progress FromIdl(const cgnp_Progress& s, const dds_sample_info_t& info);
GenerationMsg FromIdl(const cgnp_GenerationStats& s, const dds_sample_info_t& info);

}  // namespace cgnp::dds

#endif  // CGNP_DDS_MESSAGE_CONVERSION_H_
