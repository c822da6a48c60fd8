// Server parameters: rcssserver's names and defaults, announced and taken back.
#include <gtest/gtest.h>

#include <string>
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
      EXPECT_TRUE(parse_number(items[i].items[1].text, v)) << to_string(items[i]);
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

}  // namespace
}  // namespace icp::protocol
