// Two processes sending as one app at once are a conflict; a restart (the new sender starts after
// the old one stopped) never is, and senders gone past the window are forgotten.
#include "fleet/sender_tracker.hpp"

#include <gtest/gtest.h>

namespace forehand::fleet {
namespace {

TEST(SenderTracker, InterleavedSendersConflictRestartsDoNot) {
  SenderTracker t(5);
  for (double s = 0; s < 10; s += 1) t.note("alder/sim", "h:1", s);
  for (double s = 10.5; s < 20; s += 1) t.note("alder/sim", "h:2", s);  // a restart
  EXPECT_TRUE(t.conflicts(19.5).empty());
  t.note("alder/sim", "h:3", 20);  // a third process while h:2 still sends
  t.note("alder/sim", "h:2", 20.5);
  const auto c = t.conflicts(20.5);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].key, "alder/sim");
  EXPECT_EQ(c[0].sources, (std::vector<std::string>{"h:2", "h:3"}));
  // h:3 stops; once it is past the window, the conflict is over.
  for (double s = 21.5; s < 30; s += 1) t.note("alder/sim", "h:2", s);
  EXPECT_TRUE(t.conflicts(29.5).empty());
}

TEST(SenderTracker, KeysAreJudgedApartAndEmptySourcesIgnored) {
  SenderTracker t(5);
  t.note("alder/sim", "h:1", 0);
  t.note("birch/sim", "h:2", 0);  // another app of another vessel: no conflict
  t.note("alder/sim", "", 0.5);   // a sender that does not say who it is
  t.note("alder/sim", "h:1", 1);
  t.note("birch/sim", "h:2", 1);
  EXPECT_TRUE(t.conflicts(1).empty());
}

TEST(SenderTracker, TheWindowIsInTheSendersOwnPeriods) {
  // At warp 10 an APPCAST comes every 10 mission seconds: two senders interleaved 5 s apart are
  // live together only when the window counts in their period, not in seconds.
  SenderTracker t(5);
  for (double s = 0; s < 100; s += 10) {
    t.note("alder/sim", "h:1", s, 10);
    t.note("alder/sim", "h:2", s + 5, 10);
  }
  EXPECT_EQ(t.conflicts(96).size(), 1u);
  SenderTracker by_seconds(5);  // the same messages judged with a 1 s period: never both live
  for (double s = 0; s < 100; s += 10) {
    by_seconds.note("alder/sim", "h:1", s);
    by_seconds.note("alder/sim", "h:2", s + 5);
  }
  EXPECT_TRUE(by_seconds.conflicts(96).empty());
  // h:1 stops at 90; 5 periods later (140) it is gone and the conflict with it.
  for (double s = 105; s < 150; s += 10) t.note("alder/sim", "h:2", s, 10);
  EXPECT_EQ(t.conflicts(135).size(), 1u);
  EXPECT_TRUE(t.conflicts(145).empty());
}

TEST(SenderTracker, DescribeNamesTheAppAndEverySender) {
  const std::string d = describe({"alder/sim", {"h:1", "h:2"}});
  EXPECT_NE(d.find("alder/sim: 2 senders at once (h:1, h:2)"), std::string::npos) << d;
}

}  // namespace
}  // namespace forehand::fleet
