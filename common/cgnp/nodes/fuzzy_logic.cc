#include "cgnp/nodes/fuzzy_logic.h"

#include <cmath>
#include <mutex>

#include <fl/Headers.h>

#include "util/input_error.h"
#include "util/text_file.h"
#include "util/utf8.h"

namespace cgnp {
namespace {

// fuzzylite logs to stderr (e.g. a backward-compatibility note on the thesis's fuzzylite 5
// keyword `accumulation`); our commands print JSON and CSV there is no place for it.
void QuietFuzzylite() {
  static std::once_flag once;
  std::call_once(once, [] { fl::fuzzylite::setLogging(false); });
}

std::unique_ptr<fl::Engine> ParseEngine(const std::string& fll, const std::string& where) {
  QuietFuzzylite();
  std::unique_ptr<fl::Engine> engine;
  try {
    engine.reset(fl::FllImporter().fromString(fll));
  } catch (const std::exception& e) {
    throw InputError(where + ": the FLL engine does not parse: " + e.what());
  }
  std::string status;
  if (!engine->isReady(&status)) throw InputError(where + ": the FLL engine is incomplete: " + status);
  return engine;
}

double Speed(const fl::OutputVariable* output) {
  const double v = output->getValue();
  return std::isfinite(v) ? v : 0.0;
}

}  // namespace

std::unique_ptr<Node> FuzzyLogic::Build(const pb::Node& node, const BuildContext& ctx) {
  pb::FuzzyLogic proto = node.fuzzy_logic();
  std::string where = ctx.Where() + ".fuzzy_logic.fll";
  std::string fll = proto.fll();
  if (!proto.fll_file().empty()) {
    if (!fll.empty()) throw InputError(ctx.Where() + ".fuzzy_logic: give fll or fll_file, not both");
    const std::string path = JoinPath(ctx.base_dir, proto.fll_file());
    try {
      fll = ReadFile(path);
      CheckUtf8Text(fll, path);
      if (ctx.budget) ctx.budget->AddBytes(fll.size(), path);
    } catch (const InputError& e) {
      throw InputError(ctx.Where() + ".fuzzy_logic.fll_file: " + e.what());
    }
    where = path;
    proto.set_fll(fll);
  }
  std::unique_ptr<fl::Engine> engine = ParseEngine(fll, where);
  for (const fl::InputVariable* input : engine->inputVariables())
    if (!FindVariable(input->getName()))
      throw InputError(where + ": input '" + input->getName() +
                       "' is not an environment variable (known: " + VariableNames() + ")");
  for (const char* name : {"LeftWheel", "RightWheel"})
    if (!engine->hasOutputVariable(name))
      throw InputError(where + ": the engine needs an output variable " + name);
  return std::unique_ptr<Node>(new FuzzyLogic(proto, std::move(engine)));
}

FuzzyLogic::FuzzyLogic(const pb::FuzzyLogic& proto, std::unique_ptr<fl::Engine> engine)
    : proto_(proto), engine_(std::move(engine)) {
  BindVariables();
}

FuzzyLogic::FuzzyLogic(const FuzzyLogic& other)
    : Node(other), proto_(other.proto_), engine_(other.engine_->clone()) {
  BindVariables();
}

FuzzyLogic::~FuzzyLogic() = default;

void FuzzyLogic::BindVariables() {
  inputs_.clear();
  for (fl::InputVariable* input : engine_->inputVariables()) {
    // A reading beyond the engine's universe counts as its edge, as a saturated sensor
    // would: the thesis's engine knows distances up to 650 mm on a 2200 mm field.
    input->setLockValueInRange(true);
    inputs_.emplace_back(input, *FindVariable(input->getName()));
  }
  left_ = engine_->getOutputVariable("LeftWheel");
  right_ = engine_->getOutputVariable("RightWheel");
  fast_ = FuzzyFastPath::Compile(*engine_);
  const auto& outputs = engine_->outputVariables();
  for (size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i] == left_) left_index_ = static_cast<int>(i);
    if (outputs[i] == right_) right_index_ = static_cast<int>(i);
  }
}

int FuzzyLogic::Execute(ExecutionContext& ctx) {
  const bool mirror = proto_.mirror_left_targets() && ctx.Read(var::kTargetAngle) < 0;
  double left = 0, right = 0;
  if (fast_) {
    in_.clear();
    for (auto& [input, id] : inputs_) {
      const double value = ctx.Read(id);
      in_.push_back(mirror && id == var::kTargetAngle ? std::fabs(value) : value);
    }
    fast_->Process(in_, out_);
    left = std::isfinite(out_[left_index_]) ? out_[left_index_] : 0.0;
    right = std::isfinite(out_[right_index_]) ? out_[right_index_] : 0.0;
  } else {
    for (auto& [input, id] : inputs_) {
      const double value = ctx.Read(id);
      input->setValue(mirror && id == var::kTargetAngle ? std::fabs(value) : value);
    }
    engine_->process();
    left = Speed(left_);
    right = Speed(right_);
  }
  if (mirror) ctx.env.SetWheels(right, left);
  else ctx.env.SetWheels(left, right);
  return 0;
}

void FuzzyLogic::WriteType(pb::Node& out, bool inline_files) const {
  pb::FuzzyLogic* proto = out.mutable_fuzzy_logic();
  *proto = proto_;
  // proto_ holds the text even when it came from a file: write one or the other.
  if (inline_files) proto->clear_fll_file();
  else if (!proto_.fll_file().empty()) proto->clear_fll();
}

}  // namespace cgnp
