// libFuzzer harness for the player and trainer command parsers: any input
// must parse without crashing, undefined behaviour or unbounded recursion,
// every command it yields must print to text that parses back to the same
// command, and the argument ranges (command_limits) judge every command
// without undefined behaviour. Built and run by
// tests/protocol/test_fuzz_command_parser.sh.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "icp/protocol/command_limits.hpp"
#include "icp/protocol/command_parser.hpp"
#include "icp/protocol/command_printer.hpp"
#include "icp/protocol/sexp.hpp"

namespace {

template <typename Command, typename Parse>
void check_round_trip(const std::vector<Command>& commands, Parse parse) {
  for (const Command& c : commands) {
    const std::string text = icp::protocol::format_command(c);
    const auto again = parse(text);
    if (!again.ok() || again.commands.size() != 1) __builtin_trap();
    // Numbers print exactly: the command itself comes back.
    if (!(again.commands[0] == c)) __builtin_trap();
    // The ranges are a pure function of the command: the same verdict twice.
    const icp::protocol::ServerParams params;
    if (icp::protocol::out_of_range(c, params) !=
        icp::protocol::out_of_range(again.commands[0], params)) {
      __builtin_trap();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto player = icp::protocol::parse_player_message(text);
  check_round_trip(player.commands, icp::protocol::parse_player_message);
  if (!player.ok() && player.error.empty()) __builtin_trap();
  const auto trainer = icp::protocol::parse_trainer_message(text);
  check_round_trip(trainer.commands, icp::protocol::parse_trainer_message);
  const auto forms = icp::protocol::read_sexps(text);
  for (const auto& f : forms.forms) {
    const std::string printed = icp::protocol::to_string(f);
    const auto back = icp::protocol::read_sexps(printed);
    if (!back.ok() || back.forms.size() != 1 ||
        icp::protocol::to_string(back.forms[0]) != printed) {
      __builtin_trap();
    }
  }
  return 0;
}
