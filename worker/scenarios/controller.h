#ifndef CGNP_WORKER_SCENARIOS_CONTROLLER_H_
#define CGNP_WORKER_SCENARIOS_CONTROLLER_H_

#include <memory>

#include "cgnp/network.h"
#include "sim/sensors.h"

namespace cgnp {

// One robot's copy of a network, wired to its environment: runs one execution every
// control period (the real platform sends commands about three times a second; the default
// period is every step). The top network's target is the robot's ball.
class Controller {
 public:
  // Runs a copy of `network` of its own.
  Controller(const Network& network, sim::SoccerWorld& world, int robot, int ball)
      : owned_(std::make_unique<Network>(network)), network_(owned_.get()), env_(world, robot, ball),
        period_(world.platform().control_period_steps) {}
  // Runs `*network` itself, which must outlive it: copies reused from run to run (a copy
  // with a fuzzy engine is not cheap), reset here to their start node.
  Controller(Network* network, sim::SoccerWorld& world, int robot, int ball)
      : network_(network), env_(world, robot, ball), period_(world.platform().control_period_steps) {
    network_->Reset();
  }

  // Runs an execution when `step` is a control step; `trace` (may be null) sees its steps.
  void Control(long step, TraceSink* trace = nullptr) {
    if (step % period_ != 0) return;
    ExecutionContext ctx{env_, pb::TARGET_BALL, trace, 1};
    network_->Execute(ctx);
  }

  // Back to the start node, as before its first execution.
  void Reset() { network_->Reset(); }

  const sim::RobotEnvironment& env() const { return env_; }

 private:
  std::unique_ptr<Network> owned_;
  Network* network_;
  sim::RobotEnvironment env_;
  int period_;
};

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_CONTROLLER_H_
