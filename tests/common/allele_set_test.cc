#include "cgnp/allele_set.h"

#include <gtest/gtest.h>

#include <cmath>

#include "util/input_error.h"

namespace cgnp {
namespace {

TEST(AlleleSetTest, InclusiveRangeCountsBothEnds) {
  const AlleleSet speed = AlleleSet::Range(-1, 1, 0.001);
  EXPECT_EQ(speed.size(), 2001u);
  EXPECT_DOUBLE_EQ(speed.value(0), -1.0);
  EXPECT_DOUBLE_EQ(speed.value(2000), 1.0);
  EXPECT_EQ(AlleleSet::Range(0, 180, 1).size(), 181u);
}

TEST(AlleleSetTest, ExclusiveEndsDropTheirGridValue) {
  EXPECT_EQ(AlleleSet::Range(0, 10, 1, true, false).size(), 10u);
  EXPECT_EQ(AlleleSet::Range(0, 10, 1, false, true).size(), 10u);
  EXPECT_EQ(AlleleSet::Range(0, 10, 1, true, true).size(), 9u);
  const AlleleSet open = AlleleSet::Range(0, 10, 1, true, true);
  EXPECT_FALSE(open.Contains(0));
  EXPECT_FALSE(open.Contains(10));
  EXPECT_TRUE(open.Contains(1));
  EXPECT_TRUE(open.Contains(9));
  EXPECT_DOUBLE_EQ(open.value(0), 1.0);
}

TEST(AlleleSetTest, MaxOffTheGridIsNotReached) {
  const AlleleSet set = AlleleSet::Range(0, 1, 0.3);  // 0, 0.3, 0.6, 0.9
  EXPECT_EQ(set.size(), 4u);
  EXPECT_FALSE(set.Contains(1.0));
  EXPECT_EQ(AlleleSet::Range(0, 1, 0.3, false, true).size(), 4u);  // 1 is not on the grid
}

TEST(AlleleSetTest, DecimalApproximationsOfGridValuesAreMembers) {
  const AlleleSet speed = AlleleSet::Range(-1, 1, 0.001);
  EXPECT_EQ(speed.IndexOf(0.895), 1895u);
  EXPECT_EQ(speed.IndexOf(0.1 * 3), 1300u);
  EXPECT_FALSE(speed.Contains(0.8955));
  EXPECT_FALSE(speed.Contains(1.001));
  EXPECT_FALSE(speed.Contains(-1.001));
}

TEST(AlleleSetTest, NonFiniteValuesAreNeverMembers) {
  const AlleleSet set = AlleleSet::Range(0, 10, 1);
  EXPECT_FALSE(set.Contains(std::nan("")));
  EXPECT_FALSE(set.Contains(INFINITY));
}

TEST(AlleleSetTest, EnumeratedSetsKeepTheirOrder) {
  const AlleleSet set = AlleleSet::Enumerated({5, -2, 7.5});
  EXPECT_EQ(set.size(), 3u);
  EXPECT_EQ(set.IndexOf(-2), 1u);
  EXPECT_DOUBLE_EQ(set.value(2), 7.5);
  EXPECT_FALSE(set.Contains(0));
}

TEST(AlleleSetTest, ValuesComeFromTheIndexAlone) {
  // The same index gives the same bits however it was reached.
  const AlleleSet set = AlleleSet::Range(-1, 1, 0.001);
  for (std::uint64_t i = 0; i < set.size(); i += 97) {
    EXPECT_EQ(set.IndexOf(set.value(i)), i);
    EXPECT_EQ(set.value(i), -1.0 + static_cast<double>(i) * 0.001);
  }
}

TEST(AlleleSetTest, MalformedSetsAreRejected) {
  pb::AlleleSet proto;
  proto.set_min(0);
  proto.set_max(1);
  EXPECT_THROW(AlleleSet::FromProto(proto, "x"), InputError);  // no increment
  proto.set_increment(0.5);
  proto.set_max(-1);
  EXPECT_THROW(AlleleSet::FromProto(proto, "x"), InputError);  // max < min
  proto.set_max(0);
  proto.set_min_exclusive(true);
  EXPECT_THROW(AlleleSet::FromProto(proto, "x"), InputError);  // empty
  proto.set_max(std::nan(""));
  EXPECT_THROW(AlleleSet::FromProto(proto, "x"), InputError);
  try {
    AlleleSet::FromProto(proto, "net.textproto: nodes[1].compare_alleles");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("net.textproto: nodes[1].compare_alleles"), std::string::npos);
  }
}

}  // namespace
}  // namespace cgnp
