#ifndef CGNP_COORDINATOR_REPORT_FITNESS_PLOT_H_
#define CGNP_COORDINATOR_REPORT_FITNESS_PLOT_H_

#include <cstdint>
#include <string>
#include <vector>

namespace cgnp::report {

// One row of a run's generations.csv (coordinator/trainer.h): GA generations 0..G, then
// hill-climbing rounds G+1...
struct GenerationRow {
  int generation = 0;
  double max = 0, mean = 0, min = 0;
  std::uint64_t evaluations = 0;
  double seconds = 0;
};

// Reads generations.csv (header generation,max,mean,min,evaluations,seconds). Throws
// InputError naming the file (and the line) when it is missing, malformed or has no rows.
std::vector<GenerationRow> ReadGenerations(const std::string& path);

struct FitnessPlot {
  std::string title;
  int ga_generations = -1;   // G, the last GA row's generation; later rows are hill climbing
                             // (-1: every row is a GA generation)
};

// The picture's size, in pixels (PNG) and px (SVG).
inline constexpr int kFitnessPlotWidth = 960;
inline constexpr int kFitnessPlotHeight = 560;

// The maximum and mean fitness per row, as the thesis's Figures 7.8, 7.12, 7.16 and 7.21:
// axes with ticks and labels, a legend, and the GA and hill-climbing phases marked (a
// dashed line between row G and G+1, the hill-climbing part shaded). The PNG is drawn with
// cairo; the SVG is written directly, so that its text stays text and each series is one
// <polyline class="max"|"mean"> with exactly one point per row.
std::string DrawFitnessPng(const std::vector<GenerationRow>& rows, const FitnessPlot& plot);
std::string DrawFitnessSvg(const std::vector<GenerationRow>& rows, const FitnessPlot& plot);

// Writes both, each through a temporary file and a rename.
void WriteFitnessPlots(const std::string& png_path, const std::string& svg_path,
                       const std::vector<GenerationRow>& rows, const FitnessPlot& plot);

}  // namespace cgnp::report

#endif  // CGNP_COORDINATOR_REPORT_FITNESS_PLOT_H_
