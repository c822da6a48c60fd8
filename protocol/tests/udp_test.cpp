// The UDP endpoint: a server socket and a client that follows the server's
// per-client port, as rcssserver's clients do.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "icp/protocol/udp_client.hpp"
#include "icp/protocol/udp_socket.hpp"

namespace icp::protocol {
namespace {

std::optional<Datagram> receive_within(const UdpSocket& socket, int timeout_ms) {
  if (!socket.wait_readable(timeout_ms)) return std::nullopt;
  return socket.receive();
}

TEST(Udp, ClientTalksToTheServerAndFollowsItsReplyPort) {
  const UdpSocket main_port("127.0.0.1", 0);
  ASSERT_NE(main_port.port(), 0);
  EXPECT_FALSE(main_port.receive());
  UdpClient client("localhost", main_port.port());
  client.send("(init ICP (version 15))");
  const auto hello = receive_within(main_port, 2000);
  ASSERT_TRUE(hello);
  EXPECT_EQ(hello->text, std::string("(init ICP (version 15))\0", 24));  // rcssserver's NUL
  // The server answers from a port of its own for this client.
  const UdpSocket own_port("127.0.0.1", 0);
  ASSERT_TRUE(own_port.send_to(hello->from, "(init l 1 before_kick_off)"));
  EXPECT_EQ(client.receive(2000, true), "(init l 1 before_kick_off)");
  EXPECT_EQ(client.server().addr.sin_port,
            make_endpoint("127.0.0.1", own_port.port()).addr.sin_port);
  client.send("(done)");
  const auto done = receive_within(own_port, 2000);
  ASSERT_TRUE(done);
  EXPECT_EQ(done->text, std::string("(done)\0", 7));
  EXPECT_FALSE(client.receive(10));
}

TEST(Udp, BadAddressesAreClearErrors) {
  EXPECT_THROW(make_endpoint("no.such.host.invalid", 6000), std::invalid_argument);
  EXPECT_EQ(make_endpoint("127.0.0.1", 6000).to_string(), "127.0.0.1:6000");
}

}  // namespace
}  // namespace icp::protocol
