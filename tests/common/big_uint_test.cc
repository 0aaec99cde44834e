#include "util/big_uint.h"

#include <gtest/gtest.h>

namespace cgnp {
namespace {

TEST(BigUintTest, SmallProducts) {
  BigUint n(1);
  n *= 2001;
  n *= 2;
  n *= 181;
  EXPECT_EQ(n.ToDecimal(), "724362");
  EXPECT_EQ(BigUint(0).ToDecimal(), "0");
  BigUint zero(7);
  zero *= 0;
  EXPECT_EQ(zero.ToDecimal(), "0");
}

TEST(BigUintTest, CarriesAcrossLimbs) {
  BigUint n(999999999);
  n *= 1000000001;  // 999999999999999999
  EXPECT_EQ(n.ToDecimal(), "999999999999999999");
  BigUint m(1000000000);
  m *= 1000000000;
  EXPECT_EQ(m.ToDecimal(), "1000000000000000000");
}

TEST(BigUintTest, PowersBeyondSixtyFourBits) {
  BigUint n(1);
  for (int i = 0; i < 72; ++i) n *= 10;
  EXPECT_EQ(n.ToDecimal(), "1" + std::string(72, '0'));
  BigUint p(1);
  for (int i = 0; i < 4; ++i) p *= 18446744073709551615ull;  // (2^64 - 1)^4
  EXPECT_EQ(p.ToDecimal(),
            "115792089237316195398462578067141184799968521174335529155754622898352762650625");
}

}  // namespace
}  // namespace cgnp
