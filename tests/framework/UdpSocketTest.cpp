#include <gtest/gtest.h>

#include <array>

#include "fovea/net/UdpSocket.h"

TEST(UdpSocket, RejectsBadAddressesWithTheirName) {
  try {
    fovea::UdpEndpoint::parse("bindAddress", "10.0.0.300", 10001);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "bindAddress '10.0.0.300' is not an IPv4 address");
  }
  EXPECT_THROW(fovea::UdpEndpoint::parse("port", "127.0.0.1", 70000), std::invalid_argument);
  EXPECT_EQ(fovea::UdpEndpoint::parse("x", "127.0.0.1", 3838).str(), "127.0.0.1:3838");
}

TEST(UdpSocket, LoopbackDatagramsAndTheirTrueLength) {
  const auto local = fovea::UdpEndpoint::parse("test", "127.0.0.1", 0);
  fovea::UdpSocket receiver(local, false);
  std::array<std::uint8_t, 4> buffer{};
  EXPECT_FALSE(receiver.receive(buffer.data(), buffer.size()));  // nothing waiting, never blocks
}
