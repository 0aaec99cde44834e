// --listen and --token: what the dashboard accepts, and the rule that only a loopback
// dashboard may go without a token.
#include "dashboard/listen_address.h"

#include <gtest/gtest.h>

#include "util/input_error.h"

namespace cgnp {
namespace {

TEST(ListenAddressTest, AddressesAndPortsParse) {
  const ListenAddress a = ParseListenAddress("127.0.0.1:8416");
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 8416);
  EXPECT_TRUE(a.loopback);
  EXPECT_TRUE(ParseListenAddress("127.3.2.1:0").loopback);
  EXPECT_EQ(ParseListenAddress("127.0.0.1:0").port, 0);
  const ListenAddress v6 = ParseListenAddress("[::1]:9000");
  EXPECT_EQ(v6.host, "::1");
  EXPECT_TRUE(v6.loopback);
  EXPECT_FALSE(ParseListenAddress("0.0.0.0:8416").loopback);
  EXPECT_FALSE(ParseListenAddress("10.0.0.10:8416").loopback);
  EXPECT_FALSE(ParseListenAddress("[::]:8416").loopback);
  EXPECT_EQ(ParseListenAddress(kDefaultListen).loopback, true);
}

TEST(ListenAddressTest, AnythingElseIsRefusedNamingTheFlag) {
  for (const char* bad : {"", "127.0.0.1", "127.0.0.1:", "127.0.0.1:65536", "127.0.0.1:-1", "127.0.0.1:80x",
                          "localhost:8416", "example.org:80", "::1:8416", "[::1:8416", "1.2.3:80", ":8416"}) {
    try {
      ParseListenAddress(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--listen " + std::string(bad) + ":", 0), 0u) << e.what();
    }
  }
}

TEST(ListenAddressTest, OnlyALoopbackDashboardGoesWithoutAToken) {
  EXPECT_NO_THROW(CheckToken(ParseListenAddress("127.0.0.1:8416"), ""));
  EXPECT_THROW(CheckToken(ParseListenAddress("0.0.0.0:8416"), ""), InputError);
  EXPECT_THROW(CheckToken(ParseListenAddress("[::]:8416"), ""), InputError);
  EXPECT_NO_THROW(CheckToken(ParseListenAddress("0.0.0.0:8416"), "0123456789abcdef"));
  EXPECT_NO_THROW(CheckToken(ParseListenAddress("127.0.0.1:8416"), "0123456789abcdef"));
}

TEST(ListenAddressTest, ATokenIsLongAndUrlSafe) {
  const ListenAddress any = ParseListenAddress("0.0.0.0:8416");
  EXPECT_THROW(CheckToken(any, "short"), InputError);
  EXPECT_THROW(CheckToken(any, "0123456789abcdef&x=1"), InputError);
  EXPECT_THROW(CheckToken(any, "0123456789abcdef\"<"), InputError);
  EXPECT_NO_THROW(CheckToken(any, "a-b_c.d~e0123456789"));
}

}  // namespace
}  // namespace cgnp
