// A datagram longer than rcssserver's 8,192 bytes is refused whole, answered
// and counted (issue 17 item 6): a valid 8,199-byte message of commands is
// not half-executed, and one of exactly 8,192 bytes is executed whole.
#include <gtest/gtest.h>

#include <thread>

#include "icp/sim/server.hpp"
#include "server_thread.hpp"
#include "udp_test_client.hpp"

namespace icp::sim {
namespace {

using test_support::Client;

/// `(look)` repeated, then `(ear on)`, padded with spaces to `size` bytes.
std::string commands_of_size(std::size_t size) {
  std::string text;
  while (text.size() + 6 + 8 <= size) text += "(look)";
  text += "(ear on)";
  text.append(size - text.size(), ' ');
  return text;
}

/// How many replies arrive within a short while, and the first of them.
std::pair<int, std::string> drain(Client& c) {
  std::pair<int, std::string> out{0, ""};
  while (auto m = c.receive(300)) {
    if (out.first++ == 0) out.second = *m;
  }
  return out;
}

class DatagramSize : public ::testing::Test {
 protected:
  static constexpr const char* kJson =
      R"({"name": "t", "play_mode": "before_kick_off", "ball": {"pos": [0, 0]},
      "teams": {"left": {"name": null, "players": [{"unum": 4, "control": "external", "pos": [-5, 0]}]}}})";
  test_support::ServerThread server{test_support::test_options(1, 10000, false),
                                    protocol::ServerParams{}, kJson};
};

TEST_F(DatagramSize, AValidMessageOver8192BytesIsRefusedWholeAndCounted) {
  Client t;
  t.server = protocol::make_endpoint("127.0.0.1", server->trainer_port());
  const std::string big = commands_of_size(8199);
  ASSERT_EQ(big.size(), 8199u);
  t.send(big.substr(0, big.size() - 1));  // with the trailing NUL: 8,199 bytes
  const auto [replies, first] = drain(t);
  EXPECT_EQ(replies, 1);  // not 1,364 looks and an (ok ear on)
  EXPECT_EQ(first, "(error illegal_command_form)");
  EXPECT_EQ(server->oversized_datagrams(), 1);
  EXPECT_EQ(server->protocol_errors(), 1);
}

TEST_F(DatagramSize, AMessageOfExactly8192BytesIsExecutedWhole) {
  Client t;
  t.server = protocol::make_endpoint("127.0.0.1", server->trainer_port());
  const std::string text = commands_of_size(8191);  // + NUL = 8,192
  t.send(text);
  int looks = 0;
  bool ear = false;
  while (auto m = t.receive(300)) {
    looks += m->rfind("(ok look", 0) == 0 ? 1 : 0;
    ear = ear || *m == "(ok ear on)";
  }
  EXPECT_EQ(looks, static_cast<int>((8191 - 8) / 6));
  EXPECT_TRUE(ear);
  EXPECT_EQ(server->oversized_datagrams(), 0);
}

TEST_F(DatagramSize, PlayerPortsRefuseOversizedDatagramsToo) {
  Client c;
  c.server = protocol::make_endpoint("127.0.0.1", server->player_port());
  c.send("(init Ours (version 15))" + std::string(8200, ' '));
  EXPECT_EQ(c.receive(), "(error illegal_command_form)");
  c.server = protocol::make_endpoint("127.0.0.1", server->player_port());
  c.send("(init Ours (version 15))");
  ASSERT_EQ(c.receive(), "(init l 4 before_kick_off)");
  c.send("(move -10 0)" + std::string(9000, ' '));
  EXPECT_EQ(c.receive_starting("(error"), "(error illegal_command_form)");
  EXPECT_EQ(server->oversized_datagrams(), 2);
}

}  // namespace
}  // namespace icp::sim
