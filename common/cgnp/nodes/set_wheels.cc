#include "cgnp/nodes/set_wheels.h"

#include <cmath>

#include "util/input_error.h"

namespace cgnp {
namespace {

// -1 .. 1 to three decimal places, both ends included (Section 7.1.3).
AlleleSet DefaultSpeedAlleles() { return AlleleSet::Range(-1.0, 1.0, 0.001); }

void CheckSpeed(double speed, const std::string& where) {
  if (!std::isfinite(speed) || speed < -1.0 || speed > 1.0)
    throw InputError(where + ": must be a number in [-1, 1]");
}

}  // namespace

std::unique_ptr<Node> SetWheels::Build(const pb::Node& node, const BuildContext& ctx) {
  const pb::SetWheels& proto = node.set_wheels();
  const std::string where = ctx.Where() + ".set_wheels";
  if (!pb::SetWheels::Movement_IsValid(proto.movement()))
    throw InputError(where + ".movement: must be NORMAL, ROTATE or NO_ROTATION");
  CheckSpeed(proto.speed_left(), where + ".speed_left");
  if (proto.movement() == pb::SetWheels::NORMAL) CheckSpeed(proto.speed_right(), where + ".speed_right");
  AlleleSet alleles = proto.has_speed_alleles()
      ? AlleleSet::FromProto(proto.speed_alleles(), where + ".speed_alleles")
      : DefaultSpeedAlleles();
  return std::unique_ptr<Node>(new SetWheels(proto, std::move(alleles)));
}

SetWheels::SetWheels(const pb::SetWheels& proto, AlleleSet speed_alleles)
    : proto_(proto), left_(proto.speed_left()), right_(proto.speed_right()),
      speed_alleles_(std::move(speed_alleles)) {}

int SetWheels::Execute(ExecutionContext& ctx) {
  double left = left_;
  double right = right_;
  if (proto_.movement() == pb::SetWheels::ROTATE) right = -left;
  if (proto_.movement() == pb::SetWheels::NO_ROTATION) right = left;
  if (proto_.flip_if_negative_target_angle() && ctx.Read(var::kTargetAngle) < 0) {
    left = -left;
    right = -right;
  }
  ctx.env.SetWheels(left, right);
  return 0;
}

void SetWheels::VisitDataGenes(GeneVisitor& visitor, const std::string& prefix) {
  if (proto_.movement() != pb::SetWheels::NORMAL) {
    if (optimize_left()) visitor.Gene(prefix + "speed", speed_alleles_, left_);
    return;
  }
  if (optimize_left()) visitor.Gene(prefix + "speed_left", speed_alleles_, left_);
  if (optimize_right()) visitor.Gene(prefix + "speed_right", speed_alleles_, right_);
}

void SetWheels::WriteType(pb::Node& out, bool) const {
  pb::SetWheels* proto = out.mutable_set_wheels();
  *proto = proto_;
  proto->set_speed_left(left_);
  if (proto_.movement() == pb::SetWheels::NORMAL) proto->set_speed_right(right_);
  else proto->clear_speed_right();
}

}  // namespace cgnp
