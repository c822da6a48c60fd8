// Fouls from tackles, with yellow and red cards, as rcssserver 19 judges
// them (Referee::checkFoul, FoulRef of referee.cpp).
#include <gtest/gtest.h>

#include "match_fixture.hpp"

namespace icp::sim {
namespace {

using protocol::DashCmd;
using protocol::PlayMode;
using protocol::TackleCmd;
using test_support::Match;
using test_support::Spot;

// Left 9 at (0, 0) tackles the ball at (1, 0) away from right 6, who is
// between them, on the ball, facing along the tackle and dashing.
std::vector<Spot> duel() { return {{'l', 9, 0.0, 0.0, 0.0}, {'r', 6, 0.7, 0.5, 0.0}}; }

void tackle(Match& m, bool on) {
  m.submit('r', 6, DashCmd{50.0, 0.0});
  m.submit('l', 9, TackleCmd{0.0, on});
  m.step();
}

protocol::ServerParams params(double detect, double red = 0.0) {
  protocol::ServerParams sp = test_support::exact_params();
  sp.foul_detect_probability = detect;
  sp.red_card_probability = red;
  return sp;
}

TEST(Foul, ATackleThroughADashingOpponentIsAFoulThenItsFreeKick) {
  Match m(duel(), {1.0, 0.0}, params(0.5));  // noise off: a draw of 1/2 or more is seen
  tackle(m, false);
  ASSERT_EQ(m.modes(), std::vector<PlayMode>{PlayMode::FoulChargeL});
  // rcssserver's callFoul: the free kick where the tackler stood.
  EXPECT_NEAR(m.ball().norm(), 0.0, 1e-9);
  EXPECT_EQ(m.player('l', 9).card, Card::None);
  m.step(30);
  EXPECT_EQ(m.modes(), (std::vector<PlayMode>{PlayMode::FoulChargeL, PlayMode::FreeKickR}));
}

TEST(Foul, AFoulTheRefereeDoesNotSeeIsPlayOn) {
  Match m(duel(), {1.0, 0.0}, params(0.4));
  tackle(m, false);
  EXPECT_TRUE(m.calls.empty());
  EXPECT_EQ(m.game.play_mode(), PlayMode::PlayOn);
}

TEST(Foul, WithoutTheOpponentsDashThereIsNoFoul) {
  Match m(duel(), {1.0, 0.0}, params(1.0));
  m.submit('l', 9, TackleCmd{0.0, false});
  m.step();
  EXPECT_TRUE(m.calls.empty());
}

TEST(Foul, AnIntentionalFoulIsAYellowCardAndFreezesTheFouled) {
  Match m(duel(), {1.0, 0.0}, params(1.0));
  tackle(m, true);
  EXPECT_EQ(m.messages(), (std::vector<std::string>{"foul_charge_l", "yellow_card_l_9"}));
  EXPECT_EQ(m.player('l', 9).card, Card::Yellow);
  EXPECT_NE(m.player('l', 9).flags & kStateYellowCard, 0u);
  // foul_cycles (5): right 6's dashes do nothing for the rest of them.
  const Eigen::Vector2d at = m.player('r', 6).pos;
  for (int k = 0; k < 4; ++k) {
    m.submit('r', 6, DashCmd{100.0, 0.0});
    m.step();
    EXPECT_NEAR((m.player('r', 6).pos - at).norm(), 0.0, 1e-9) << k;
  }
  m.submit('r', 6, DashCmd{100.0, 0.0});
  m.step();
  EXPECT_GT((m.player('r', 6).pos - at).norm(), 0.1);
}

TEST(Foul, ASecondYellowIsARedAndThePlayerLeavesTheField) {
  Match m(duel(), {1.0, 0.0}, params(1.0));
  m.player('l', 9).card = Card::Yellow;
  tackle(m, true);
  EXPECT_EQ(m.messages(),
            (std::vector<std::string>{"foul_charge_l", "yellow_card_l_9", "red_card_l_9"}));
  const PlayerState& p = m.player('l', 9);
  EXPECT_EQ(p.card, Card::Red);
  EXPECT_FALSE(p.enabled);
  EXPECT_LT(p.pos.y(), -34.0);
  m.step();
  EXPECT_EQ(m.player('l', 9).flags, kStateDisable | kStateRedCard);
}

TEST(Foul, RedCardProbabilityMakesAnIntentionalFoulARed) {
  Match m(duel(), {1.0, 0.0}, params(1.0, 1.0));
  tackle(m, true);
  EXPECT_EQ(m.messages(), (std::vector<std::string>{"foul_charge_l", "red_card_l_9"}));
  EXPECT_FALSE(m.player('l', 9).enabled);
}

TEST(Foul, WithNoiseTheRefereeSeesFoulsAtRandomButTheSameForTheSameSeed) {
  // foul_detect_probability 0.5, noise on: from the referee's own seeded draws.
  auto seen = [](std::uint64_t seed) {
    protocol::ServerParams sp = params(0.5);
    sp.noise = true;
    Match m(duel(), {1.0, 0.0}, sp, "play_on", Eigen::Vector2d::Zero(), seed);
    tackle(m, false);
    return m.game.play_mode() == PlayMode::FoulChargeL;
  };
  int count = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const bool s = seen(seed);
    EXPECT_EQ(s, seen(seed)) << seed;
    count += s ? 1 : 0;
  }
  EXPECT_GT(count, 0);
  EXPECT_LT(count, 20);
}

}  // namespace
}  // namespace icp::sim
