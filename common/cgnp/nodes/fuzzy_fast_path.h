#ifndef CGNP_CGNP_NODES_FUZZY_FAST_PATH_H_
#define CGNP_CGNP_NODES_FUZZY_FAST_PATH_H_

#include <memory>
#include <vector>

namespace fl {
class Engine;
class Term;
}  // namespace fl

namespace cgnp {

// The arithmetic of fuzzylite 6's Engine::process for one common kind of engine, without its
// bookkeeping (activated-term lists, virtual dispatch per step, string lookups): rules that
// are conjunctions (Minimum) of plain propositions on inputs, concluding Constant terms of
// outputs defuzzified by WeightedSum, without aggregation, hedges or previous-value locks -
// zero-order Takagi-Sugeno engines such as the thesis's pursuit engine. It computes the same
// operations in the same order, so the results are bit-identical (a test holds this over a
// dense grid of inputs); for any other engine Compile returns null and fuzzylite runs.
class FuzzyFastPath {
 public:
  // Null unless `engine` is of the kind above. Holds pointers into `engine`'s terms.
  static std::unique_ptr<FuzzyFastPath> Compile(const fl::Engine& engine);

  // The outputs (in the engine's output order) for the inputs (in its input order).
  void Process(const std::vector<double>& inputs, std::vector<double>& outputs) const;

 private:
  struct Proposition {
    int input;
    const fl::Term* term;
  };
  struct Conclusion {
    int output;
    double value;
  };
  struct Rule {
    double weight;
    std::vector<Proposition> antecedent;
    std::vector<Conclusion> consequent;
  };
  struct Range {
    double min, max;
    bool lock;
  };

  std::vector<Range> input_ranges_;
  std::vector<Range> output_ranges_;
  std::vector<double> defaults_;
  std::vector<Rule> rules_;
};

}  // namespace cgnp

#endif  // CGNP_CGNP_NODES_FUZZY_FAST_PATH_H_
