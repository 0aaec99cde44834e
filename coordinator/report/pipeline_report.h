#ifndef CGNP_COORDINATOR_REPORT_PIPELINE_REPORT_H_
#define CGNP_COORDINATOR_REPORT_PIPELINE_REPORT_H_

#include <cstdint>
#include <string>

namespace cgnp::report {

// Writes DIR/report.md (through a temporary file and a rename): a results table (stage |
// ours, held out | thesis | target | met?, saying by how much a missed target is missed),
// the total training wall time (the stages' wall_seconds summed), and one section per
// stage folder present (DIR/pursuit, rotation, defending, keeper, keeper_thesis_conditions)
// with links to its report.md and pictures. The targets: pursuit, the trained network
// beats the fuzzy engine alone; rotation, it beats the thesis's Appendix B network;
// defending, >= 99% saves; keeper, >= 95% saves and every displacement recovered;
// keeper_thesis_conditions, >= the thesis's 91%. When every stage is done and all were
// trained with one preset that has a training-time target, a last row judges the total.
// A finished stage whose heldout.json is missing, older than its best.textproto or on
// another seed gets its stage report first (WriteStageReport, everything derived from the
// folder); a stage that did not finish gets a row saying so. Throws InputError for a
// missing folder or one with no stage folder in it, naming it.
void WritePipelineReport(const std::string& dir, std::uint64_t heldout_seed);

// The whole pipeline's training-time target on 2 cores, in seconds: quick 10 min, thesis
// 90 min; 0 for a preset without one.
double TrainingTimeTarget(const std::string& preset);

// "yes (4 min 59 s to spare)" or "no: 1 h 00 min over (2.00 x)".
std::string TrainingTimeVerdict(double seconds, double target);

}  // namespace cgnp::report

#endif  // CGNP_COORDINATOR_REPORT_PIPELINE_REPORT_H_
