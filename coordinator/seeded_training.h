#ifndef CGNP_COORDINATOR_SEEDED_TRAINING_H_
#define CGNP_COORDINATOR_SEEDED_TRAINING_H_

#include "train_command.h"

namespace cgnp {

// `cgnp-coordinator train --seeds N`: N independent runs of one config at once, GA seeds
// S, S+1, ..., S+N-1 (S: --seed, else the config's seed; evaluation_seed stays), each a
// child coordinator process writing an ordinary run folder OUT/seed_<seed>, all on the same
// workers (the --local-workers started here, or those on the domain; workers take the runs'
// tasks round-robin, so each run gets its share). Every run's outputs are those of that
// seed trained alone. When all are done, OUT/seeds.json names the runs and the seed the
// next stage takes (by training fitness), and OUT holds copies of that run's outputs
// (run_outputs/seeds_file.h).
//
// --resume continues: a seed already done is kept, one with a checkpoint resumed, the
// others started. Ctrl-C or SIGTERM is passed on to every run, each of which saves its
// checkpoint. Exit status as `train`: 0 all done, 2 bad input, 3 a run failed, 130
// interrupted.
int RunSeededTraining(const TrainOptions& options);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_SEEDED_TRAINING_H_
