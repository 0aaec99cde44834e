// cgnp-sim-bench: how fast the four scenarios simulate, and what the networks, environment
// variables and objectives cost on top of bare Box2D.
//
// For each scenario (its default config in configs/scenarios/, its reference network, seed
// kDefaultSeed) and each robot body (sim/robot.h: two pieces, and eleven with the suffix
// /ElevenPieces) three benchmarks run:
//
//   Full/<Scenario>      cgnp::Evaluate(network, scenario, kDefaultSeed): everything an
//                        evaluation does (world set-up, network copies and executions, sensor
//                        reads, objective bookkeeping, Box2D).
//   Bare/<Scenario>      the same SoccerWorld set-ups stepped the same number of times with no
//                        network, no sensor read and no objective: the same robots at the same
//                        starts, the same balls (sensor or not) at the same places, and every
//                        robot driven by the wheel commands its network gave in the full run,
//                        replayed from memory (SetWheels before each step). The pursuit's
//                        runs are replayed as the scenario makes them: each in a world of its
//                        own (one robot, its sensor ball in lane 0), one after another in the
//                        same order, each ending after exactly as many steps as the full run's
//                        (its first touch or the time limit). Where the scenario changes the
//                        world between steps, the bare run makes the same change at the same
//                        step: it places the ball for every shot (cgnp::DrawShots,
//                        sim::PlaceBall), plays every Goal Defending shot in a new world with
//                        the keeper at its start, holds the ball through the keeper
//                        scenario's displacement grace and ends every shot after exactly as
//                        many steps as the full run's shot took. So it does the very same
//                        physics work: before timing, one replay is checked to end every
//                        pursuit run, rotation run and shot with the bodies exactly (bit for
//                        bit) where the full run left them, and every pursuit run with its
//                        robot's first touch at its last step (or none, at the time limit) as
//                        in the full run. This is the reference of the overhead table.
//   BareSpin/<Scenario>  the same, but every robot spins in place with the fixed command
//                        (0.5, -0.5) instead of replaying. For information only: Box2D's cost
//                        depends on how the bodies move (a spinning robot's 11 fixtures leave
//                        their broad-phase boxes every step, a robot at rest costs little), so
//                        a fixed command does not do the same physics work as the networks.
//
// The schedules (steps per pursuit run and shot, touches, commands) come from one full
// evaluation recorded through an EpisodeRecorder before timing (SoccerWorld::wheels reads the
// commands).
//
// What is counted, per evaluation:
//   world_steps  SoccerWorld::Step calls (one b2World::Step each, with the per-body friction
//                and drive);
//   robot_steps  robots advanced by those steps: in the pursuit, one robot per world, so
//                robot_steps = world_steps = the sum of the runs' steps (each from the
//                first step until, and including, the step of its touch or the time
//                limit); in the rotation, robots x steps; in the goal scenarios one
//                keeper, so robot_steps = world_steps = the evaluation's `iterations`
//                metric (shots plus displacement holds).
// Full and bare runs of a scenario count exactly the same steps (checked), so the ratio of
// their times per evaluation is the ratio of their times per step. Counters are rates over
// CPU time (benchmark::Counter::kIsRate); "s/robot_step" is the inverse rate.
//
// After Google Benchmark's own output the program prints a table of the runs per scenario
// and the overhead full/bare - 1 from this run's measurements (CPU time per evaluation), the
// two bodies' CPU per robot-step against each other (target: two pieces at most 0.8 x eleven,
// or the floor, the two-piece bare step), and the evaluations per second of the 1000-shot
// Goal Defending scenario with the Pong keeper.
//
// Without --benchmark_min_time the program uses 0.5 s per benchmark (a whole run takes
// well under a minute on two cores); pass any Google Benchmark flag to change it, e.g.
// --benchmark_filter=GoalDefending, --benchmark_repetitions=3.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "cgnp/network_io.h"
#include "scenarios/evaluation.h"
#include "scenarios/goal_defending.h"
#include "scenarios/goal_keeper.h"
#include "scenarios/scenario_config.h"
#include "scenarios/scenario_types.h"
#include "scenarios/shot_player.h"
#include "scenarios/shot_scenarios.h"
#include "scenarios/shots.h"
#include "scenarios/target_pursuit.h"
#include "scenarios/target_rotation.h"
#include "sim/ball.h"
#include "sim/geometry.h"
#include "sim/robot.h"
#include "sim/sensors.h"
#include "sim/world.h"
#include "util/random.h"

#ifndef CGNP_SOURCE_DIR
#error "CGNP_SOURCE_DIR must name the source tree (configs/ is read from it)"
#endif

namespace cgnp {
namespace {

// The fixed command of the BareSpin robots: spin in place (a robot stays where it was placed).
constexpr double kSpinLeft = 0.5, kSpinRight = -0.5;
// Starts reconstructed here must agree with the full run's first recorded frame this closely
// (mm; the platform sets wheel speeds, so one step from rest moves a robot up to 1/60 of its
// top speed: 16.7 mm at 1 m/s).
constexpr double kStartTolerance = 20;
constexpr const char* kDefaultMinTime = "0.5";

enum class Kind { kPursuit, kRotation, kDefending, kKeeper };

struct ScenarioInfo {
  Kind kind;
  const char* bench_name;      // Full/, Bare/ and BareSpin/<bench_name>
  const char* scenario_file;   // relative to the source tree
  const char* network_file;
};

constexpr ScenarioInfo kScenarios[] = {
    {Kind::kPursuit, "TargetPursuit", "configs/scenarios/target_pursuit.textproto",
     "configs/thesis/appendix_a_target_pursuit.xml"},
    {Kind::kRotation, "TargetRotation", "configs/scenarios/target_rotation.textproto",
     "configs/networks/appendix_b_rotation.textproto"},
    {Kind::kDefending, "GoalDefending", "configs/scenarios/goal_defending.textproto",
     "configs/networks/pong_keeper.textproto"},
    {Kind::kKeeper, "GoalKeeper", "configs/scenarios/goal_keeper.textproto",
     "configs/networks/pong_keeper.textproto"},
};

using Body = sim::PlatformSettings::RobotBody;

// A scenario simulated with one of the robot's two bodies (sim/robot.h). Benchmarks of the
// eleven-piece body, the platform's before the two-piece one, carry the suffix
// /ElevenPieces and meet the ball discretely, as that platform did (sim/platform.h): the
// summary compares the platform before and after in the same run.
struct Variant {
  const ScenarioInfo* info;
  Body body;
  const char* suffix;
  std::string Name(const char* kind) const { return std::string(kind) + "/" + info->bench_name + suffix; }
};

constexpr Variant kVariants[] = {
    {&kScenarios[0], Body::kTwoPieces, ""},
    {&kScenarios[1], Body::kTwoPieces, ""},
    {&kScenarios[2], Body::kTwoPieces, ""},
    {&kScenarios[3], Body::kTwoPieces, ""},
    {&kScenarios[0], Body::kElevenPieces, "/ElevenPieces"},
    {&kScenarios[1], Body::kElevenPieces, "/ElevenPieces"},
    {&kScenarios[2], Body::kElevenPieces, "/ElevenPieces"},
    {&kScenarios[3], Body::kElevenPieces, "/ElevenPieces"},
};

std::string SourcePath(const char* relative) { return std::string(CGNP_SOURCE_DIR) + "/" + relative; }

// ---- Recording the full run ---------------------------------------------------------------

using Wheels = std::pair<double, double>;

// One stretch between recorder Cuts (a pursuit run; the whole rotation; a goal shot).
struct Segment {
  long frames = 0;
  int robots = 0;
  std::vector<long> enabled_frames;     // per robot: frames in which it was enabled
  std::vector<long> first_touch;        // per robot: the first frame with touched(i), 0: none
  std::vector<sim::Pose> first_poses;   // robots after the first step
  std::vector<sim::Point> balls;        // balls after the first step
  std::vector<Wheels> wheels;           // [frame * robots + robot]: the command of each step
  std::vector<b2Transform> last;        // every body (robots, then balls) after the last step
};

// Goal scenarios: what the shot logic reads after each step.
struct GoalFrame {
  sim::Point ball;
  sim::Pose robot;
  bool touched;
};

// Everything a body's motion is: where it is and how it moves, as Box2D holds it.
b2Transform State(const b2Body& body) { return body.GetTransform(); }

bool Same(const b2Transform& a, const b2Transform& b) {
  return a.p.x == b.p.x && a.p.y == b.p.y && a.q.s == b.q.s && a.q.c == b.q.c;
}

class ScheduleRecorder : public EpisodeRecorder {
 public:
  // `ball_per_robot`: every robot has its own ball (the pursuit), else there is one ball.
  ScheduleRecorder(bool goal_frames, bool ball_per_robot)
      : goal_frames_(goal_frames), ball_per_robot_(ball_per_robot) {}

  void Frame(const sim::SoccerWorld& world) override {
    Segment& s = current_;
    const int balls = ball_per_robot_ ? world.robot_count() : 1;
    if (s.frames == 0) {
      s.robots = world.robot_count();
      s.enabled_frames.assign(world.robot_count(), 0);
      s.first_touch.assign(world.robot_count(), 0);
      for (int i = 0; i < world.robot_count(); ++i) s.first_poses.push_back(sim::PoseOf(world.robot(i)));
      for (int i = 0; i < balls; ++i) {
        const b2Vec2 p = world.ball(i).GetPosition();
        s.balls.push_back({sim::ToMm(p.x), sim::ToMm(p.y)});
      }
    }
    ++s.frames;
    for (int i = 0; i < world.robot_count(); ++i) {
      if (world.robot(i).IsEnabled()) ++s.enabled_frames[i];
      if (world.touched(i) && s.first_touch[i] == 0) s.first_touch[i] = s.frames;
      s.wheels.push_back(world.wheels(i));
    }
    s.last.clear();
    for (int i = 0; i < world.robot_count(); ++i) s.last.push_back(State(world.robot(i)));
    for (int i = 0; i < balls; ++i) s.last.push_back(State(world.ball(i)));
    if (goal_frames_) {
      const b2Vec2 p = world.ball(0).GetPosition();
      frames.push_back(GoalFrame{{sim::ToMm(p.x), sim::ToMm(p.y)}, sim::PoseOf(world.robot(0)), world.touched(0)});
    }
  }
  void Cut() override {
    if (current_.frames > 0) segments.push_back(std::move(current_));
    current_ = Segment{};
  }
  void Finish() { Cut(); }

  std::vector<Segment> segments;
  std::vector<GoalFrame> frames;

 private:
  bool goal_frames_;
  bool ball_per_robot_;
  Segment current_;
};

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error("bare set-up does not match the full run: " + what);
}

double Distance(const sim::Point& a, double x, double y) { return std::hypot(a.x - x, a.y - y); }

double Metric(const Evaluation& e, const char* name) {
  const auto it = e.metrics.find(name);
  if (it == e.metrics.end()) throw std::runtime_error(std::string("evaluation has no metric ") + name);
  return it->second;
}

// ---- The bare worlds ----------------------------------------------------------------------

// A pursuit run, in a world of its own: the robot starts at `start` with its sensor ball (lane
// 0) at `ball` and makes `steps` steps; `touched`: the last of them is its first touch of the
// ball (else the run ended at the time limit without one).
struct PursuitRun {
  sim::Pose start;
  sim::Point ball;
  long steps = 0;
  bool touched = false;
  std::vector<Wheels> wheels;                 // per step
};

// A goal shot: optional hold (the keeper displaced to `displaced`, the ball kept still for
// `hold_steps`), then `play_steps` steps of the shot.
struct BareShot {
  Shot shot;
  long hold_steps = 0;
  sim::Pose displaced;
  long play_steps = 0;
};

struct Case {
  const ScenarioInfo* info = nullptr;
  pb::Scenario scenario;
  std::unique_ptr<Network> network;
  sim::PlatformSettings platform;
  Evaluation reference;
  long world_steps = 0;
  long robot_steps = 0;
  // Bare set-ups.
  std::vector<PursuitRun> pursuit;         // tests in order, each test's runs in Runs() order
  std::vector<sim::Pose> rotation_starts;
  std::vector<Wheels> rotation_wheels;     // [step * robots + robot]
  sim::Pose keeper_start;
  std::vector<sim::Pose> defending_starts;   // Goal Defending: the keeper's start of every shot
  std::vector<BareShot> shots;
  std::vector<Wheels> keeper_wheels;       // per step, shots and holds in order
  // The full run's bodies at the end of every pursuit run, rotation or shot (bare replays
  // must match).
  std::vector<std::vector<b2Transform>> ends;
};

// One recorder segment per run (target_pursuit.cc cuts after each): the tests in order,
// within a test the runs in the order of Runs() (columns, rows, headings).
void BuildPursuit(Case& c, ScheduleRecorder& rec) {
  const pb::TargetPursuit& p = c.scenario.target_pursuit();
  const long limit = std::lround(p.time_limit_s() / sim::kStepSeconds);
  std::vector<std::vector<PursuitStart>> starts;
  size_t runs = 0;
  for (int test = 0; test < p.ball_positions(); ++test) {
    starts.push_back(PursuitStarts(p, test, kDefaultSeed));
    runs += starts.back().size();
  }
  Require(rec.segments.size() == runs, "one recorder segment per pursuit run");
  size_t k = 0;
  long reached = 0;
  for (int test = 0; test < p.ball_positions(); ++test)
    for (size_t i = 0; i < starts[test].size(); ++i, ++k) {
      Segment& s = rec.segments[k];
      const std::string run = "pursuit test " + std::to_string(test) + " run " + std::to_string(i);
      PursuitRun r;
      r.start = starts[test][i].start;
      r.ball = starts[test][i].ball;
      r.steps = s.frames;
      Require(s.robots == 1 && s.first_poses.size() == 1 && s.balls.size() == 1 && s.last.size() == 2,
              "one robot and one ball in the world of " + run);
      Require(Distance({s.first_poses[0].x_mm, s.first_poses[0].y_mm}, r.start.x_mm, r.start.y_mm) <
                  kStartTolerance, "start of " + run);
      Require(Distance(s.balls[0], r.ball.x, r.ball.y) < 1e-3, "ball position of " + run);
      Require(s.enabled_frames[0] == r.steps, "robot enabled throughout " + run);
      Require(r.steps >= 1 && r.steps <= limit, "steps of " + run);
      // A run ends at the robot's first touch of its ball or at the time limit.
      r.touched = s.first_touch[0] != 0;
      Require(r.touched ? s.first_touch[0] == r.steps : r.steps == limit, "end of " + run);
      reached += r.touched;
      r.wheels = std::move(s.wheels);
      Require(static_cast<long>(r.wheels.size()) == r.steps, "one command per step of " + run);
      c.ends.push_back(s.last);
      c.world_steps += r.steps;
      c.pursuit.push_back(std::move(r));
    }
  c.robot_steps = c.world_steps;   // one robot per world
  Require(Metric(c.reference, pursuit_metric::kRuns) == static_cast<double>(runs), "pursuit runs");
  Require(Metric(c.reference, pursuit_metric::kReached) == static_cast<double>(reached),
          "pursuit runs that reached the ball");
}

void BuildRotation(Case& c, ScheduleRecorder& rec) {
  const pb::TargetRotation& r = c.scenario.target_rotation();
  Require(rec.segments.size() == 1, "one rotation run");
  Segment& s = rec.segments[0];
  c.rotation_starts = RotationStarts(r, kDefaultSeed);
  Require(static_cast<int>(s.first_poses.size()) == r.robots(), "rotation robots");
  for (int i = 0; i < r.robots(); ++i)
    Require(Distance({s.first_poses[i].x_mm, s.first_poses[i].y_mm}, c.rotation_starts[i].x_mm,
                     c.rotation_starts[i].y_mm) < kStartTolerance, "rotation start of robot " + std::to_string(i));
  Require(s.frames == std::lround(r.time_limit_s() / sim::kStepSeconds), "rotation steps");
  c.world_steps = s.frames;
  c.robot_steps = s.frames * r.robots();
  c.rotation_wheels = std::move(s.wheels);
  c.ends.push_back(s.last);
}

// Splits the recorded frames into shots as ShotPlayer ends them: a save at the first frame
// with a touch, a goal at the first frame with the whole ball in the goal, a time-out at the
// limit; a displaced keeper's shot starts with `grace` hold frames. `cuts`: the recorder
// cuts after every shot (Goal Defending), so its segments are the shots.
void BuildShots(Case& c, ScheduleRecorder& rec, const pb::ShotDistribution& dist, int count,
                const std::vector<std::optional<sim::Pose>>& displaced, long grace, bool cuts) {
  const long limit = std::lround(dist.time_limit_s() / sim::kStepSeconds);
  const std::vector<Shot> shots = DrawShots(dist, count, Random::Derive(kDefaultSeed, kShotStream));
  const std::vector<GoalFrame>& frames = rec.frames;
  size_t f = 0;
  long saves = 0, goals = 0, timeouts = 0, holds = 0;
  for (int k = 0; k < count; ++k) {
    BareShot b;
    b.shot = shots[k];
    if (displaced[k]) {
      Require(f < frames.size(), "frames for a hold");
      const GoalFrame& first = frames[f];
      Require(Distance(first.ball, b.shot.x, b.shot.y) < kStartTolerance, "ball held at the shot's start");
      Require(Distance({first.robot.x_mm, first.robot.y_mm}, displaced[k]->x_mm, displaced[k]->y_mm) <
                  kStartTolerance, "displaced keeper pose of shot " + std::to_string(k));
      b.hold_steps = grace;
      b.displaced = *displaced[k];
      f += grace;
      ++holds;
    }
    for (;;) {
      Require(f < frames.size(), "frames for shot " + std::to_string(k));
      const GoalFrame& g = frames[f++];
      ++b.play_steps;
      if (g.touched) { ++saves; break; }
      if (BallInGoal(g.ball)) { ++goals; break; }
      if (b.play_steps == limit) { ++timeouts; break; }
    }
    c.shots.push_back(b);
  }
  Require(f == frames.size(), "every frame belongs to a shot");
  using namespace shot_metric;
  Require(Metric(c.reference, kIterations) == static_cast<double>(frames.size()), "iterations");
  Require(Metric(c.reference, kSaves) == saves && Metric(c.reference, kGoals) == goals &&
              Metric(c.reference, kTimeouts) == timeouts, "shot outcomes");
  if (c.reference.metrics.count(keeper_metric::kDisplacements))
    Require(Metric(c.reference, keeper_metric::kDisplacements) == holds, "displacements");
  c.world_steps = c.robot_steps = static_cast<long>(frames.size());
  // The commands in step order, and the bodies at the end of every shot.
  for (Segment& s : rec.segments) c.keeper_wheels.insert(c.keeper_wheels.end(), s.wheels.begin(), s.wheels.end());
  Require(static_cast<long>(c.keeper_wheels.size()) == c.world_steps, "one command per step");
  if (cuts) {
    Require(static_cast<int>(rec.segments.size()) == count, "one recorder segment per shot");
    for (int k = 0; k < count; ++k) {
      Require(rec.segments[k].frames == c.shots[k].play_steps, "shot length");
      c.ends.push_back(rec.segments[k].last);
    }
  } else {
    Require(rec.segments.size() == 1, "one recorder segment");
    c.ends.push_back(rec.segments[0].last);
  }
}

void BuildDefending(Case& c, ScheduleRecorder& rec) {
  const pb::GoalDefending& g = c.scenario.goal_defending();
  c.keeper_start = DefendingKeeperStart(PlatformOf(c.scenario));
  c.defending_starts = DefendingKeeperStarts(c.scenario, kDefaultSeed);
  BuildShots(c, rec, g.shot(), g.shots(), std::vector<std::optional<sim::Pose>>(g.shots()), 0, /*cuts=*/true);
}

void BuildKeeper(Case& c, ScheduleRecorder& rec) {
  const pb::GoalKeeper& g = c.scenario.goal_keeper();
  c.keeper_start = KeeperStart(kDefaultSeed);
  Require(!rec.frames.empty() && Distance({rec.frames[0].robot.x_mm, rec.frames[0].robot.y_mm}, c.keeper_start.x_mm,
                                          c.keeper_start.y_mm) < kStartTolerance, "keeper start");
  BuildShots(c, rec, g.shot(), g.shots(), KeeperDisplacements(g, kDefaultSeed, sim::sensing::KeeperLineX(PlatformOf(c.scenario))), std::lround(g.displacement_grace_s() / sim::kStepSeconds),
             /*cuts=*/false);
}

// How the bare robots are driven.
enum class Drive { kReplay, kSpin };

// Called with the world at the end of every pursuit run, rotation or shot (null while timing).
using EndCheck = std::function<void(const sim::SoccerWorld&, int balls)>;

// The bare runs: world set-up and stepping only. Each returns the steps it made (checked).
long BarePursuit(const Case& c, Drive drive, const EndCheck* check) {
  long steps = 0;
  for (size_t k = 0; k < c.pursuit.size(); ++k) {
    const PursuitRun& r = c.pursuit[k];
    sim::SoccerWorld world(c.platform);
    world.AddRobot(r.start);
    world.AddBall(r.ball.x, r.ball.y, /*sensor=*/true, 0);
    world.SetWheels(0, kSpinLeft, kSpinRight);
    const Wheels* wheels = r.wheels.data();
    for (long s = 1; s <= r.steps; ++s, ++wheels) {
      if (drive == Drive::kReplay) world.SetWheels(0, wheels->first, wheels->second);
      world.Step();
      // The run's end, as in the full run: its first touch at its last step, or none.
      if (check)
        Require(world.touched(0) == (s == r.steps && r.touched),
                "touch of pursuit run " + std::to_string(k) + " at step " + std::to_string(s) + " in the replay");
    }
    steps += r.steps;
    if (check) (*check)(world, 1);
  }
  return steps;
}

long BareRotation(const Case& c, Drive drive, const EndCheck* check) {
  sim::SoccerWorld world(c.platform);
  world.AddBall(0, 0, /*sensor=*/true, 0);
  for (const sim::Pose& start : c.rotation_starts) world.SetWheels(world.AddRobot(start), kSpinLeft, kSpinRight);
  const int robots = world.robot_count();
  const Wheels* wheels = c.rotation_wheels.data();
  for (long s = 0; s < c.world_steps; ++s) {
    if (drive == Drive::kReplay)
      for (int i = 0; i < robots; ++i, ++wheels) world.SetWheels(i, wheels->first, wheels->second);
    world.Step();
  }
  if (check) (*check)(world, 1);
  return c.world_steps;
}

// A world with the keeper at `start` and the ball, the wheels at the spin command.
std::unique_ptr<sim::SoccerWorld> GoalWorld(const Case& c, const sim::Pose& start) {
  auto world = std::make_unique<sim::SoccerWorld>(c.platform);
  world->AddRobot(start);
  world->AddBall(0, 0, /*sensor=*/false, 0);
  world->SetWheels(0, kSpinLeft, kSpinRight);
  return world;
}

// `fresh_world_per_shot`: Goal Defending, whose every shot starts in a new world with the
// keeper at its start (checked after each); else the keeper, one world throughout.
long BareGoal(const Case& c, Drive drive, const EndCheck* check, bool fresh_world_per_shot) {
  std::unique_ptr<sim::SoccerWorld> world = GoalWorld(c, c.keeper_start);
  const Wheels* wheels = c.keeper_wheels.data();
  long steps = 0;
  for (size_t k = 0; k < c.shots.size(); ++k) {
    const BareShot& b = c.shots[k];
    if (fresh_world_per_shot) world = GoalWorld(c, c.defending_starts[k]);
    if (b.hold_steps > 0) sim::PlaceRobot(world->robot(0), b.displaced);
    for (long i = 0; i < b.hold_steps; ++i, ++wheels) {
      sim::PlaceBall(world->ball(0), b.shot.x, b.shot.y, 0, 0);
      if (drive == Drive::kReplay) world->SetWheels(0, wheels->first, wheels->second);
      world->Step();
    }
    sim::PlaceBall(world->ball(0), b.shot.x, b.shot.y, b.shot.vx, b.shot.vy);
    for (long i = 0; i < b.play_steps; ++i, ++wheels) {
      if (drive == Drive::kReplay) world->SetWheels(0, wheels->first, wheels->second);
      world->Step();
    }
    steps += b.hold_steps + b.play_steps;
    if (check && fresh_world_per_shot) (*check)(*world, 1);   // Goal Defending: after every shot
  }
  if (check && !fresh_world_per_shot) (*check)(*world, 1);    // the keeper: at the end
  return steps;
}

long RunBare(const Case& c, Drive drive, const EndCheck* check = nullptr) {
  switch (c.info->kind) {
    case Kind::kPursuit: return BarePursuit(c, drive, check);
    case Kind::kRotation: return BareRotation(c, drive, check);
    case Kind::kDefending: return BareGoal(c, drive, check, /*fresh_world_per_shot=*/true);
    case Kind::kKeeper: return BareGoal(c, drive, check, /*fresh_world_per_shot=*/false);
  }
  return 0;
}

// One untimed replay must leave every body exactly where the full run left it.
void CheckReplay(const Case& c) {
  size_t end = 0;
  long mismatches = 0;
  const EndCheck check = [&](const sim::SoccerWorld& world, int balls) {
    Require(end < c.ends.size(), "more ends than recorded");
    const std::vector<b2Transform>& want = c.ends[end++];
    std::vector<b2Transform> got;
    for (int i = 0; i < world.robot_count(); ++i) got.push_back(State(world.robot(i)));
    for (int i = 0; i < balls; ++i) got.push_back(State(world.ball(i)));
    Require(got.size() == want.size(), "bodies at an end");
    for (size_t i = 0; i < got.size(); ++i) mismatches += !Same(got[i], want[i]);
  };
  Require(RunBare(c, Drive::kReplay, &check) == c.world_steps, "replayed steps");
  Require(end == c.ends.size(), "every end replayed");
  Require(mismatches == 0, std::to_string(mismatches) + " bodies end elsewhere in the replay");
}

Case MakeCase(const Variant& variant) {
  const ScenarioInfo& info = *variant.info;
  Case c;
  c.info = &info;
  c.scenario = LoadScenario(SourcePath(info.scenario_file));
  const bool before = variant.body == Body::kElevenPieces;
  c.scenario.mutable_platform()->set_robot_body(before ? pb::Platform::ELEVEN_PIECES : pb::Platform::TWO_PIECES);
  // The platform before issue 15 also met the ball discretely (sim/platform.h).
  c.scenario.mutable_platform()->set_ball_contact(before ? pb::Platform::DISCRETE : pb::Platform::CONTINUOUS);
  c.network = LoadNetwork(SourcePath(info.network_file));
  c.platform = PlatformOf(c.scenario);
  const bool goal = info.kind == Kind::kDefending || info.kind == Kind::kKeeper;
  ScheduleRecorder rec(goal, /*ball_per_robot=*/info.kind == Kind::kPursuit);
  c.reference = Evaluate(c.network.get(), c.scenario, kDefaultSeed, &rec);
  rec.Finish();
  switch (info.kind) {
    case Kind::kPursuit: BuildPursuit(c, rec); break;
    case Kind::kRotation: BuildRotation(c, rec); break;
    case Kind::kDefending: BuildDefending(c, rec); break;
    case Kind::kKeeper: BuildKeeper(c, rec); break;
  }
  CheckReplay(c);
  return c;
}

// Built on first use (the recording evaluation and the check are not timed) and kept for the
// whole run.
const Case& GetCase(const Variant& variant) {
  static std::map<const Variant*, std::unique_ptr<Case>> cases;
  auto& slot = cases[&variant];
  if (!slot) slot = std::make_unique<Case>(MakeCase(variant));
  return *slot;
}

// ---- Benchmarks ---------------------------------------------------------------------------

void SetCounters(benchmark::State& state, const Case& c, bool full) {
  const double n = static_cast<double>(state.iterations());
  state.counters["robot_steps"] = benchmark::Counter(n * c.robot_steps, benchmark::Counter::kIsRate);
  state.counters["world_steps"] = benchmark::Counter(n * c.world_steps, benchmark::Counter::kIsRate);
  state.counters["s/robot_step"] =
      benchmark::Counter(n * c.robot_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  if (full) state.counters["evals"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.SetLabel("robot_steps/eval=" + std::to_string(c.robot_steps) +
                 " world_steps/eval=" + std::to_string(c.world_steps));
}

const Case* CaseOrSkip(benchmark::State& state, const Variant* variant) {
  try {
    return &GetCase(*variant);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return nullptr;
  }
}

void BM_Full(benchmark::State& state, const Variant* variant) {
  const Case* c = CaseOrSkip(state, variant);
  if (!c) {
    for (auto _ : state) {}
    return;
  }
  double fitness = 0;
  for (auto _ : state) {
    const Evaluation e = Evaluate(c->network.get(), c->scenario, kDefaultSeed);
    fitness = e.fitness;   // Evaluate cannot be optimised away (another translation unit)
  }
  if (fitness != c->reference.fitness) {
    state.SkipWithError(("the evaluation is not deterministic: fitness " + std::to_string(fitness) + ", recorded " +
                         std::to_string(c->reference.fitness)).c_str());
  }
  SetCounters(state, *c, /*full=*/true);
}

void BM_Bare(benchmark::State& state, const Variant* variant, Drive drive) {
  const Case* c = CaseOrSkip(state, variant);
  if (!c) {
    for (auto _ : state) {}
    return;
  }
  long steps = 0;
  for (auto _ : state) {
    steps = RunBare(*c, drive);
    benchmark::DoNotOptimize(steps);
  }
  if (steps != c->world_steps) state.SkipWithError("the bare run made a different number of steps");
  SetCounters(state, *c, /*full=*/false);
}

// ---- Reporting ----------------------------------------------------------------------------

// Passes every run on to the normal reporter and keeps the CPU time per evaluation of each
// benchmark (the mean over repetitions, when there are repetitions).
class CollectingReporter : public benchmark::BenchmarkReporter {
 public:
  explicit CollectingReporter(std::unique_ptr<benchmark::BenchmarkReporter> inner) : inner_(std::move(inner)) {}

  bool ReportContext(const Context& context) override {
    inner_->SetOutputStream(&GetOutputStream());
    inner_->SetErrorStream(&GetErrorStream());
    return inner_->ReportContext(context);
  }
  void ReportRuns(const std::vector<Run>& runs) override {
    inner_->ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) {
        ++errors_;
        continue;
      }
      const std::string name = run.run_name.function_name;
      Result& r = results_[name];
      const double seconds_per_eval = run.cpu_accumulated_time / static_cast<double>(run.iterations);
      if (run.run_type == Run::RT_Aggregate) {
        if (run.aggregate_name == "mean") r.mean = seconds_per_eval, r.has_mean = true;
      } else {
        r.sum += seconds_per_eval;
        ++r.count;
      }
    }
  }
  void Finalize() override { inner_->Finalize(); }
  int errors() const { return errors_; }

  // CPU seconds per evaluation, or a negative number when the benchmark did not run.
  double SecondsPerEval(const std::string& name) const {
    const auto it = results_.find(name);
    if (it == results_.end()) return -1;
    if (it->second.has_mean) return it->second.mean;
    return it->second.count ? it->second.sum / it->second.count : -1;
  }

 private:
  struct Result {
    double mean = 0, sum = 0;
    bool has_mean = false;
    int count = 0;
  };
  std::unique_ptr<benchmark::BenchmarkReporter> inner_;
  std::map<std::string, Result> results_;
  int errors_ = 0;
};

// CPU seconds per robot-step of a variant's benchmark of `kind`, or a negative number.
double SecondsPerRobotStep(const CollectingReporter& reporter, const Variant& v, const char* kind) {
  const double per_eval = reporter.SecondsPerEval(v.Name(kind));
  if (per_eval <= 0) return -1;
  return per_eval / static_cast<double>(GetCase(v).robot_steps);   // built already: it ran
}

void PrintOverheads(const CollectingReporter& reporter, std::FILE* out) {
  constexpr double kTarget = 0.25;
  bool header = false;
  std::string overheads;
  for (const Variant& v : kVariants) {
    const double full = reporter.SecondsPerEval(v.Name("Full"));
    const double bare = reporter.SecondsPerEval(v.Name("Bare"));
    const double spin = reporter.SecondsPerEval(v.Name("BareSpin"));
    if (full <= 0 || bare <= 0) continue;
    const Case& c = GetCase(v);   // built already: both benchmarks ran
    if (!header) {
      std::fprintf(out,
                   "\nCost per robot-step, this run (CPU time). full: cgnp::Evaluate; bare: the same worlds, bodies "
                   "and steps with the\nrecorded wheel commands replayed, no networks, sensor reads or objectives; "
                   "spin: bare with every robot\nspinning at (0.5, -0.5) instead (information only). (11): the "
                   "eleven-piece robot.\n"
                   "%-21s %11s %11s %13s %13s %10s %10s %10s %9s %9s\n",
                   "scenario", "robot_steps", "world_steps", "full r-st/s", "bare r-st/s", "full ns", "bare ns",
                   "spin ns", "full/bare", "full/spin");
      header = true;
    }
    const double rs = static_cast<double>(c.robot_steps);
    char spin_ns[32] = "-", spin_ratio[32] = "-";
    if (spin > 0) {
      std::snprintf(spin_ns, sizeof spin_ns, "%.1f", spin / rs * 1e9);
      std::snprintf(spin_ratio, sizeof spin_ratio, "%.3f", full / spin);
    }
    const std::string name =
        FindScenarioType(c.scenario.kind_case())->name + (v.body == Body::kElevenPieces ? " (11)" : "");
    std::fprintf(out, "%-21s %11ld %11ld %13.0f %13.0f %10.1f %10.1f %10s %9.3f %9s\n", name.c_str(),
                 c.robot_steps, c.world_steps, rs / full, rs / bare, full / rs * 1e9, bare / rs * 1e9, spin_ns,
                 full / bare, spin_ratio);
    char line[256];
    const double overhead = full / bare - 1;
    std::snprintf(line, sizeof line,
                  "  %-21s overhead of networks, variables and objectives over bare Box2D: %+.1f%%  (target <= "
                  "%.0f%%: %s)\n",
                  name.c_str(), 100 * overhead, 100 * kTarget, overhead <= kTarget ? "ok" : "ABOVE");
    overheads += line;
  }
  if (header) std::fprintf(out, "\n%s", overheads.c_str());
}

// The two-piece robot against the eleven-piece one, per robot-step: the full evaluation's
// ratio, and the floor, the two-piece robot's bare Box2D step over the eleven-piece full one
// (networks cannot cost less than nothing). Target: the ratio at most 0.8 or the floor.
void PrintBodies(const CollectingReporter& reporter, std::FILE* out) {
  constexpr double kTarget = 0.8;
  constexpr size_t kScenarioCount = std::size(kScenarios);
  bool header = false;
  for (size_t i = 0; i < kScenarioCount; ++i) {
    const Variant& two = kVariants[i];
    const Variant& eleven = kVariants[i + kScenarioCount];
    const double full2 = SecondsPerRobotStep(reporter, two, "Full");
    const double full11 = SecondsPerRobotStep(reporter, eleven, "Full");
    const double bare2 = SecondsPerRobotStep(reporter, two, "Bare");
    if (full2 <= 0 || full11 <= 0 || bare2 <= 0) continue;
    if (!header) {
      std::fprintf(out,
                   "\nTwo-piece robot against eleven pieces, CPU per robot-step, this run (floor: two-piece bare / "
                   "eleven-piece full)\n%-16s %10s %10s %10s %8s %8s %8s\n",
                   "scenario", "full 11 ns", "full 2 ns", "bare 2 ns", "ratio", "floor", "target");
      header = true;
    }
    const double ratio = full2 / full11, floor = bare2 / full11, target = std::max(kTarget, floor);
    std::fprintf(out, "%-16s %10.1f %10.1f %10.1f %8.3f %8.3f %8.3f %s\n",
                 FindScenarioType(GetCase(two).scenario.kind_case())->name.c_str(), full11 * 1e9, full2 * 1e9,
                 bare2 * 1e9, ratio, floor, target, ratio <= target ? "ok" : "ABOVE");
  }
}

void PrintSummary(const CollectingReporter& reporter, std::FILE* out) {
  PrintOverheads(reporter, out);
  PrintBodies(reporter, out);
  const double defending = reporter.SecondsPerEval(kVariants[2].Name("Full"));
  if (defending > 0) {
    const Case& c = GetCase(kVariants[2]);
    std::fprintf(out, "\nGoal Defending, %d shots, pong keeper: %.2f evaluations/s (%.1f ms per evaluation)\n",
                 c.scenario.goal_defending().shots(), 1 / defending, 1e3 * defending);
  }
}

bool HasFlag(int argc, char** argv, const char* flag) {
  const size_t n = std::strlen(flag);
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], flag, n) == 0 && (argv[i][n] == '=' || argv[i][n] == '\0')) return true;
  return false;
}

std::string FlagValue(int argc, char** argv, const char* flag) {
  const size_t n = std::strlen(flag);
  std::string value;
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], flag, n) == 0 && argv[i][n] == '=') value = argv[i] + n + 1;
  return value;
}

}  // namespace
}  // namespace cgnp

int main(int argc, char** argv) {
  using namespace cgnp;
  // A default minimum time per benchmark unless one is given (a per-benchmark MinTime would
  // override the command line).
  std::vector<char*> args(argv, argv + argc);
  std::string min_time = std::string("--benchmark_min_time=") + kDefaultMinTime;
  if (!HasFlag(argc, argv, "--benchmark_min_time")) args.insert(args.begin() + 1, min_time.data());
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;

  for (const Variant& v : kVariants) {
    benchmark::RegisterBenchmark(v.Name("Full").c_str(), BM_Full, &v)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(v.Name("Bare").c_str(), BM_Bare, &v, Drive::kReplay)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(v.Name("BareSpin").c_str(), BM_Bare, &v, Drive::kSpin)->Unit(benchmark::kMillisecond);
  }

  // The normal reporter, as --benchmark_format chooses it; the summary goes to stdout after
  // console output, to stderr after JSON or CSV (which stay parseable).
  const std::string format = FlagValue(n, args.data(), "--benchmark_format");
  std::unique_ptr<benchmark::BenchmarkReporter> inner;
  if (format == "json") {
    inner = std::make_unique<benchmark::JSONReporter>();
  } else if (format == "csv") {
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"   // deprecated, still supported
    inner = std::make_unique<benchmark::CSVReporter>();
#pragma GCC diagnostic pop
  } else {
    const bool color = isatty(STDOUT_FILENO) && !HasFlag(argc, argv, "--benchmark_color=false");
    inner = std::make_unique<benchmark::ConsoleReporter>(color ? benchmark::ConsoleReporter::OO_Color
                                                               : benchmark::ConsoleReporter::OO_None);
  }
  CollectingReporter reporter(std::move(inner));
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::fflush(stdout);
  PrintSummary(reporter, format == "json" || format == "csv" ? stderr : stdout);
  benchmark::Shutdown();
  if (reporter.errors() > 0) {
    std::fprintf(stderr, "cgnp-sim-bench: %d benchmark(s) failed (ERROR OCCURRED above)\n", reporter.errors());
    return 1;
  }
  return 0;
}
