#ifndef CGNP_WORKER_SIM_WORLD_H_
#define CGNP_WORKER_SIM_WORLD_H_

#include <memory>
#include <vector>

#include <box2d/box2d.h>

#include "sim/platform.h"
#include "sim/robot.h"

namespace cgnp::sim {

// A headless Box2D soccer field with robots and balls, stepped at 1/60 s with 6 velocity and
// 2 position iterations, zero gravity, no sleeping. Robots and balls come in lanes: a robot
// collides only with the walls and the ball of its own lane, never with other robots, so
// that many independent runs share one world (the pursuit and rotation scenarios).
class SoccerWorld {
 public:
  explicit SoccerWorld(const PlatformSettings& platform);
  ~SoccerWorld();
  SoccerWorld(const SoccerWorld&) = delete;
  SoccerWorld& operator=(const SoccerWorld&) = delete;

  // Adds a robot in a new lane; returns its index (= lane).
  int AddRobot(const Pose& pose);
  // Adds the ball of `lane` (sensor: touches are reported, nothing moves); returns its index.
  int AddBall(double x_mm, double y_mm, bool sensor, int lane);

  b2Body& robot(int i) { return *robots_[i]; }
  const b2Body& robot(int i) const { return *robots_[i]; }
  b2Body& ball(int i) { return *balls_[i]; }
  const b2Body& ball(int i) const { return *balls_[i]; }
  int robot_count() const { return static_cast<int>(robots_.size()); }
  int ball_count() const { return static_cast<int>(balls_.size()); }

  // The wheel command robot `i` drives with from now on.
  void SetWheels(int i, double left, double right);
  // Robot `i`'s current wheel command (left, right). A read-only hook for
  // worker/bench/simulation_benchmark.cc, which records an evaluation's commands and
  // replays them in a bare world; nothing in the simulation needs it.
  std::pair<double, double> wheels(int i) const { return wheels_[i]; }

  // Applies friction and the wheel commands, then advances the world by one step.
  void Step();

  // Whether robot `i` has touched its lane's ball since the last ClearTouches.
  bool touched(int i) const { return touched_[i]; }
  void ClearTouches();

  const PlatformSettings& platform() const { return platform_; }

 private:
  class Filter;
  class Listener;

  PlatformSettings platform_;
  std::vector<bool> touched_;          // before listener_, which holds on to it
  b2World world_;
  std::unique_ptr<Filter> filter_;
  std::unique_ptr<Listener> listener_;
  std::vector<b2Body*> robots_;
  std::vector<b2Body*> balls_;
  std::vector<std::pair<double, double>> wheels_;
};

}  // namespace cgnp::sim

#endif  // CGNP_WORKER_SIM_WORLD_H_
