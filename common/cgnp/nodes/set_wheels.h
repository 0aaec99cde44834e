#ifndef CGNP_CGNP_NODES_SET_WHEELS_H_
#define CGNP_CGNP_NODES_SET_WHEELS_H_

#include "cgnp/node_types.h"

namespace cgnp {

// Processing: sets the wheel speeds. NORMAL drives the wheels independently (genes
// speed_left and speed_right); ROTATE spins on the spot (right = -left) and NO_ROTATION
// drives straight (right = left), where one gene, `speed`, serves both wheels (it follows
// optimize_left). With flip_if_negative_target_angle both speeds are negated when
// TargetAngle < 0: for ROTATE that mirrors the turn, which gives the thesis's forced
// symmetry (Section 7.1.3).
class SetWheels : public Node {
 public:
  static std::unique_ptr<Node> Build(const pb::Node& proto, const BuildContext& ctx);

  std::string_view type_name() const override { return "SetWheels"; }
  int Execute(ExecutionContext& ctx) override;
  void VisitDataGenes(GeneVisitor& visitor, const std::string& prefix) override;
  void WriteType(pb::Node& out, bool inline_files) const override;
  std::unique_ptr<Node> Clone() const override { return std::make_unique<SetWheels>(*this); }

 private:
  SetWheels(const pb::SetWheels& proto, AlleleSet speed_alleles);
  bool optimize_left() const { return !proto_.has_optimize_left() || proto_.optimize_left(); }
  bool optimize_right() const { return !proto_.has_optimize_right() || proto_.optimize_right(); }

  pb::SetWheels proto_;
  double left_;
  double right_;     // used with NORMAL only
  AlleleSet speed_alleles_;
};

}  // namespace cgnp

#endif  // CGNP_CGNP_NODES_SET_WHEELS_H_
