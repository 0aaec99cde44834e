#include "cgnp/nodes/fuzzy_fast_path.h"

#include <gtest/gtest.h>

#include <fl/Headers.h>

#include "network_builder.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

std::unique_ptr<fl::Engine> ThesisEngine() {
  fl::fuzzylite::setLogging(false);
  std::unique_ptr<fl::Engine> engine(
      fl::FllImporter().fromString(ReadFile(testing::SourcePath("configs/thesis/target_pursuit_default.fll"))));
  for (fl::InputVariable* in : engine->inputVariables()) in->setLockValueInRange(true);
  return engine;
}

TEST(FuzzyFastPathTest, MatchesFuzzyliteBitForBitOverADenseGrid) {
  auto engine = ThesisEngine();
  auto fast = FuzzyFastPath::Compile(*engine);
  ASSERT_NE(fast, nullptr);
  std::vector<double> in(2), out;
  int checked = 0;
  for (double angle = -5; angle <= 185; angle += 0.37)
    for (double distance = -10; distance <= 900; distance += 1.13) {
      engine->getInputVariable(0)->setValue(angle);
      engine->getInputVariable(1)->setValue(distance);
      engine->process();
      in = {angle, distance};
      fast->Process(in, out);
      ASSERT_EQ(out[0], engine->getOutputVariable(0)->getValue()) << angle << " " << distance;
      ASSERT_EQ(out[1], engine->getOutputVariable(1)->getValue()) << angle << " " << distance;
      ++checked;
    }
  EXPECT_GT(checked, 400000);
}

TEST(FuzzyFastPathTest, DeclinesEnginesOfAnotherKind) {
  fl::fuzzylite::setLogging(false);
  // A Mamdani engine (triangular output terms, centroid): fuzzylite must run it.
  std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(R"(Engine: m
InputVariable: x
  range: 0 1
  term: low Triangle 0 0 1
OutputVariable: y
  range: 0 1
  defuzzifier: Centroid 100
  aggregation: Maximum
  default: 0
  term: low Triangle 0 0 1
RuleBlock:
  conjunction: Minimum
  implication: Minimum
  activation: General
  rule: if x is low then y is low
)"));
  EXPECT_EQ(FuzzyFastPath::Compile(*engine), nullptr);
}

}  // namespace
}  // namespace cgnp
