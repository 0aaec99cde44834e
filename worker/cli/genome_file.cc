#include "cli/genome_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "util/input_error.h"

namespace cgnp {

Genome ParseGenomeText(const std::string& text, const std::string& file) {
  Genome genome;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    line = line.substr(0, line.find('#'));
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream words(line);
    std::string word;
    while (words >> word) {
      double value = 0;
      const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
      if (error != std::errc() || end != word.data() + word.size())
        throw InputError(file + ":" + std::to_string(number) + ": '" + word + "' is not a number");
      if (!std::isfinite(value))
        throw InputError(file + ":" + std::to_string(number) + ": '" + word + "' is not a finite number");
      genome.push_back(value);
    }
  }
  return genome;
}

std::string GenomeToText(const Genome& genome) {
  std::string text;
  char buffer[40];
  for (double gene : genome) {
    std::snprintf(buffer, sizeof buffer, "%.17g\n", gene);
    text += buffer;
  }
  return text;
}

}  // namespace cgnp
