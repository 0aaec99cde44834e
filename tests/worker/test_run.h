#ifndef CGNP_TESTS_WORKER_TEST_RUN_H_
#define CGNP_TESTS_WORKER_TEST_RUN_H_

#include <string>

#include "cgnp.h"
#include "cgnp/genome.h"
#include "cgnp/network_io.h"
#include "dds/messages.h"
#include "proto/training.pb.h"
#include "scenarios/scenario_config.h"
#include "util/build_info.h"
#include "util/hash.h"
#include "util/text_file.h"

namespace cgnp::testing_run {

// A real run definition (the Pong keeper in Goal Defending, 20 shots) and the message that
// announces it, for the worker-service unit tests: building its RunEvaluator needs no DDS.
inline dds::RunDefinitionMsg DefinitionMsg(const std::string& run_id) {
  const std::string network_file = std::string(CGNP_SOURCE_DIR) + "/configs/networks/pong_keeper.textproto";
  const std::string scenario_file = std::string(CGNP_SOURCE_DIR) + "/configs/scenarios/goal_defending.textproto";
  pb::RunDefinition definition;
  definition.set_run_id(run_id);
  definition.set_name("unit test");
  *definition.mutable_network() = ParseNetworkText(ReadFile(network_file), network_file);
  *definition.mutable_scenario() = LoadScenario(scenario_file);
  definition.mutable_scenario()->mutable_goal_defending()->set_shots(20);
  definition.set_evaluation_seed(1);
  dds::RunDefinitionMsg msg;
  msg.run_id = run_id;
  msg.definition = definition.SerializeAsString();
  msg.content_hash = Fnv1a64(msg.definition);
  msg.build_fingerprint = kBuildFingerprint;
  msg.protocol_version = cgnp_WIRE_PROTOCOL_VERSION;
  return msg;
}

}  // namespace cgnp::testing_run

#endif  // CGNP_TESTS_WORKER_TEST_RUN_H_
