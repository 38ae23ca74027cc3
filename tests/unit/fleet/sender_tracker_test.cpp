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

TEST(SenderTracker, DescribeNamesTheAppAndEverySender) {
  const std::string d = describe({"alder/sim", {"h:1", "h:2"}});
  EXPECT_NE(d.find("alder/sim: 2 senders at once (h:1, h:2)"), std::string::npos) << d;
}

}  // namespace
}  // namespace forehand::fleet
