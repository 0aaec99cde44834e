#ifndef CGNP_COORDINATOR_TRAINING_CONFIG_H_
#define CGNP_COORDINATOR_TRAINING_CONFIG_H_

#include <cstdint>
#include <optional>
#include <string>

#include "proto/training.pb.h"

namespace cgnp {

// A training config read, with its preset applied and every default filled in, and the run
// definition workers need: the network template with every file reference inlined and the
// scenario resolved. Workers never read files.
struct TrainingPlan {
  pb::TrainingConfig config;
  pb::RunDefinition definition;   // run_id is set when the run starts
  std::string config_hash;        // identifies config + seed + definition, for --resume
  std::string preset;             // the preset applied ("" for none)
  std::optional<std::string> optimizer_override;   // train --optimizer, over the config's
  std::string config_path;        // the config file, absolute: the report finds it again
  std::string config_content_hash;   // of the file's bytes (Hex64(Fnv1a64)): did it change since?
};

// Reads `path` (text format). `preset` names one of its presets ("" for none); `seed`
// overrides the config's, `optimizer` its ga.optimizer (after the preset; part of the
// config_hash). Throws InputError naming the file and the place.
TrainingPlan LoadTrainingPlan(const std::string& path, const std::string& preset,
                              std::optional<std::uint64_t> seed,
                              const std::optional<std::string>& optimizer = std::nullopt);

// What a config trains on, without loading its network: the scenario as LoadTrainingPlan
// resolves it (the scenario file, the config's scenario_overrides, the preset's scenario)
// and the evaluation seed. For reading a run back where the template's files may not be
// reachable (the dashboard's replays). Throws InputError as LoadTrainingPlan does.
struct TrainingScenario {
  pb::Scenario scenario;
  std::uint64_t evaluation_seed = 0;
};
TrainingScenario LoadTrainingScenario(const std::string& path, const std::string& preset);

// Shot slices (dispatch.shot_slices, shot_slicing.h): the K the plan's dispatch asks for, 1
// when unset, 0 for auto.
int ShotSlices(const pb::DispatchSettings& dispatch);
// Sets dispatch's shot slicing from `text` ("auto" or K, as train --shot-slices takes it);
// throws InputError naming `where` for anything else.
void SetShotSlices(const std::string& text, const std::string& where, pb::DispatchSettings& dispatch);
// Refuses (InputError naming `where` and the setting) a K outside 1..256, and slices (K > 1
// or auto) of a scenario whose runs are not independent (the keeper, rotation, goal
// defending: scenarios/shot_blocks.h says why). LoadTrainingPlan calls it; so does train
// after --shot-slices.
void CheckShotSlices(const pb::DispatchSettings& dispatch, const pb::Scenario& scenario, const std::string& where);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_TRAINING_CONFIG_H_
