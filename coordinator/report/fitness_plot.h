#ifndef CGNP_COORDINATOR_REPORT_FITNESS_PLOT_H_
#define CGNP_COORDINATOR_REPORT_FITNESS_PLOT_H_

#include <string>
#include <vector>

#include "run_outputs/generations_csv.h"

namespace cgnp::report {

struct FitnessPlot {
  std::string title;
  int ga_generations = -1;   // G, the last GA row's generation; later rows are hill climbing
                             // (-1: every row is a GA generation)
  // A stage trained with several seeds: each seed's rows, whose maximum is drawn thinly
  // behind the main series (<polyline class="seed-max">, one per seed); empty for one seed.
  std::vector<std::vector<GenerationRow>> seed_rows;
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
