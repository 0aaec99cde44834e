#ifndef CGNP_WORKER_SCENARIOS_FRAME_LOG_H_
#define CGNP_WORKER_SCENARIOS_FRAME_LOG_H_

#include <string>

#include "scenarios/evaluation.h"

namespace cgnp {

// Records every step of an evaluation as one CSV row per robot and ball, for reading an
// episode closely (where the keeper was when a shot went in, how it came back from a
// displacement) where a picture shows only trails:
//   step,kind,index,x_mm,y_mm,heading_deg,vx_mm_s,vy_mm_s,left,right
// `kind` is "robot" or "ball"; heading and wheel commands are empty for balls. A shot or a
// displacement shows as a jump of the ball or the robot between two steps.
class FrameLog : public EpisodeRecorder {
 public:
  void Frame(const sim::SoccerWorld& world) override;

  // The header and every row recorded so far.
  const std::string& csv() const { return csv_; }
  long frames() const { return frames_; }

 private:
  std::string csv_ = "step,kind,index,x_mm,y_mm,heading_deg,vx_mm_s,vy_mm_s,left,right\n";
  long frames_ = 0;
};

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_FRAME_LOG_H_
