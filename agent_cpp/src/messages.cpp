#include "icp/agent/messages.hpp"

namespace icp::agent::msg {
namespace {

bool fail(std::string* error, const std::string& what) {
  if (error) *error = what;
  return false;
}

bool parse_player(const Sexp& item, FullStatePlayer& p, std::string* error) {
  const Sexp& id = item.items[0];
  if (!id.is_list || id.items.size() < 3 || id.head() != "p")
    return fail(error, "fullstate player without (p SIDE UNUM ...)");
  const std::string& side = id.items[1].atom;
  const auto unum = id.items[2].number();
  if ((side != "l" && side != "r") || !unum) return fail(error, "fullstate player id is not (p l|r N ...)");
  p.side = side[0];
  p.unum = static_cast<int>(*unum);
  for (std::size_t i = 3; i < id.items.size(); ++i)
    if (id.items[i].atom == "g") p.goalie = true;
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
  for (; i < item.items.size(); ++i) {
    const Sexp& rest = item.items[i];
    if (rest.is_list && rest.head() == "stamina" && rest.items.size() >= 3) {
      p.stamina = rest.items[1].number().value_or(p.stamina);
      p.effort = rest.items[2].number().value_or(p.effort);
    } else if (!rest.is_list && rest.atom == "k") {
      p.kicked = true;
    } else if (!rest.is_list && rest.atom == "t") {
      p.tackling = true;
    }
  }
  return true;
}

bool parse_fullstate(const Sexp& s, FullState& fs, std::string* error) {
  const auto t = s.at(1) ? s.at(1)->number() : std::nullopt;
  if (!t) return fail(error, "fullstate without a time");
  fs.time = static_cast<int>(*t);
  for (std::size_t i = 2; i < s.items.size(); ++i) {
    const Sexp& item = s.items[i];
    if (!item.is_list || item.items.empty()) continue;
    const std::string_view h = item.head();
    if (h == "pmode" && item.at(1)) {
      fs.playmode = item.items[1].atom;
    } else if (h == "score" && item.items.size() >= 3) {
      fs.score_own = static_cast<int>(item.items[1].number().value_or(0));
      fs.score_opp = static_cast<int>(item.items[2].number().value_or(0));
    } else if (item.items[0].is_list && item.items[0].head() == "b") {
      double v[4];
      for (int k = 0; k < 4; ++k) {
        const Sexp* x = item.at(static_cast<std::size_t>(k + 1));
        const auto num = x ? x->number() : std::nullopt;
        if (!num) return fail(error, "fullstate ball needs x y vx vy");
        v[k] = *num;
      }
      fs.ball_pos = {v[0], v[1]};
      fs.ball_vel = {v[2], v[3]};
    } else if (item.items[0].is_list && item.items[0].head() == "p") {
      FullStatePlayer p;
      if (!parse_player(item, p, error)) return false;
      fs.players.push_back(p);
    }
  }
  return true;
}

}  // namespace

std::optional<Message> parse(std::string_view text, std::string* error) {
  auto s = parse_sexp(text, error);
  if (!s) return std::nullopt;
  if (!s->is_list || s->head().empty()) {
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
  if (head == "init") {
    Init init;
    const Sexp* side = s->at(1);
    const Sexp* unum = s->at(2);
    if (side == nullptr || unum == nullptr || !unum->number() || (side->atom != "l" && side->atom != "r")) {
      if (error) *error = "init reply is not (init l|r UNUM PLAYMODE)";
      return std::nullopt;
    }
    init.side = side->atom[0];
    init.unum = static_cast<int>(*unum->number());
    if (s->at(3)) init.playmode = s->items[3].atom;
    return init;
  }
  if (head == "server_param") return ServerParam{*s};
  if (head == "hear" && s->items.size() >= 4 && s->items[2].atom == "referee") {
    HearReferee h;
    h.time = static_cast<int>(s->items[1].number().value_or(0));
    h.message = s->items[3].atom;
    return h;
  }
  if (head == "error") return Error{s->at(1) ? s->items[1].atom : std::string()};
  return Other{head};
}

}  // namespace icp::agent::msg
