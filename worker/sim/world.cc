#include "sim/world.h"

#include "sim/ball.h"
#include "sim/field.h"
#include "sim/geometry.h"

namespace cgnp::sim {
namespace {

// Fixture user data: what the fixture belongs to and its lane. Walls carry 0.
enum Kind : uintptr_t { kWall = 0, kRobot = 1, kBall = 2 };
uintptr_t Tag(Kind kind, int lane) { return kind | (static_cast<uintptr_t>(lane) << 2); }
Kind KindOf(b2Fixture* f) { return static_cast<Kind>(f->GetUserData().pointer & 3); }
int LaneOf(b2Fixture* f) { return static_cast<int>(f->GetUserData().pointer >> 2); }

}  // namespace

class SoccerWorld::Filter : public b2ContactFilter {
 public:
  bool ShouldCollide(b2Fixture* a, b2Fixture* b) override {
    const Kind ka = KindOf(a), kb = KindOf(b);
    if (ka == kWall || kb == kWall) return true;
    if (ka == kb) return false;               // robots pass through robots, balls through balls
    return LaneOf(a) == LaneOf(b);            // a robot meets only its own ball
  }
};

class SoccerWorld::Listener : public b2ContactListener {
 public:
  explicit Listener(std::vector<bool>& touched) : touched_(touched) {}
  void BeginContact(b2Contact* contact) override {
    b2Fixture* a = contact->GetFixtureA();
    b2Fixture* b = contact->GetFixtureB();
    if ((KindOf(a) == kRobot && KindOf(b) == kBall) || (KindOf(a) == kBall && KindOf(b) == kRobot))
      touched_[LaneOf(a)] = true;
  }

 private:
  std::vector<bool>& touched_;
};

SoccerWorld::SoccerWorld(const PlatformSettings& platform)
    : platform_(platform), world_(b2Vec2(0, 0)), filter_(std::make_unique<Filter>()),
      listener_(std::make_unique<Listener>(touched_)) {
  world_.SetAllowSleeping(false);
  world_.SetContactFilter(filter_.get());
  world_.SetContactListener(listener_.get());
  CreateWalls(world_);
}

SoccerWorld::~SoccerWorld() = default;

int SoccerWorld::AddRobot(const Pose& pose) {
  const int lane = robot_count();
  robots_.push_back(CreateRobot(world_, pose, platform_, Tag(kRobot, lane)));
  wheels_.emplace_back(0.0, 0.0);
  touched_.push_back(false);
  return lane;
}

int SoccerWorld::AddBall(double x_mm, double y_mm, bool sensor, int lane) {
  balls_.push_back(CreateBall(world_, x_mm, y_mm, sensor, platform_.ball_contact, Tag(kBall, lane)));
  return static_cast<int>(balls_.size()) - 1;
}

void SoccerWorld::SetWheels(int i, double left, double right) { wheels_[i] = {left, right}; }

void SoccerWorld::Step() {
  for (int i = 0; i < robot_count(); ++i) {
    b2Body& body = *robots_[i];
    if (!body.IsEnabled()) continue;
    ApplyRobotFriction(body, platform_);
    DriveRobot(body, wheels_[i].first, wheels_[i].second, platform_);
  }
  for (b2Body* ball : balls_)
    if (ball->GetType() == b2_dynamicBody) ApplyBallFriction(*ball, platform_);
  world_.Step(static_cast<float>(kStepSeconds), kVelocityIterations, kPositionIterations);
}

void SoccerWorld::ClearTouches() { touched_.assign(touched_.size(), false); }

}  // namespace cgnp::sim
