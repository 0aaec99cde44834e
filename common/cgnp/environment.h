#ifndef CGNP_CGNP_ENVIRONMENT_H_
#define CGNP_CGNP_ENVIRONMENT_H_

#include "cgnp/variables.h"
#include "proto/network.pb.h"

namespace cgnp {

// What a network controls and senses. Nodes read named variables (resolved to ids when the
// network is loaded) and write wheel commands; the simulation implements it. Wheel commands
// persist until a node writes new ones.
class Environment {
 public:
  virtual ~Environment() = default;

  // The value of `id`. Target-relative variables are measured to `target`, which is never
  // TARGET_INHERIT (the executor resolves that).
  virtual double Read(VariableId id, pb::Target target) const = 0;

  // Wheel speeds as fractions of the top speed, each in [-1, 1].
  virtual void SetWheels(double left, double right) = 0;
};

// An environment of fixed values, for traces and tests: every variable reads as its value
// here (0 until set), whatever the target; wheel commands are recorded.
class FixedEnvironment : public Environment {
 public:
  FixedEnvironment() : values_(Variables().size(), 0.0) {}

  void Set(VariableId id, double value) { values_.at(id) = value; }
  double Read(VariableId id, pb::Target) const override { return values_.at(id); }
  void SetWheels(double left, double right) override {
    left_ = left;
    right_ = right;
    ++wheel_commands_;
  }

  double left() const { return left_; }
  double right() const { return right_; }
  int wheel_commands() const { return wheel_commands_; }

 private:
  std::vector<double> values_;
  double left_ = 0, right_ = 0;
  int wheel_commands_ = 0;
};

}  // namespace cgnp

#endif  // CGNP_CGNP_ENVIRONMENT_H_
