#include "icp/protocol/server_message_printer.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "icp/protocol/number_format.hpp"

namespace icp::protocol {
namespace {

std::string num(double v) { return format_number(v); }

struct ServerMessagePrinter {
  std::string operator()(const InitReply& m) const {
    return fmt::format("(init {} {} {})", m.side, m.unum, m.play_mode);
  }
  std::string operator()(const ReconnectReply& m) const {
    return fmt::format("(reconnect {} {})", m.side, m.play_mode);
  }
  std::string operator()(const FullState& fs) const {
    // This server has no pointing arms: rcssserver's idle arm.
    std::string s = fmt::format(
        "(fullstate {} (pmode {}) (vmode {} {}) (count {}) "
        "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score {} {}) ((b) {} {} {} {})",
        fs.time, fs.play_mode, fs.view_quality, fs.view_width, fmt::join(fs.counts, " "),
        fs.score_own, fs.score_opp, num(fs.ball_pos.x()), num(fs.ball_pos.y()),
        num(fs.ball_vel.x()), num(fs.ball_vel.y()));
    for (const FullStatePlayer& p : fs.players) {
      s += fmt::format(" ((p {} {}{} {}) {} {} {} {} {} {} (stamina {} {} {} {}){})", p.side,
                       p.unum, p.goalie ? " g" : "", p.type, num(p.pos.x()), num(p.pos.y()),
                       num(p.vel.x()), num(p.vel.y()), num(p.body), num(p.neck), num(p.stamina),
                       num(p.effort), num(p.recovery), num(p.capacity),
                       p.tackling ? " t"
                       : p.kicked ? " k"
                                  : "");
    }
    return s + ")";
  }
  std::string operator()(const Think&) const { return "(think)"; }
  std::string operator()(const ServerParamMessage& m) const { return to_string(m.form); }
  std::string operator()(const HearReferee& m) const {
    return fmt::format("(hear {} referee {})", m.time, m.message);
  }
  std::string operator()(const ErrorMessage& m) const { return "(error " + m.word + ")"; }
  std::string operator()(const OtherMessage& m) const { return "(" + m.head + ")"; }
};

}  // namespace

std::string format_server_message(const ServerMessage& message) {
  return std::visit(ServerMessagePrinter{}, message);
}

}  // namespace icp::protocol
