#ifndef CGNP_WORKER_CLI_GENOME_FILE_H_
#define CGNP_WORKER_CLI_GENOME_FILE_H_

#include <string>

#include "cgnp/genome.h"

namespace cgnp {

// Genome files are text: numbers separated by whitespace or commas, `#` to the end of a line
// a comment. Throws InputError ("file:line: ...") for anything that is not a finite number.
Genome ParseGenomeText(const std::string& text, const std::string& file);

// One gene per line, printed with %.17g so that reading it back gives the same doubles.
std::string GenomeToText(const Genome& genome);

}  // namespace cgnp

#endif  // CGNP_WORKER_CLI_GENOME_FILE_H_
