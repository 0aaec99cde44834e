#ifndef CGNP_CGNP_NODES_FUZZY_LOGIC_H_
#define CGNP_CGNP_NODES_FUZZY_LOGIC_H_

#include <memory>
#include <vector>

#include "cgnp/node_types.h"
#include "cgnp/nodes/fuzzy_fast_path.h"

namespace fl {
class Engine;
class InputVariable;
class OutputVariable;
}  // namespace fl

namespace cgnp {

// Processing: a fuzzylite engine, held as FLL text (kept verbatim, so that saving writes
// back exactly what was loaded), or read from an FLL file next to the network. Each input
// variable reads the environment variable of the same name, clamped to the input's range;
// the outputs LeftWheel and RightWheel are the wheel speeds (a speed that is not a number,
// which no engine with a default should produce, stops the wheel). With
// mirror_left_targets, for a target on the left (TargetAngle < 0) an input named
// TargetAngle reads |TargetAngle| and the outputs are swapped, so that an engine that only
// knows right turns (the thesis's) turns left too. No genes: the engine is used as trained.
class FuzzyLogic : public Node {
 public:
  static std::unique_ptr<Node> Build(const pb::Node& proto, const BuildContext& ctx);

  FuzzyLogic(const FuzzyLogic& other);
  ~FuzzyLogic() override;

  std::string_view type_name() const override { return "FuzzyLogic"; }
  int Execute(ExecutionContext& ctx) override;
  void WriteType(pb::Node& out, bool inline_files) const override;
  std::unique_ptr<Node> Clone() const override { return std::make_unique<FuzzyLogic>(*this); }

 private:
  FuzzyLogic(const pb::FuzzyLogic& proto, std::unique_ptr<fl::Engine> engine);
  void BindVariables();

  pb::FuzzyLogic proto_;
  std::unique_ptr<fl::Engine> engine_;
  // Bound to engine_ (rebound on copy).
  std::vector<std::pair<fl::InputVariable*, VariableId>> inputs_;
  fl::OutputVariable* left_ = nullptr;
  fl::OutputVariable* right_ = nullptr;
  // The same arithmetic without fuzzylite's bookkeeping, when the engine allows it.
  std::unique_ptr<FuzzyFastPath> fast_;
  int left_index_ = 0, right_index_ = 0;
  mutable std::vector<double> in_, out_;   // scratch for fast_
};

}  // namespace cgnp

#endif  // CGNP_CGNP_NODES_FUZZY_LOGIC_H_
