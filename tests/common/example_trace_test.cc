// The worked example of Section 6.2.4 against the thesis's tables.
#include <gtest/gtest.h>

#include <sstream>

#include "cgnp/network_io.h"
#include "network_builder.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

TEST(ExampleTraceTest, SixExecutionsReproduceTables6_1To6_6) {
  auto network = LoadNetwork(testing::SourcePath("configs/examples/cgnp_example.textproto"));
  std::ostringstream csv;
  CsvTraceWriter writer(csv);
  FixedEnvironment env;
  ExecutionContext ctx{env, pb::TARGET_BALL, &writer, 1};
  for (int i = 0; i < 6; ++i) network->Execute(ctx);
  EXPECT_EQ(csv.str(), ReadFile(testing::SourcePath("tests/data/cgnp_example_trace.csv")));
}

}  // namespace
}  // namespace cgnp
