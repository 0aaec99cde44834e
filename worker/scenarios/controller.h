#ifndef CGNP_WORKER_SCENARIOS_CONTROLLER_H_
#define CGNP_WORKER_SCENARIOS_CONTROLLER_H_

#include "cgnp/network.h"
#include "sim/sensors.h"

namespace cgnp {

// One robot's copy of a network, wired to its environment: runs one execution every
// control period (the real platform sends commands about three times a second; the default
// period is every step). The top network's target is the robot's ball.
class Controller {
 public:
  Controller(const Network& network, sim::SoccerWorld& world, int robot, int ball)
      : network_(network), env_(world, robot, ball),
        period_(world.platform().control_period_steps) {}

  void Control(long step) {
    if (step % period_ != 0) return;
    ExecutionContext ctx{env_, pb::TARGET_BALL, nullptr, 1};
    network_.Execute(ctx);
  }

  // Back to the start node, as before its first execution.
  void Reset() { network_.Reset(); }

  const sim::RobotEnvironment& env() const { return env_; }

 private:
  Network network_;
  sim::RobotEnvironment env_;
  int period_;
};

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_CONTROLLER_H_
