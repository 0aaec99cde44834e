#ifndef CGNP_TASK_SHOT_BLOCK_H_
#define CGNP_TASK_SHOT_BLOCK_H_

#include <vector>

namespace cgnp {

// A slice of one evaluation (issue 15, "Beyond the population"): the runs [begin, end) of a
// scenario whose runs are independent, in the order the scenario plays them. A task with a
// block is evaluated as those runs alone, and answers with their records
// (worker/scenarios/shot_blocks.h); the coordinator reduces every block's records, in run
// order, into the evaluation the whole task would have given, bit for bit.
struct ShotBlock {
  int begin = 0;
  int end = 0;

  int size() const { return end - begin; }
  bool operator==(const ShotBlock&) const = default;
};

// `runs` runs cut into min(k, runs) contiguous blocks in order, sizes differing by at most
// one (the larger first): {0, 3}, {3, 6}, {6, 8} for 8 runs and k = 3. k >= 1, runs >= 1.
inline std::vector<ShotBlock> SplitRuns(int runs, int k) {
  if (k > runs) k = runs;
  std::vector<ShotBlock> blocks;
  int begin = 0;
  for (int b = 0; b < k; ++b) {
    const int size = runs / k + (b < runs % k ? 1 : 0);
    blocks.push_back({begin, begin + size});
    begin += size;
  }
  return blocks;
}

}  // namespace cgnp

#endif  // CGNP_TASK_SHOT_BLOCK_H_
