#ifndef CGNP_COORDINATOR_RUN_OUTPUTS_SEEDS_FILE_H_
#define CGNP_COORDINATOR_RUN_OUTPUTS_SEEDS_FILE_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cgnp {

// seeds.json in a stage folder trained with `train --seeds N`: one complete run folder per GA
// seed (DIR/seed_<S>/), and which seed the folder's own best.textproto, summary.json,
// generations.csv, gen0_best.textproto and ga_best.textproto are copies of:
//
//   {"schema_version": 1,
//    "seeds": [{"seed": 4, "dir": "seed_4", "status": "done", "best_fitness": 0.05,
//               "ga_best_fitness": 0.03}, ...],
//    "chosen_seed": 4, "chosen_by": "training fitness"}
//
// `dir` is relative to the stage folder. A seed whose run did not finish has another status
// and no fitness.
inline constexpr char kSeedsFile[] = "seeds.json";
inline constexpr int kSeedsSchemaVersion = 1;

struct SeedRun {
  std::uint64_t seed = 0;
  std::string dir;
  std::string status;
  double best_fitness = 0, ga_best_fitness = 0;

  bool done() const;
};

struct SeedsFile {
  int schema_version = kSeedsSchemaVersion;
  std::vector<SeedRun> seeds;
  std::optional<std::uint64_t> chosen_seed;
  std::string chosen_by;
};

// Reads `path`. Throws InputError naming the file when it is not JSON, lacks "seeds" or a
// seed's "seed" or "dir", or is of a schema version newer than this code's.
SeedsFile ReadSeedsFile(const std::string& path);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_RUN_OUTPUTS_SEEDS_FILE_H_
