// libicp_blackboard: the SWI-Prolog foreign library over the blackboard
// (plain C API of SWI-Prolog 9.0.4). Loaded by blackboard.pl with
// use_foreign_library/2, entry install_icp_blackboard(); the predicates are
// registered in module `blackboard`, which exports them.
#include <SWI-Prolog.h>
#include <SWI-Stream.h>
#include <pthread.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "icp/agent/blackboard/controller_blackboard.hpp"
#include "icp/agent/blackboard/error.hpp"
#include "open_handles.hpp"

namespace {

using icp::agent::bb::BlackboardError;
using icp::agent::bb::Command;
using icp::agent::bb::ControllerBlackboard;
using icp::agent::bb::ErrorKind;
using icp::agent::bb::Event;
using icp::agent::bb::Param;
using icp::agent::bb::PeerState;
using icp::agent::bb::PeerStatus;
using icp::agent::bb::WorldSnapshot;

constexpr std::int64_t kSliceNs = 20'000'000;  // wait slice between PL_handle_signals()

/// What a blob points to: an open blackboard plus the abilities this
/// controller sent that have not ended yet (id -> recorded tag).
struct Handle {
  std::string name;
  std::unique_ptr<ControllerBlackboard> bb;
  std::map<std::uint64_t, record_t> running;
  std::uint64_t next_id = 1;
  std::uint32_t body_generation = 0;
  std::uint32_t overflows_seen = 0;
  bool lost = false;
  pthread_t owner = pthread_self();  ///< holds the controller's robust mutex

  void forget_running() {
    for (auto& [id, rec] : running) PL_erase(rec);
    running.clear();
  }
  void close() {
    forget_running();
    if (!bb) return;
    if (pthread_equal(owner, pthread_self()) == 0) {
      // Only the owner thread can unlock its robust mutex, which stays on
      // that thread's robust list until then: unmapping the segment now
      // would leave the list pointing into unmapped memory (glibc walks it
      // on the thread's next robust lock). So the mapping is kept for the
      // life of the process, deliberately; the mutex is released
      // (owner-dead) when the owner thread ends.
      static_cast<void>(bb.release());
      return;
    }
    bb.reset();
  }
};

icp::agent::prolog::OpenHandles<Handle> open_handles;

// The blob's data is the Handle itself (PL_BLOB_NOCOPY), owned by the blob
// from bb_open/2 until the atom is garbage collected (in SWI-Prolog's gc
// thread) or released at halt.
int release_blob(atom_t a) {
  size_t len = 0;
  auto* raw = static_cast<Handle*>(PL_blob_data(a, &len, nullptr));
  // After halt has begun, the handle was closed by the halt hook, and
  // Prolog's records may be gone: nothing of it is touched any more.
  if (raw == nullptr || !open_handles.take_for_release(raw)) return TRUE;
  const std::unique_ptr<Handle> h(raw);
  h->close();
  return TRUE;
}

// Halt, in the thread that halts and before Prolog's teardown: every open
// blackboard is detached (or, opened by another thread, left mapped), so
// that nothing is closed later, in another order, by atom GC.
int halt_hook(int /*status*/, void* /*closure*/) {
  for (Handle* h : open_handles.take_all_for_halt()) h->close();
  return 0;
}

int write_blob(IOSTREAM* s, atom_t a, int /*flags*/) {
  size_t len = 0;
  const auto* h = static_cast<const Handle*>(PL_blob_data(a, &len, nullptr));
  Sfprintf(s, "<icp_blackboard>(%p,%s%s)", static_cast<const void*>(h),
           h != nullptr ? h->name.c_str() : "?", h != nullptr && h->bb ? "" : ",closed");
  return TRUE;
}

PL_blob_t make_blob_type() {
  PL_blob_t t{};
  t.magic = PL_BLOB_MAGIC;
  t.flags = PL_BLOB_NOCOPY;  // one atom per bb_open, never shared
  t.name = "icp_blackboard";
  t.release = release_blob;
  t.write = write_blob;
  return t;
}

PL_blob_t blackboard_blob = make_blob_type();

// ---------------------------------------------------------------- errors

int raise(term_t formal, const char* pred, const std::string& message) {
  term_t ex = PL_new_term_ref();
  term_t ctx = PL_new_term_ref();
  term_t pi = PL_new_term_ref();
  const char* slash = std::strchr(pred, '/');
  const std::string pname(pred, static_cast<std::size_t>(slash - pred));
  if (!PL_unify_term(pi, PL_FUNCTOR_CHARS, "/", 2, PL_CHARS, pname.c_str(), PL_INT,
                     std::atoi(slash + 1)) ||
      !PL_unify_term(ctx, PL_FUNCTOR_CHARS, "context", 2, PL_TERM, pi, PL_UTF8_CHARS,
                     message.c_str()) ||
      !PL_unify_term(ex, PL_FUNCTOR_CHARS, "error", 2, PL_TERM, formal, PL_TERM, ctx))
    return FALSE;
  return PL_raise_exception(ex);
}

int raise_blackboard_error(const BlackboardError& e, const std::string& name, const char* pred) {
  term_t formal = PL_new_term_ref();
  int ok = FALSE;
  switch (e.kind()) {
    case ErrorKind::kNotFound:
      ok = PL_unify_term(formal, PL_FUNCTOR_CHARS, "existence_error", 2, PL_CHARS, "blackboard",
                         PL_UTF8_CHARS, name.c_str());
      break;
    case ErrorKind::kBusy:
      ok = PL_unify_term(formal, PL_FUNCTOR_CHARS, "permission_error", 3, PL_CHARS, "open",
                         PL_CHARS, "blackboard", PL_UTF8_CHARS, name.c_str());
      break;
    default: {
      const char* kind = e.kind() == ErrorKind::kVersionMismatch  ? "version_mismatch"
                         : e.kind() == ErrorKind::kNotABlackboard ? "not_a_blackboard"
                         : e.kind() == ErrorKind::kNotReady       ? "not_ready"
                         : e.kind() == ErrorKind::kUntrusted      ? "untrusted"
                         : e.kind() == ErrorKind::kCorrupt        ? "corrupt"
                                                                  : "system";
      ok = PL_unify_term(formal, PL_FUNCTOR_CHARS, "blackboard_error", 2, PL_CHARS, kind,
                         PL_UTF8_CHARS, name.c_str());
    }
  }
  if (!ok) return FALSE;
  return raise(formal, pred, e.what());
}

int get_handle(term_t t, Handle*& h, const char* pred, bool must_be_open = true) {
  void* data = nullptr;
  size_t len = 0;
  PL_blob_t* type = nullptr;
  if (!PL_get_blob(t, &data, &len, &type) || type != &blackboard_blob)
    return PL_type_error("icp_blackboard", t);
  h = static_cast<Handle*>(data);
  if (must_be_open && (h == nullptr || !h->bb)) {
    term_t formal = PL_new_term_ref();
    if (!PL_unify_term(formal, PL_FUNCTOR_CHARS, "existence_error", 2, PL_CHARS, "blackboard",
                       PL_TERM, t))
      return FALSE;
    return raise(formal, pred, "the blackboard is closed");
  }
  return TRUE;
}

// ---------------------------------------------------------------- terms

int put_point(term_t t, double x, double y) {
  term_t a = PL_new_term_ref();
  term_t b = PL_new_term_ref();
  term_t nil = PL_new_term_ref();
  return PL_put_float(a, x) && PL_put_float(b, y) && PL_put_nil(nil) && PL_cons_list(nil, b, nil) &&
         PL_cons_list(t, a, nil);
}

int put_bool(term_t t, bool v) { return PL_put_atom_chars(t, v ? "true" : "false"); }

/// Teammates by uniform number, opponents as opp(N).
int put_player_id(term_t t, std::int32_t own_team, std::int32_t unum) {
  if (own_team) return PL_put_integer(t, unum);
  term_t n = PL_new_term_ref();
  return PL_put_integer(n, unum) && PL_cons_functor(t, PL_new_functor(PL_new_atom("opp"), 1), n);
}

int put_signed_player(term_t t, std::int32_t player) {
  if (player == 0) return PL_put_atom_chars(t, "none");
  return put_player_id(t, player > 0 ? 1 : 0, player > 0 ? player : -player);
}

/// Builds a dict from parallel key/value arrays.
struct DictBuilder {
  std::vector<atom_t> keys;
  term_t values = 0;
  std::size_t n = 0;
  explicit DictBuilder(std::size_t capacity)
      : values(PL_new_term_refs(static_cast<int>(capacity))) {
    keys.reserve(capacity);
  }
  term_t add(const char* key) {
    keys.push_back(PL_new_atom(key));
    return values + static_cast<term_t>(n++);
  }
  int put(term_t dict) {
    const int ok = PL_put_dict(dict, 0, n, keys.data(), values);
    for (atom_t a : keys) PL_unregister_atom(a);
    return ok;
  }
};

int put_player(term_t t, const icp::agent::bb::PlayerSlot& p, bool self) {
  DictBuilder d(12);
  return put_player_id(d.add("id"), p.own_team, p.unum) && PL_put_integer(d.add("unum"), p.unum) &&
         PL_put_atom_chars(d.add("team"), p.own_team ? "own" : "opp") &&
         put_point(d.add("pos"), p.x, p.y) && put_point(d.add("vel"), p.vx, p.vy) &&
         PL_put_float(d.add("body"), p.body) && PL_put_float(d.add("neck"), p.neck) &&
         put_bool(d.add("goalie"), p.goalie) && put_bool(d.add("kickable"), p.kickable) &&
         put_bool(d.add("ball_owner"), p.ball_owner) && PL_put_float(d.add("stamina"), p.stamina) &&
         put_bool(d.add("self"), self) && d.put(t);
}

int put_world(term_t t, const WorldSnapshot& w, const PeerStatus& body) {
  term_t players = PL_new_term_ref();
  PL_put_nil(players);
  const int n = std::min<int>(w.num_players, static_cast<int>(icp::agent::bb::kMaxPlayers));
  for (int i = n - 1; i >= 0; --i) {
    term_t p = PL_new_term_ref();
    if (!put_player(p, w.players[i], i == w.self_index) || !PL_cons_list(players, p, players))
      return FALSE;
  }
  DictBuilder ball(3);
  term_t ball_dict = PL_new_term_ref();
  if (!put_point(ball.add("pos"), w.ball_x, w.ball_y) ||
      !put_point(ball.add("vel"), w.ball_vx, w.ball_vy) ||
      !put_bool(ball.add("valid"), w.ball_valid) || !ball.put(ball_dict))
    return FALSE;
  DictBuilder params(std::size(icp::agent::bb::kModelParamFields));
  term_t params_dict = PL_new_term_ref();
  for (const auto& f : icp::agent::bb::kModelParamFields)
    if (!PL_put_float(params.add(f.name), w.params.*f.model)) return FALSE;
  if (!params.put(params_dict)) return FALSE;
  term_t score = PL_new_term_ref();
  term_t own = PL_new_term_ref();
  term_t opp = PL_new_term_ref();
  term_t nil = PL_new_term_ref();
  if (!PL_put_integer(own, w.score_own) || !PL_put_integer(opp, w.score_opp) || !PL_put_nil(nil) ||
      !PL_cons_list(nil, opp, nil) || !PL_cons_list(score, own, nil))
    return FALSE;
  term_t self = PL_new_term_ref();
  if (w.self_index >= 0 && w.self_index < n) {
    if (!put_player_id(self, 1, w.players[w.self_index].unum)) return FALSE;
  } else if (!PL_put_atom_chars(self, "none")) {
    return FALSE;
  }
  char pm[icp::agent::bb::kNameLen + 1] = {};
  std::memcpy(pm, w.playmode, icp::agent::bb::kNameLen);
  DictBuilder d(13);
  return PL_put_int64(d.add("cycle"), w.cycle) && PL_put_term(d.add("params"), params_dict) &&
         PL_put_atom_chars(d.add("side"), w.side > 0   ? "l"
                                          : w.side < 0 ? "r"
                                                       : "unknown") &&
         PL_put_integer(d.add("unum"), w.unum) &&
         PL_put_atom_chars(d.add("playmode"), pm[0] != 0 ? pm : "unknown") &&
         PL_put_term(d.add("score"), score) && PL_put_term(d.add("ball"), ball_dict) &&
         PL_put_term(d.add("players"), players) && PL_put_term(d.add("self"), self) &&
         put_signed_player(d.add("last_kicker"), w.last_kicker) &&
         PL_put_atom_chars(d.add("body"), to_string(body.state)) &&
         PL_put_integer(d.add("generation"), body.generation) && d.put(t);
}

// ---------------------------------------------------------------- parameters

int get_param(term_t t, Param& p) {
  if (PL_is_integer(t)) {
    int64_t v = 0;
    if (!PL_get_int64_ex(t, &v)) return FALSE;
    p.kind = Param::kInt;
    p.x = static_cast<double>(v);
    return TRUE;
  }
  if (PL_is_float(t)) {
    p.kind = Param::kFloat;
    return PL_get_float(t, &p.x);
  }
  if (PL_is_atom(t)) {
    char* s = nullptr;
    if (!PL_get_atom_chars(t, &s)) return FALSE;
    if (std::strlen(s) >= icp::agent::bb::kAtomLen) return PL_domain_error("short_atom", t);
    p.kind = Param::kAtom;
    std::strncpy(p.atom, s, sizeof p.atom - 1);
    return TRUE;
  }
  if (PL_is_pair(t)) {
    term_t tail = PL_copy_term_ref(t);
    term_t x = PL_new_term_ref();
    term_t y = PL_new_term_ref();
    if (PL_get_list(tail, x, tail) && PL_get_list(tail, y, tail) && PL_get_nil(tail) &&
        PL_is_number(x) && PL_is_number(y)) {
      p.kind = Param::kPoint;
      return PL_get_float_ex(x, &p.x) && PL_get_float_ex(y, &p.y);
    }
  }
  return PL_type_error("ability_parameter", t);  // number, atom or [X,Y]
}

// ---------------------------------------------------------------- predicates

foreign_t pl_bb_open(term_t name_t, term_t bb_t) {
  char* name = nullptr;
  if (!PL_get_chars(name_t, &name, CVT_ATOM | CVT_STRING | CVT_EXCEPTION | REP_UTF8)) return FALSE;
  auto h = std::make_unique<Handle>();
  h->name = name;
  try {
    h->bb = std::make_unique<ControllerBlackboard>(h->name);
  } catch (const BlackboardError& e) {
    return raise_blackboard_error(e, h->name, "bb_open/2");
  }
  const PeerStatus body = h->bb->body();
  h->body_generation = body.generation;
  h->overflows_seen = h->bb->event_overflows();
  // The blob owns the handle from here; release_blob() deletes it.
  Handle* raw = h.release();
  open_handles.add(raw);
  return PL_unify_blob(bb_t, raw, sizeof *raw, &blackboard_blob);
}

foreign_t pl_bb_close(term_t bb_t) {
  Handle* h = nullptr;
  if (!get_handle(bb_t, h, "bb_close/1", false)) return FALSE;
  // Closed by its owner; the Handle itself lives until its blob goes.
  if (h != nullptr && !open_handles.halting()) h->close();
  return TRUE;
}

foreign_t pl_bb_world(term_t bb_t, term_t dict_t) {
  Handle* h = nullptr;
  if (!get_handle(bb_t, h, "bb_world/2")) return FALSE;
  const WorldSnapshot w = h->bb->world();
  term_t d = PL_new_term_ref();
  return put_world(d, w, h->bb->body()) && PL_unify(dict_t, d);
}

foreign_t send_command(term_t bb_t, term_t ability_t, term_t params_t, term_t tag_t, term_t id_t,
                       const char* pred) {
  Handle* h = nullptr;
  if (!get_handle(bb_t, h, pred)) return FALSE;
  char* ability = nullptr;
  if (!PL_get_chars(ability_t, &ability, CVT_ATOM | CVT_EXCEPTION)) return FALSE;
  if (std::strlen(ability) >= icp::agent::bb::kNameLen)
    return PL_domain_error("ability_name", ability_t);
  Command c;
  std::strncpy(c.ability, ability, sizeof c.ability - 1);
  term_t list = PL_copy_term_ref(params_t);
  term_t head = PL_new_term_ref();
  while (PL_get_list(list, head, list)) {
    if (c.num_params == icp::agent::bb::kMaxParams)
      return PL_domain_error("at_most_6_parameters", params_t);
    if (!get_param(head, c.params[c.num_params])) return FALSE;
    ++c.num_params;
  }
  if (!PL_get_nil(list)) return PL_type_error("list", params_t);
  const PeerStatus body = h->bb->body();
  if (body.state != PeerState::kAttached) {
    term_t formal = PL_new_term_ref();
    if (!PL_unify_term(formal, PL_FUNCTOR_CHARS, "blackboard_error", 2, PL_CHARS, "body_lost",
                       PL_UTF8_CHARS, h->name.c_str()))
      return FALSE;
    return raise(formal, pred, std::string("the basic agent is ") + to_string(body.state));
  }
  c.id = h->next_id;
  if (!h->bb->send(c)) return PL_resource_error("blackboard_command_queue");
  ++h->next_id;
  h->running[c.id] = PL_record(tag_t);
  return PL_unify_uint64(id_t, c.id);
}

foreign_t pl_bb_send4(term_t bb_t, term_t ability_t, term_t params_t, term_t id_t) {
  // The default tag is Ability(Params...).
  term_t tag = PL_new_term_ref();
  term_t args = PL_copy_term_ref(params_t);
  term_t head = PL_new_term_ref();
  std::vector<term_t> items;
  while (PL_get_list(args, head, args)) items.push_back(PL_copy_term_ref(head));
  atom_t name = 0;
  if (!PL_get_atom_ex(ability_t, &name)) return FALSE;
  term_t argv = PL_new_term_refs(static_cast<int>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i)
    if (!PL_put_term(argv + static_cast<term_t>(i), items[i])) return FALSE;
  if (!PL_cons_functor_v(tag, PL_new_functor(name, items.size()), argv)) return FALSE;
  return send_command(bb_t, ability_t, params_t, tag, id_t, "bb_send/4");
}

foreign_t pl_bb_send5(term_t bb_t, term_t ability_t, term_t params_t, term_t tag_t, term_t id_t) {
  return send_command(bb_t, ability_t, params_t, tag_t, id_t, "bb_send/5");
}

/// Appends `t` to the open list `tail`.
int append(term_t tail, term_t t) {
  term_t head = PL_new_term_ref();
  return PL_unify_list(tail, head, tail) && PL_unify(head, t);
}

int put_tag(term_t t, Handle& h, std::uint64_t id, bool erase) {
  auto it = h.running.find(id);
  if (it == h.running.end()) return PL_put_atom_chars(t, "unknown");
  const int ok = PL_recorded(it->second, t);
  if (erase) {
    PL_erase(it->second);
    h.running.erase(it);
  }
  return ok;
}

int fail_all_running(Handle& h, term_t tail, const char* reason, int& count) {
  for (auto& [id, rec] : h.running) {
    term_t tag = PL_new_term_ref();
    term_t ev = PL_new_term_ref();
    if (!PL_recorded(rec, tag) ||
        !PL_unify_term(ev, PL_FUNCTOR_CHARS, "failed", 3, PL_INT64, static_cast<int64_t>(id),
                       PL_TERM, tag, PL_CHARS, reason) ||
        !append(tail, ev))
      return FALSE;
    ++count;
  }
  h.forget_running();
  return TRUE;
}

int convert_event(const Event& e, Handle& h, term_t ev) {
  char text[icp::agent::bb::kNameLen + 1] = {};
  std::memcpy(text, e.text, icp::agent::bb::kNameLen);
  char reason[icp::agent::bb::kReasonLen + 1] = {};
  std::memcpy(reason, e.reason, icp::agent::bb::kReasonLen);
  term_t a = PL_new_term_ref();
  switch (e.kind) {
    case Event::kStarted:
      return put_tag(a, h, e.id, false) &&
             PL_unify_term(ev, PL_FUNCTOR_CHARS, "started", 2, PL_INT64, static_cast<int64_t>(e.id),
                           PL_TERM, a);
    case Event::kDone:
      return put_tag(a, h, e.id, true) && PL_unify_term(ev, PL_FUNCTOR_CHARS, "done", 2, PL_INT64,
                                                        static_cast<int64_t>(e.id), PL_TERM, a);
    case Event::kFailed:
      return put_tag(a, h, e.id, true) &&
             PL_unify_term(ev, PL_FUNCTOR_CHARS, "failed", 3, PL_INT64, static_cast<int64_t>(e.id),
                           PL_TERM, a, PL_UTF8_CHARS, reason[0] ? reason : "unknown");
    case Event::kPlaymode:
      return PL_unify_term(ev, PL_FUNCTOR_CHARS, "playmode", 1, PL_UTF8_CHARS, text);
    case Event::kPassReceived:
      return put_signed_player(a, e.player) &&
             PL_unify_term(ev, PL_FUNCTOR_CHARS, "pass_received", 1, PL_TERM, a);
    case Event::kBallKicked:
      return put_signed_player(a, e.player) &&
             PL_unify_term(ev, PL_FUNCTOR_CHARS, "ball_kicked", 1, PL_TERM, a);
    case Event::kCycle:
      return PL_unify_term(ev, PL_FUNCTOR_CHARS, "cycle", 1, PL_INT64,
                           static_cast<int64_t>(e.cycle));
    default:
      return PL_unify_term(ev, PL_FUNCTOR_CHARS, "unknown_event", 1, PL_INT,
                           static_cast<int>(e.kind));
  }
}

/// Appends everything pending (restart, events, overflow, loss) to `tail`.
int collect(Handle& h, term_t tail, int& count) {
  const PeerStatus body = h.bb->body();
  if (body.state == PeerState::kAttached && body.generation != h.body_generation) {
    if (!fail_all_running(h, tail, "body_restarted", count)) return FALSE;
    term_t ev = PL_new_term_ref();
    if (!PL_unify_term(ev, PL_FUNCTOR_CHARS, "restarted", 1, PL_INT,
                       static_cast<int>(body.generation)) ||
        !append(tail, ev))
      return FALSE;
    ++count;
    h.body_generation = body.generation;
    h.lost = false;
  }
  while (auto e = h.bb->pop_event()) {
    term_t ev = PL_new_term_ref();
    if (!convert_event(*e, h, ev) || !append(tail, ev)) return FALSE;
    ++count;
  }
  const std::uint32_t overflows = h.bb->event_overflows();
  if (overflows != h.overflows_seen) {
    term_t ev = PL_new_term_ref();
    if (!PL_unify_term(ev, PL_FUNCTOR_CHARS, "overflow", 2, PL_CHARS, "events", PL_INT,
                       static_cast<int>(overflows - h.overflows_seen)) ||
        !append(tail, ev))
      return FALSE;
    ++count;
    h.overflows_seen = overflows;
  }
  if (body.state != PeerState::kAttached) {
    if (!fail_all_running(h, tail, "body_lost", count)) return FALSE;
    term_t ev = PL_new_term_ref();
    if (!PL_unify_term(ev, PL_FUNCTOR_CHARS, "lost", 1, PL_CHARS,
                       body.state == PeerState::kDied ? "body_died" : "body_exited") ||
        !append(tail, ev))
      return FALSE;
    ++count;
    h.lost = true;
  }
  return TRUE;
}

foreign_t pl_bb_wait_event(term_t bb_t, term_t timeout_t, term_t events_t) {
  Handle* h = nullptr;
  if (!get_handle(bb_t, h, "bb_wait_event/3")) return FALSE;
  double timeout = 0;
  if (!PL_get_float_ex(timeout_t, &timeout)) return FALSE;
  if (!(timeout >= 0)) timeout = 0;
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + std::chrono::nanoseconds(
                                           static_cast<std::int64_t>(std::min(timeout, 1e9) * 1e9));
  term_t list = PL_copy_term_ref(events_t);
  for (;;) {
    int count = 0;
    if (!collect(*h, list, count)) return FALSE;
    if (count > 0) return PL_unify_nil(list);
    const auto left =
        std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - clock::now()).count();
    if (left <= 0) return PL_unify_nil(list);
    if (PL_handle_signals() < 0) return FALSE;
    h->bb->wait_event(std::min<std::int64_t>(left, kSliceNs));
  }
}

foreign_t pl_bb_ready(term_t bb_t) {
  Handle* h = nullptr;
  if (!get_handle(bb_t, h, "bb_ready/1")) return FALSE;
  h->bb->report_ready();
  return TRUE;
}

foreign_t pl_bb_alive(term_t bb_t) {
  Handle* h = nullptr;
  if (!get_handle(bb_t, h, "bb_alive/1")) return FALSE;
  return h->bb->body().state == PeerState::kAttached ? TRUE : FALSE;
}

const char* type_name(icp::agent::bb::ParamType t) {
  switch (t) {
    case icp::agent::bb::ParamType::kNumber:
      return "number";
    case icp::agent::bb::ParamType::kPoint:
      return "point";
    case icp::agent::bb::ParamType::kAtom:
      return "atom";
    default:
      return "none";
  }
}

// bb_abilities(+BB, -List): the body's table as ability(Name, Types, Ends).
foreign_t pl_bb_abilities(term_t bb_t, term_t list_t) {
  Handle* h = nullptr;
  if (!get_handle(bb_t, h, "bb_abilities/2")) return FALSE;
  const auto rows = h->bb->abilities();
  term_t list = PL_new_term_ref();
  PL_put_nil(list);
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) {
    term_t types = PL_new_term_ref();
    PL_put_nil(types);
    const std::uint32_t n = std::min(it->num_params, icp::agent::bb::kMaxParams);
    for (std::uint32_t i = n; i-- > 0;) {
      term_t ty = PL_new_term_ref();
      if (!PL_put_atom_chars(ty, type_name(it->types[i])) || !PL_cons_list(types, ty, types))
        return FALSE;
    }
    term_t row = PL_new_term_ref();
    const std::string name(it->name, strnlen(it->name, sizeof it->name));
    const std::string ends(it->ends, strnlen(it->ends, sizeof it->ends));
    if (!PL_unify_term(row, PL_FUNCTOR_CHARS, "ability", 3, PL_UTF8_CHARS, name.c_str(), PL_TERM,
                       types, PL_UTF8_CHARS, ends.c_str()) ||
        !PL_cons_list(list, row, list))
      return FALSE;
  }
  return PL_unify(list_t, list);
}

foreign_t pl_bb_status(term_t bb_t, term_t dict_t) {
  Handle* h = nullptr;
  if (!get_handle(bb_t, h, "bb_status/2")) return FALSE;
  const PeerStatus body = h->bb->body();
  DictBuilder d(7);
  term_t t = PL_new_term_ref();
  return PL_put_atom_chars(d.add("body"), to_string(body.state)) &&
         PL_put_integer(d.add("generation"), body.generation) &&
         PL_put_integer(d.add("pid"), body.pid) &&
         PL_put_integer(d.add("controller_generation"), h->bb->generation()) &&
         PL_put_integer(d.add("running"), static_cast<long>(h->running.size())) &&
         PL_put_integer(d.add("event_overflows"), h->bb->event_overflows()) &&
         PL_put_chars(d.add("name"), PL_ATOM | REP_UTF8, h->name.size(), h->name.c_str()) &&
         d.put(t) && PL_unify(dict_t, t);
}

}  // namespace

extern "C" install_t install_icp_blackboard() {
  PL_on_halt(halt_hook, nullptr);
  const char* m = "blackboard";
  PL_register_foreign_in_module(m, "bb_open", 2, reinterpret_cast<pl_function_t>(pl_bb_open), 0);
  PL_register_foreign_in_module(m, "bb_close", 1, reinterpret_cast<pl_function_t>(pl_bb_close), 0);
  PL_register_foreign_in_module(m, "bb_world", 2, reinterpret_cast<pl_function_t>(pl_bb_world), 0);
  PL_register_foreign_in_module(m, "bb_send", 4, reinterpret_cast<pl_function_t>(pl_bb_send4), 0);
  PL_register_foreign_in_module(m, "bb_send", 5, reinterpret_cast<pl_function_t>(pl_bb_send5), 0);
  PL_register_foreign_in_module(m, "bb_wait_event", 3,
                                reinterpret_cast<pl_function_t>(pl_bb_wait_event), 0);
  PL_register_foreign_in_module(m, "bb_ready", 1, reinterpret_cast<pl_function_t>(pl_bb_ready), 0);
  PL_register_foreign_in_module(m, "bb_alive", 1, reinterpret_cast<pl_function_t>(pl_bb_alive), 0);
  PL_register_foreign_in_module(m, "bb_status", 2, reinterpret_cast<pl_function_t>(pl_bb_status),
                                0);
  PL_register_foreign_in_module(m, "bb_abilities", 2,
                                reinterpret_cast<pl_function_t>(pl_bb_abilities), 0);
}
