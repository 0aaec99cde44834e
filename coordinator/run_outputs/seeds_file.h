#ifndef CGNP_COORDINATOR_RUN_OUTPUTS_SEEDS_FILE_H_
#define CGNP_COORDINATOR_RUN_OUTPUTS_SEEDS_FILE_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cgnp {

// seeds.json in the folder of `train --seeds N`: the N independent runs of one config that
// differ only in their GA seed (each an ordinary run folder, seed_<S>/), and which of them
// the next stage takes. The choice is by training fitness, never by held-out results: the
// highest best_fitness, the lowest seed on a tie. The folder's best.textproto, summary.json,
// generations.csv, gen0_best.textproto and ga_best.textproto are copies of the chosen seed's,
// so that whatever reads one run's folder reads this one as the chosen run's.
inline constexpr char kSeedsFile[] = "seeds.json";
inline constexpr int kSeedsSchemaVersion = 1;

struct SeedRun {
  std::uint64_t seed = 0;
  std::string dir;              // relative to the seeds folder: "seed_<S>"
  std::string status;           // summary.json's status; "pending" before the run wrote one
  double best_fitness = 0;      // training fitness, for a run that is done
  double ga_best_fitness = 0;

  bool done() const;
};

struct SeedsRecord {
  int schema_version = kSeedsSchemaVersion;
  std::vector<SeedRun> seeds;
  std::optional<std::uint64_t> chosen_seed;   // once every run is done
  std::string chosen_by = "training fitness";
};

// "seed_<S>".
std::string SeedDirName(std::uint64_t seed);

// The seed the next stage takes from runs that are all done (ChosenSeed's rule above).
// Requires a non-empty `seeds`.
std::uint64_t ChooseSeed(const std::vector<SeedRun>& seeds);

// The files copied from the chosen seed's folder, those of them it has.
const std::vector<std::string>& ChosenRunFiles();

// Writes `record` to `path` through a temporary file and a rename.
void WriteSeeds(const std::string& path, const SeedsRecord& record);

// Reads `path`. Throws InputError naming the file for one that is missing, not JSON, of a
// newer schema, or has a field missing or of the wrong type.
SeedsRecord ReadSeeds(const std::string& path);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_RUN_OUTPUTS_SEEDS_FILE_H_
