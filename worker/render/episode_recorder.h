#ifndef CGNP_WORKER_RENDER_EPISODE_RECORDER_H_
#define CGNP_WORKER_RENDER_EPISODE_RECORDER_H_

#include <vector>

#include "scenarios/evaluation.h"
#include "sim/robot.h"

namespace cgnp {

// Where a body was after one step, in millimetres and degrees (a ball's heading is 0).
using TrailPoint = sim::Pose;

// One body's path over an episode: polylines (pieces), a new one after every cut and
// wherever the body jumped (was placed somewhere else, as between shots).
struct Trail {
  std::vector<std::vector<TrailPoint>> pieces;

  bool empty() const { return pieces.empty(); }
  const TrailPoint& first() const { return pieces.front().front(); }
  const TrailPoint& last() const { return pieces.back().back(); }
};

// Records every robot's and ball's trail from the frames of an evaluation, until it has
// seen `max_cuts` cuts (then it ignores the rest; a negative limit records everything).
// Steps in which a body did not move at all (a robot switched off, a sensor ball) add no
// point.
class TrailRecorder : public EpisodeRecorder {
 public:
  // A step longer than this is a jump, not motion: Box2D moves nothing more than 200 mm a
  // step, and no robot or ball of the scenarios comes near 100 mm (6 m/s).
  static constexpr double kJumpMm = 100;

  explicit TrailRecorder(int max_cuts = -1) : max_cuts_(max_cuts) {}

  void Frame(const sim::SoccerWorld& world) override;
  void Cut() override;

  const std::vector<Trail>& robots() const { return robots_; }
  const std::vector<Trail>& balls() const { return balls_; }
  // Frames recorded, and cuts seen while recording.
  long frames() const { return frames_; }
  int cuts() const { return cuts_; }
  // Whether the limit is reached and frames are now ignored.
  bool full() const { return max_cuts_ >= 0 && cuts_ >= max_cuts_; }

 private:
  void Add(Trail& trail, const TrailPoint& point) const;

  int max_cuts_;
  int cuts_ = 0;
  long frames_ = 0;
  bool broken_ = false;   // a cut since the last frame: every trail starts a new piece
  std::vector<Trail> robots_;
  std::vector<Trail> balls_;
};

}  // namespace cgnp

#endif  // CGNP_WORKER_RENDER_EPISODE_RECORDER_H_
