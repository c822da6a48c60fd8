#include "observation_parser.hpp"

#include <cstddef>
#include <string_view>
#include <vector>

#include "icp/protocol/number_format.hpp"

namespace icp::protocol::detail {
namespace {

std::nullopt_t fail(std::string* error, const std::string& what) {
  if (error) *error = what;
  return std::nullopt;
}

/// The leading numbers of `form` from element `from` on.
std::vector<double> numbers_from(const SExp& form, std::size_t from) {
  std::vector<double> v;
  for (std::size_t i = from; i < form.items.size(); ++i) {
    const auto x = form.items[i].number();
    if (!x) break;
    v.push_back(*x);
  }
  return v;
}

/// `(NAME ["TEAM" [UNUM [goalie]]])`: the atoms before the team are the name.
bool parse_seen_id(const SExp& id, SeenObject& o) {
  if (!id.is_list() || id.items.empty()) return false;
  for (const SExp& part : id.items) {
    if (part.is_string() && !o.team) {
      o.team = part.text;
    } else if (part.is_atom() && o.team && !o.unum && part.number()) {
      o.unum = saturating_int(*part.number());
    } else if (part.is_atom() && o.unum && part.text == "goalie") {
      o.goalie = true;
    } else if (part.is_atom() && !o.team) {
      o.name += (o.name.empty() ? "" : " ") + part.text;
    } else {
      return false;
    }
  }
  return !o.name.empty();
}

}  // namespace

std::optional<ServerMessage> parse_see(const SExp& s, std::string* error) {
  const SExp* t = s.at(1);
  if (!t || !t->number()) return fail(error, "see without a time");
  SeeMessage m;
  m.time = saturating_int(*t->number());
  for (std::size_t i = 2; i < s.items.size(); ++i) {
    const SExp& item = s.items[i];
    SeenObject o;
    if (!item.is_list() || item.items.empty() || !parse_seen_id(item.items[0], o)) {
      return fail(error, "see object is not ((NAME ...) DIST DIR ...)");
    }
    // rcssserver may add a pointing direction and t|k after these: not kept.
    const std::vector<double> v = numbers_from(item, 1);
    if (v.size() < 2) return fail(error, "see object needs a distance and a direction");
    o.dist = v[0];
    o.dir = saturating_int(v[1]);
    if (v.size() >= 4) {
      o.dist_chg = v[2];
      o.dir_chg = v[3];
    }
    if (v.size() >= 6) {
      o.body_dir = saturating_int(v[4]);
      o.head_dir = saturating_int(v[5]);
    }
    m.objects.push_back(std::move(o));
  }
  return m;
}

// (ok look T OBJ...) has its objects from index 3, (see_global T OBJ...) from 2.
std::optional<ServerMessage> parse_look(const SExp& s, std::string* error) {
  const bool see_global = s.is_form("see_global");
  const std::size_t first = see_global ? 2 : 3;
  const SExp* t = s.at(first - 1);
  if (!t || !t->number()) return fail(error, "look without a time");
  LookReply m;
  m.see_global = see_global;
  m.time = saturating_int(*t->number());
  for (std::size_t i = first; i < s.items.size(); ++i) {
    const SExp& item = s.items[i];
    if (!item.is_list() || item.items.empty() || !item.items[0].is_list()) {
      return fail(error, "look object is not ((NAME ...) X Y ...)");
    }
    const SExp& id = item.items[0];
    const std::vector<double> v = numbers_from(item, 1);
    if (id.is_form("g") && id.at(1) && (id.items[1].text == "l" || id.items[1].text == "r")) {
      if (v.size() < 2) return fail(error, "look goal needs x y");
      (id.items[1].text == "l" ? m.goal_l : m.goal_r) = {v[0], v[1]};
    } else if (id.is_form("b")) {
      if (v.size() < 4) return fail(error, "look ball needs x y vx vy");
      m.ball_pos = {v[0], v[1]};
      m.ball_vel = {v[2], v[3]};
    } else if (id.is_form("p")) {
      const SExp* team = id.at(1);
      const SExp* unum = id.at(2);
      if (!team || !team->is_string() || !unum || !unum->number()) {
        return fail(error, "look player id is not (p \"TEAM\" UNUM [goalie])");
      }
      if (v.size() < 6) return fail(error, "look player needs x y vx vy body neck");
      LookPlayer p;
      p.team = team->text;
      p.unum = saturating_int(*unum->number());
      p.goalie = id.at(3) && id.items[3].text == "goalie";
      p.pos = {v[0], v[1]};
      p.vel = {v[2], v[3]};
      p.body = v[4];
      p.neck = v[5];
      m.players.push_back(std::move(p));
    } else {
      return fail(error, "look object is not a goal, the ball or a player");
    }
  }
  return m;
}

std::optional<ServerMessage> parse_ok(const SExp& s, std::string* error) {
  const SExp* what = s.at(1);
  const std::string_view w = what && what->is_atom() ? std::string_view(what->text) : "";
  if (w == "look") return parse_look(s, error);
  if (s.items.size() == 2) {
    if (w == "move") return OkReply{OkReply::Command::Move};
    if (w == "change_mode") return OkReply{OkReply::Command::ChangeMode};
    if (w == "start") return OkReply{OkReply::Command::Start};
    if (w == "recover") return OkReply{OkReply::Command::Recover};
  }
  if ((w == "ear" || w == "eye") && s.items.size() == 3) {
    const std::string& on = s.items[2].text;
    if (on == "on" || on == "off") {
      return OkSwitchReply{w == "ear" ? OkSwitchReply::Sense::Ear : OkSwitchReply::Sense::Eye,
                           on == "on"};
    }
  }
  // Other trainer replies (ok check_ball ..., ok say, ...) are not typed yet.
  return OtherMessage{"ok"};
}

}  // namespace icp::protocol::detail
