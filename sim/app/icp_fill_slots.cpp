// icp_fill_slots: takes uniform numbers 1..N of a team on rcssserver and
// gives them back at once: rcssserver numbers a team's players in the order
// they connect, so a scenario's player 9 must be the ninth to connect. Each
// filler says (init TEAM) and then (bye) on the port that answered; the
// slot stays used and disabled, and sync mode does not wait for it.
#include <CLI/CLI.hpp>
#include <iostream>

#include "icp/protocol/command_line.hpp"
#include "icp/protocol/udp_socket.hpp"

int main(int argc, char** argv) {
  CLI::App app{"icp_fill_slots: take and leave a team's first uniform numbers on rcssserver"};
  std::string team, host = "127.0.0.1";
  int count = 0, port = 6000;
  app.add_option("--team", team, "team name")->required();
  app.add_option("--count", count, "how many slots (uniform numbers 1..N)")->required();
  app.add_option("--host", host, "server address");
  app.add_option("--port", port, "player port");
  if (const auto code = icp::protocol::parse_command_line(app, argc, argv)) return *code;
  namespace protocol = icp::protocol;
  for (int i = 0; i < count; ++i) {
    protocol::UdpSocket socket{"127.0.0.1", 0};
    socket.send_to(protocol::make_endpoint(host, static_cast<std::uint16_t>(port)),
                   "(init " + team + " (version 19))");
    std::optional<protocol::Datagram> reply;
    while (socket.wait_readable(2000) && (reply = socket.receive())) {
      if (reply->text.rfind("(init ", 0) == 0) break;
      reply.reset();
    }
    if (!reply) {
      std::cerr << "icp_fill_slots: no (init ...) answer for slot " << i + 1 << std::endl;
      return 1;
    }
    socket.send_to(reply->from, "(bye)");
  }
  return 0;
}
