// libFuzzer harness for the body's reader of server messages: each line of
// the input is one datagram for parse_server_message, as the basic agent
// reads it. A refusal must say why; what it accepts must print to text that
// parses back and prints the same (numbers settle after one print); and the
// world model must take what the body gives it (init, server_param,
// fullstate) without a crash or undefined behaviour. Built and run by
// tests/protocol/test_fuzz_server_message.sh.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <variant>

#include "icp/agent/world_model.hpp"
#include "icp/protocol/param_table.hpp"
#include "icp/protocol/server_message_parser.hpp"
#include "icp/protocol/server_message_printer.hpp"

namespace {

void one_datagram(std::string_view text, icp::agent::WorldModel& wm) {
  std::string error;
  const auto m = icp::protocol::parse_server_message(text, &error);
  if (!m) {
    if (error.empty()) __builtin_trap();
    return;
  }
  const std::string printed = icp::protocol::format_server_message(*m);
  const auto again = icp::protocol::parse_server_message(printed, &error);
  if (!again || icp::protocol::format_server_message(*again) != printed) {
    std::fprintf(stderr, "read:    %.*s\nprinted: %s\nreread:  %s\n", static_cast<int>(text.size()),
                 text.data(), printed.c_str(),
                 again ? icp::protocol::format_server_message(*again).c_str() : error.c_str());
    __builtin_trap();
  }
  // What BasicAgent does with them.
  if (const auto* init = std::get_if<icp::protocol::InitReply>(&*m)) {
    wm.set_identity(init->side, init->unum);
  } else if (const auto* sp = std::get_if<icp::protocol::ServerParamMessage>(&*m)) {
    icp::protocol::ServerParams p = wm.params();
    icp::protocol::apply_server_param(p, sp->form);
    wm.set_params(p);
  } else if (const auto* fs = std::get_if<icp::protocol::FullState>(&*m)) {
    wm.update(*fs);
    (void)wm.snapshot();
    (void)wm.ball_owner();
    (void)wm.ball_pos_in(10);
    if (const auto* self = wm.self()) (void)wm.player_pos_in(*self, 10);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  icp::agent::WorldModel wm;
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    one_datagram(rest.substr(0, nl), wm);
    if (nl == std::string_view::npos) break;
    rest.remove_prefix(nl + 1);
  }
  return 0;
}
