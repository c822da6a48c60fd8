#include "icp/protocol/server_message_parser.hpp"

#include <cstddef>

#include "icp/protocol/number_format.hpp"
#include "observation_parser.hpp"

namespace icp::protocol {
namespace {

bool fail(std::string* error, const std::string& what) {
  if (error) *error = what;
  return false;
}

bool is_side(const SExp* e) { return e && e->is_atom() && (e->text == "l" || e->text == "r"); }

/// `((p SIDE UNUM [g] TYPE) X Y VX VY BODY NECK [ARM...] (stamina S E R C) [k|t])`
bool parse_player(const SExp& item, FullStatePlayer& p, std::string* error) {
  const SExp& id = item.items[0];
  if (!is_side(id.at(1)) || !id.at(2) || !id.at(2)->number()) {
    return fail(error, "fullstate player id is not (p l|r N ...)");
  }
  p.side = id.items[1].text[0];
  p.unum = saturating_int(*id.items[2].number());
  for (std::size_t i = 3; i < id.items.size(); ++i) {
    if (id.items[i].is_atom() && id.items[i].text == "g") {
      p.goalie = true;
    } else if (const auto type = id.items[i].number()) {
      p.type = saturating_int(*type);
    }
  }
  double v[6];
  std::size_t n = 0, i = 1;
  for (; i < item.items.size() && n < 6; ++i) {
    const auto x = item.items[i].number();
    if (!x) break;
    v[n++] = *x;
  }
  if (n < 6) return fail(error, "fullstate player needs x y vx vy body neck");
  p.pos = {v[0], v[1]};
  p.vel = {v[2], v[3]};
  p.body = v[4];
  p.neck = v[5];
  // What follows: the pointing arm's numbers (skipped), stamina, flags.
  for (; i < item.items.size(); ++i) {
    const SExp& rest = item.items[i];
    if (rest.is_form("stamina")) {
      double* const fields[] = {&p.stamina, &p.effort, &p.recovery, &p.capacity};
      for (std::size_t k = 0; k < 4 && k + 1 < rest.items.size(); ++k) {
        if (const auto x = rest.items[k + 1].number()) *fields[k] = *x;
      }
    } else if (rest.is_form("focus_point")) {
      p.focus_point = FocusPoint{rest.at(1) ? rest.at(1)->number().value_or(0.0) : 0.0,
                                 rest.at(2) ? rest.at(2)->number().value_or(0.0) : 0.0};
    } else if (rest.is_atom() && rest.text == "k") {
      p.kicked = true;
    } else if (rest.is_atom() && rest.text == "t") {
      p.tackling = true;
    }
  }
  return true;
}

bool parse_fullstate(const SExp& s, FullState& fs, std::string* error) {
  const auto t = s.at(1) ? s.at(1)->number() : std::nullopt;
  if (!t) return fail(error, "fullstate without a time");
  fs.time = saturating_int(*t);
  for (std::size_t i = 2; i < s.items.size(); ++i) {
    const SExp& item = s.items[i];
    if (!item.is_list() || item.items.empty()) continue;
    const std::string_view h = item.head();
    // A list where a word belongs is ignored like a missing word (it would
    // read as an empty one; found by the fuzzer).
    if (h == "pmode" && item.at(1) && item.items[1].is_atom()) {
      fs.play_mode = item.items[1].text;
    } else if (h == "vmode" && item.items.size() >= 3 && item.items[1].is_atom() &&
               item.items[2].is_atom()) {
      fs.view_quality = item.items[1].text;
      fs.view_width = item.items[2].text;
    } else if (h == "count") {
      for (std::size_t k = 0; k < fs.counts.size() && k + 1 < item.items.size(); ++k) {
        fs.counts[k] = saturating_int(item.items[k + 1].number().value_or(0));
      }
      if (item.items.size() > fs.counts.size() + 1) {  // v18+: change_focus
        fs.change_focus = saturating_int(item.items[fs.counts.size() + 1].number().value_or(0));
      }
    } else if (h == "score" && item.items.size() >= 3) {
      fs.score_own = saturating_int(item.items[1].number().value_or(0));
      fs.score_opp = saturating_int(item.items[2].number().value_or(0));
    } else if (item.items[0].is_form("b")) {
      double v[4];
      for (std::size_t k = 0; k < 4; ++k) {
        const SExp* x = item.at(k + 1);
        const auto num = x ? x->number() : std::nullopt;
        if (!num) return fail(error, "fullstate ball needs x y vx vy");
        v[k] = *num;
      }
      fs.ball_pos = {v[0], v[1]};
      fs.ball_vel = {v[2], v[3]};
    } else if (item.items[0].is_form("p")) {
      FullStatePlayer p;
      if (!parse_player(item, p, error)) return false;
      fs.players.push_back(p);
    }
  }
  return true;
}

int integer_at(const SExp& form, std::size_t i) {
  const SExp* e = form.at(i);
  return saturating_int(e ? e->number().value_or(0) : 0);
}

void parse_sense_body(const SExp& s, SenseBody& sb) {
  sb.time = integer_at(s, 1);
  for (std::size_t i = 2; i < s.items.size(); ++i) {
    const SExp& item = s.items[i];
    const std::string_view h = item.head();
    const auto number = [&](std::size_t k) {
      return item.at(k) ? item.at(k)->number() : std::nullopt;
    };
    if (h == "view_mode" && item.items.size() >= 3 && item.items[1].is_atom() &&
        item.items[2].is_atom()) {
      sb.view_quality = item.items[1].text;
      sb.view_width = item.items[2].text;
    } else if (h == "stamina") {
      sb.stamina = number(1).value_or(sb.stamina);
      sb.effort = number(2).value_or(sb.effort);
      sb.capacity = number(3).value_or(sb.capacity);
    } else if (h == "speed") {
      sb.speed = number(1).value_or(0.0);
      sb.speed_dir = integer_at(item, 2);
    } else if (h == "head_angle") {
      sb.head_angle = integer_at(item, 1);
    } else if (h == "change_focus") {
      sb.change_focus = integer_at(item, 1);
    } else if (h == "focus_point") {
      sb.focus_point = FocusPoint{number(1).value_or(0.0), number(2).value_or(0.0)};
    } else if (h == "tackle") {
      for (const SExp& part : item.items) {
        if (part.is_form("expires")) sb.tackle_expires = integer_at(part, 1);
        if (part.is_form("count")) sb.tackle_count = integer_at(part, 1);
      }
    } else {
      const std::pair<std::string_view, int SenseBody::*> counts[] = {
          {"kick", &SenseBody::kick},           {"dash", &SenseBody::dash},
          {"turn", &SenseBody::turn},           {"say", &SenseBody::say},
          {"turn_neck", &SenseBody::turn_neck}, {"catch", &SenseBody::catch_count},
          {"move", &SenseBody::move},           {"change_view", &SenseBody::change_view}};
      for (const auto& [name, member] : counts) {
        if (h == name) sb.*member = integer_at(item, 1);
      }
    }
  }
}

}  // namespace

std::optional<ServerMessage> parse_server_message(std::string_view text, std::string* error) {
  auto s = read_sexp(text, error);
  if (!s) return std::nullopt;
  if (s->head().empty()) {
    if (error) *error = "message is not a (head ...) list";
    return std::nullopt;
  }
  const std::string head(s->head());
  if (head == "fullstate") {
    FullState fs;
    if (!parse_fullstate(*s, fs, error)) return std::nullopt;
    return fs;
  }
  if (head == "think") return Think{};
  if (head == "sense_body") {
    SenseBody sb;
    parse_sense_body(*s, sb);
    return sb;
  }
  if (head == "score" && s->items.size() == 4) {
    return ScoreMessage{integer_at(*s, 1), integer_at(*s, 2), integer_at(*s, 3)};
  }
  if (head == "init" && s->items.size() == 2 && s->items[1].is_atom() && s->items[1].text == "ok")
    return TrainerInitReply{};
  if (head == "init") {
    if (!is_side(s->at(1)) || !s->at(2) || !s->at(2)->number()) {
      if (error) *error = "init reply is not (init l|r UNUM PLAYMODE)";
      return std::nullopt;
    }
    return InitReply{s->items[1].text[0], saturating_int(*s->items[2].number()),
                     s->at(3) ? s->items[3].text : std::string()};
  }
  if (head == "reconnect") {
    if (!is_side(s->at(1))) {
      if (error) *error = "reconnect reply is not (reconnect l|r PLAYMODE)";
      return std::nullopt;
    }
    return ReconnectReply{s->items[1].text[0], s->at(2) ? s->items[2].text : std::string()};
  }
  if (head == "server_param") return ServerParamMessage{std::move(*s)};
  if (head == "hear" && s->items.size() >= 4 && s->items[1].text == "referee") {
    if (!s->items[3].is_atom()) {
      if (error) *error = "hear from the referee is not (hear referee TIME MESSAGE)";
      return std::nullopt;
    }
    return HearReferee{saturating_int(s->items[2].number().value_or(0)), s->items[3].text, true};
  }
  if (head == "hear" && s->items.size() >= 4 && s->items[2].text == "referee") {
    // A list there would read as an empty message (found by the fuzzer).
    if (!s->items[3].is_atom()) {
      if (error) *error = "hear from the referee is not (hear TIME referee MESSAGE)";
      return std::nullopt;
    }
    return HearReferee{saturating_int(s->items[1].number().value_or(0)), s->items[3].text, false};
  }
  if (head == "hear" && s->items.size() >= 4 && s->items[2].number()) {
    HearPlayer h{integer_at(*s, 1), integer_at(*s, 2), s->items[3].text == "our", 0, {}};
    const std::size_t message = h.teammate ? 5 : 4;
    if (h.teammate) h.unum = integer_at(*s, 4);
    if (!s->at(message) || s->items[message].is_list()) {
      if (error) *error = "hear from a player without a message";
      return std::nullopt;
    }
    h.message = s->items[message].text;
    return h;
  }
  if (head == "see") return detail::parse_see(*s, error);
  if (head == "ok") return detail::parse_ok(*s, error);
  if (head == "see_global") return detail::parse_look(*s, error);
  if (head == "error") return ErrorMessage{s->at(1) ? s->items[1].text : std::string()};
  return OtherMessage{head};
}

}  // namespace icp::protocol
