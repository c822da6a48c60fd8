// Server parameters: rcssserver's names and defaults, announced and taken back.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "icp/protocol/number_format.hpp"
#include "icp/protocol/param_messages.hpp"
#include "icp/protocol/param_table.hpp"
#include "icp/protocol/sexp.hpp"

namespace icp::protocol {
namespace {

std::vector<SExp> read_one(const std::string& text) {
  const auto r = read_sexps(text);
  EXPECT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.forms.size(), 1u) << text;
  return r.forms.empty() ? std::vector<SExp>{} : r.forms[0].items;
}

TEST(ParamMessages, AreWellFormedAndCarryTheValuesInForce) {
  ServerParams sp;
  sp.ball_decay = 0.9;
  for (const std::string& text : {format_server_param(sp, true),
                                  format_player_param(PlayerParams{}), format_player_type(sp)}) {
    const auto items = read_one(text);
    ASSERT_FALSE(items.empty());
    for (std::size_t i = 1; i < items.size(); ++i) {
      ASSERT_TRUE(items[i].is_list()) << text;
      ASSERT_EQ(items[i].items.size(), 2u) << to_string(items[i]);
      double v = 0.0;
      EXPECT_TRUE(items[i].items[1].is_string() || parse_number(items[i].items[1].text, v))
          << to_string(items[i]);
    }
  }
  const std::string spm = format_server_param(sp, true);
  EXPECT_NE(spm.find("(ball_decay 0.9)"), std::string::npos);
  EXPECT_NE(spm.find("(kickable_margin 0.7)"), std::string::npos);
  EXPECT_NE(spm.find("(synch_mode 1)"), std::string::npos);
  EXPECT_NE(spm.find("(half_time 300)"), std::string::npos);
  ServerParams changed;
  ASSERT_TRUE(set_server_param(changed, "half_time_cycles", 100));
  EXPECT_EQ(changed.half_time_cycles, 100);
  EXPECT_FALSE(set_server_param(changed, "no_such_param", 1));
}

TEST(ServerParams, AnIntParameterBeyondIntsRangeIsClampedNotCastUndefined) {
  // Found by tests/sim/test_fuzz_scenario.sh: "half_time_cycles": 1e300 in a
  // scenario's params was a double-to-int cast out of range (UBSan).
  ServerParams p;
  ASSERT_TRUE(set_server_param(p, "half_time_cycles", 1e300));
  EXPECT_EQ(p.half_time_cycles, std::numeric_limits<int>::max());
  ASSERT_TRUE(set_server_param(p, "half_time_cycles", -1e300));
  EXPECT_EQ(p.half_time_cycles, std::numeric_limits<int>::min());
  ASSERT_TRUE(set_server_param(p, "half_time_cycles", std::nan("")));
  EXPECT_EQ(p.half_time_cycles, 0);
}

TEST(ServerParams, TheRulesParametersHaveRcssserversDefaultsAndNames) {
  // serverparam.cpp of rcssserver 19: every rule on, a foul seen half the time.
  const ServerParams sp;
  const std::string spm = format_server_param(sp, true);
  for (const char* item : {"(use_offside 1)", "(offside_active_area_size 2.5)",
                           "(offside_kick_margin 9.15)", "(back_passes 1)",
                           "(free_kick_faults 1)", "(foul_detect_probability 0.5)",
                           "(red_card_probability 0)", "(foul_exponent 10)", "(foul_cycles 5)",
                           "(catch_ban_cycle 5)", "(tackle_power_rate 0.027)"}) {
    EXPECT_NE(spm.find(item), std::string::npos) << item;
  }
  EXPECT_EQ(spm.find("(use_offside", spm.find("(use_offside") + 1), std::string::npos);
  ServerParams off;
  ASSERT_TRUE(set_server_param(off, "use_offside", 0));
  ASSERT_TRUE(set_server_param(off, "foul_detect_probability", 1));
  EXPECT_FALSE(off.use_offside);
  EXPECT_DOUBLE_EQ(off.foul_detect_probability, 1.0);
}

TEST(ServerParams, AReceiverTakesTheAnnouncedValues) {
  const auto m = read_sexp(
      "(server_param (ball_decay 0.9) (kickable_margin 0.8) (goal_width 14.02) (unknown 3) "
      "(team_l_start \"\") (noise 0))");
  ASSERT_TRUE(m);
  ServerParams p;
  EXPECT_EQ(apply_server_param(p, *m), 3);  // noise is not announced: not taken
  EXPECT_DOUBLE_EQ(p.ball_decay, 0.9);
  EXPECT_DOUBLE_EQ(p.kickable_distance(), 0.3 + 0.085 + 0.8);
  EXPECT_TRUE(p.noise);
}

TEST(ServerParams, WhatTheServerAnnouncesTheReceiverTakesBack) {
  ServerParams sent;
  sent.ball_decay = 0.9;
  sent.player_speed_max = 1.2;
  sent.catch_ban_cycle = 7;
  ServerParams got;
  const auto m = read_sexp(format_server_param(sent, true));
  ASSERT_TRUE(m);
  EXPECT_GT(apply_server_param(got, *m), 60);
  EXPECT_DOUBLE_EQ(got.ball_decay, 0.9);
  EXPECT_DOUBLE_EQ(got.player_speed_max, 1.2);
  EXPECT_EQ(got.catch_ban_cycle, 7);
}

// golden/rcssserver19/: rcssserver 19's own messages (README there).
std::string golden(const std::string& name) {
  std::ifstream in(std::string(ICP_PROTOCOL_GOLDEN_DIR "/rcssserver19/") + name);
  EXPECT_TRUE(in) << name;
  std::string line;
  std::getline(in, line);
  return line;
}

/// The (name value) pairs of a parameter message, in order.
std::vector<std::pair<std::string, std::string>> pairs(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  const auto items = read_one(text);
  for (std::size_t i = 1; i < items.size(); ++i) {
    EXPECT_EQ(items[i].items.size(), 2u) << to_string(items[i]);
    if (items[i].items.size() != 2) continue;
    const SExp& v = items[i].items[1];
    out.emplace_back(items[i].items[0].text, v.is_string() ? to_string(v) : v.text);
  }
  return out;
}

/// Compares names (all, in order) and values, except `differ` (name -> our value).
void expect_like_rcssserver(const std::string& ours, const std::string& theirs,
                            const std::map<std::string, std::string>& differ) {
  const auto a = pairs(ours);
  const auto b = pairs(theirs);
  ASSERT_EQ(a.size(), b.size()) << ours;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].first, b[i].first) << "parameter " << i;
    const auto d = differ.find(a[i].first);
    EXPECT_EQ(a[i].second, d == differ.end() ? b[i].second : d->second) << a[i].first;
  }
}

// What this server says differently from a default rcssserver, by design.
const std::map<std::string, std::string> kServerParamDifferences = {
    {"fullstate_l", "1"}, {"fullstate_r", "1"},  // every player gets the full state
    {"penalty_shoot_outs", "0"},  // not played here
    // a negative dash power still dashes backwards here (rcssserver's default
    // before v14); rcssserver 19 bounds the power to 0..100
    {"min_dash_power", "-100"},
};

TEST(ParamMessages, ServerParamHasRcssserver19sNamesOrderAndDefaults) {
  const ServerParams sp;
  expect_like_rcssserver(format_server_param(sp, false, 19), golden("server_param_v19.txt"),
                         kServerParamDifferences);
  // A v15 client gets rcssserver's 188, without those of versions 16 to 19.
  expect_like_rcssserver(format_server_param(sp, false, 15), golden("server_param_v15.txt"),
                         kServerParamDifferences);
  EXPECT_EQ(pairs(format_server_param(sp, false, 15)).size(), 188u);
  const std::string synced = format_server_param(sp, true, 19);
  EXPECT_NE(synced.find("(synch_mode 1)"), std::string::npos);
  // This server's own names are not among rcssserver's.
  EXPECT_EQ(synced.find("(effort_max "), std::string::npos);
  EXPECT_EQ(synced.find("(corner_kick_margin "), std::string::npos);
  EXPECT_NE(synced.find("(ckick_margin 1)"), std::string::npos);
}

TEST(ParamMessages, PlayerParamAndTypeHaveRcssserver19sFields) {
  expect_like_rcssserver(format_player_param(PlayerParams{}), golden("player_param_v19.txt"),
                         {{"player_types", "1"}, {"random_seed", "-1"}});
  expect_like_rcssserver(format_player_type(ServerParams{}, 19), golden("player_type_v19.txt"), {});
  expect_like_rcssserver(format_player_type(ServerParams{}, 15), golden("player_type_v15.txt"), {});
}

TEST(ServerParams, ScenarioNamesKeepWorking) {
  ServerParams p;
  ASSERT_TRUE(set_server_param(p, "corner_kick_margin", 2.0));  // the old name
  EXPECT_DOUBLE_EQ(p.corner_kick_margin, 2.0);
  ASSERT_TRUE(set_server_param(p, "ckick_margin", 3.0));  // rcssserver's
  EXPECT_DOUBLE_EQ(p.corner_kick_margin, 3.0);
  ASSERT_TRUE(set_server_param(p, "effort_max", 0.9));
  EXPECT_DOUBLE_EQ(p.effort_max, 0.9);
}

}  // namespace
}  // namespace icp::protocol
