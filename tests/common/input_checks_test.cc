// The shared input checks: files (util/input_file.h), UTF-8 (util/utf8.h), message values
// (util/message_checks.h), and the network limits (cgnp/network_limits.h), including that
// the deepest network a file may hold is one a worker can parse from a run definition.
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "cgnp/network_io.h"
#include "command_runner.h"
#include "proto/training.pb.h"
#include "util/input_error.h"
#include "util/input_file.h"
#include "util/message_checks.h"
#include "util/utf8.h"

namespace cgnp {
namespace {

using testing::TempDir;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Utf8Test, FindsTheFirstInvalidSequence) {
  EXPECT_FALSE(FirstInvalidUtf8("plain ascii"));
  EXPECT_FALSE(FirstInvalidUtf8("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"));
  EXPECT_EQ(FirstInvalidUtf8("ab\xff"), 2u);
  EXPECT_EQ(FirstInvalidUtf8("\xc0\x80"), 0u);           // overlong NUL
  EXPECT_EQ(FirstInvalidUtf8("x\xe0\x80\x80"), 1u);      // overlong
  EXPECT_EQ(FirstInvalidUtf8("\xed\xa0\x80"), 0u);       // a surrogate
  EXPECT_EQ(FirstInvalidUtf8("\xf4\x90\x80\x80"), 0u);   // above U+10FFFF
  EXPECT_EQ(FirstInvalidUtf8("ok\xe2\x82"), 2u);         // cut off
  EXPECT_EQ(FirstInvalidUtf8("\x80"), 0u);               // a stray continuation byte
}

TEST(Utf8Test, ErrorsGiveLineAndColumn) {
  EXPECT_EQ(ErrorOf([] { CheckUtf8Text("a\nbc\xfe", "f.txt"); }), "f.txt:2:3: not valid UTF-8 (byte 0xFE)");
}

TEST(InputFileTest, RefusesSpecialFilesWithoutBlocking) {
  TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(ErrorOf([&] { ReadInputFile(dir / "fifo"); }), dir / "fifo" + ": is a FIFO, not a regular file");
  EXPECT_EQ(ErrorOf([] { ReadInputFile("/dev/zero"); }), "/dev/zero: is a device, not a regular file");
  EXPECT_EQ(ErrorOf([&] { ReadInputFile(dir.path().string()); }), dir.path().string() + ": is a folder, not a regular file");
  EXPECT_EQ(ErrorOf([&] { CheckInputFile(dir.path().string()); }), dir.path().string() + ": is a folder, not a regular file");
}

TEST(InputFileTest, ReadsUpToTheLimit) {
  TempDir dir;
  const std::string path = dir.File("a.txt", "12345");
  EXPECT_EQ(ReadInputFile(path, 5), "12345");
  EXPECT_NE(ErrorOf([&] { ReadInputFile(path, 4); }).find("is larger than"), std::string::npos);
}

TEST(MessageChecksTest, NamesTheFieldOfANonFiniteOrNonUtf8Value) {
  pb::Network network;
  network.add_nodes()->mutable_layout()->set_y(std::nan(""));
  EXPECT_EQ(ErrorOf([&] { CheckMessageValues(network, "n"); }), "n: nodes[0].layout.y: nan is not a finite number");
  network.mutable_nodes(0)->mutable_layout()->set_y(0);
  network.mutable_nodes(0)->set_name("\xff");
  EXPECT_EQ(ErrorOf([&] { CheckMessageValues(network, "n"); }), "n: nodes[0].name: not valid UTF-8");
}

// A network `levels` sub-networks deep, each an IfStatement with alleles at the bottom (the
// deepest a node goes).
pb::Network Nested(int levels) {
  pb::Network root;
  pb::Network* at = &root;
  for (int i = 0; i < levels; ++i) {
    pb::Node* node = at->add_nodes();
    node->add_connections(0);
    at = node->mutable_network()->mutable_inline_();
  }
  pb::Node* leaf = at->add_nodes();
  leaf->add_connections(0);
  leaf->add_connections(0);
  pb::IfStatement* if_node = leaf->mutable_if_statement();
  if_node->set_variable("LeftGoalInterceptDistance");
  if_node->mutable_compare_alleles()->set_max(10);
  if_node->mutable_compare_alleles()->set_increment(1);
  return root;
}

TEST(NetworkLimitsTest, TheDeepestNetworkAllowedReachesAWorker) {
  const pb::Network deepest = Nested(kMaxNetworkNesting);
  ASSERT_NO_THROW(BuildNetwork(deepest, BuildContext{"deep", "", "", 0}));
  pb::RunDefinition definition;
  *definition.mutable_network() = deepest;
  pb::RunDefinition parsed;
  EXPECT_TRUE(parsed.ParseFromString(definition.SerializeAsString()));

  const std::string error = ErrorOf([] { BuildNetwork(Nested(kMaxNetworkNesting + 1), BuildContext{"deep", "", "", 0}); });
  EXPECT_NE(error.find("deep: nodes[0]"), std::string::npos) << error;
  EXPECT_NE(error.find("nested more than"), std::string::npos) << error;
}

TEST(NetworkLimitsTest, NodesAreCountedAcrossNestedNetworks) {
  pb::Network wide;
  for (int i = 0; i < 2; ++i) {
    pb::Node* node = wide.add_nodes();
    node->add_connections(0);
    pb::Network* inner = node->mutable_network()->mutable_inline_();
    for (int k = 0; k < kMaxNetworkNodes / 2; ++k) {
      pb::Node* leaf = inner->add_nodes();
      leaf->add_connections(0);
      leaf->mutable_set_wheels();
    }
  }
  const std::string error = ErrorOf([&] { BuildNetwork(wide, BuildContext{"wide", "", "", 0}); });
  EXPECT_NE(error.find("more than 20000 nodes in all"), std::string::npos) << error;
}

}  // namespace
}  // namespace cgnp
