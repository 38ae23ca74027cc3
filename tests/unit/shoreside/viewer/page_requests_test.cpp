#include "shoreside/viewer/page_requests.hpp"

#include <gtest/gtest.h>

namespace forehand::shoreside {
namespace {

const std::set<std::string> kVessels{"henry", "abe"};

ParsedRequest parse(const std::string& text) { return parse_page_request(text, "s3cret", kVessels); }

TEST(PageRequests, ACommandWithTheTokenIsRead) {
  const auto p = parse(R"({"type":"command","id":7,"token":"s3cret","verb":"ALLSTOP","vessel":"abe"})");
  ASSERT_TRUE(p.request);
  EXPECT_FALSE(p.refusal);
  EXPECT_EQ(p.request->kind, PageRequest::Kind::command);
  EXPECT_EQ(p.request->id, 7);
  EXPECT_EQ(p.request->verb, "ALLSTOP");
  EXPECT_EQ(p.request->vessel, "abe");
  EXPECT_TRUE(parse(R"({"type":"command","token":"s3cret","verb":"DEPLOY","vessel":"all"})").request);
}

TEST(PageRequests, APointWithTheTokenIsRead) {
  const auto p = parse(R"({"type":"point","id":2,"token":"s3cret","name":"rv","x":12.5,"y":-40})");
  ASSERT_TRUE(p.request);
  EXPECT_EQ(p.request->kind, PageRequest::Kind::point);
  EXPECT_EQ(p.request->name, "rv");
  EXPECT_DOUBLE_EQ(p.request->x, 12.5);
  EXPECT_DOUBLE_EQ(p.request->y, -40);
}

struct Bad {
  const char* text;
  const char* category;
  const char* reason_part;
};

class PageRequestsRefused : public testing::TestWithParam<Bad> {};

TEST_P(PageRequestsRefused, WithACategoryAndAReasonNamingTheField) {
  const auto p = parse(GetParam().text);
  EXPECT_FALSE(p.request);
  ASSERT_TRUE(p.refusal);
  EXPECT_EQ(p.refusal->category, GetParam().category);
  EXPECT_NE(p.refusal->reason.find(GetParam().reason_part), std::string::npos) << p.refusal->reason;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PageRequestsRefused,
    testing::Values(Bad{"", "malformed", "not JSON"}, Bad{"{", "malformed", "not JSON"}, Bad{"42", "malformed", "object"},
                    Bad{R"({"id":1})", "malformed", "type"}, Bad{R"({"type":1})", "malformed", "type"},
                    Bad{R"({"type":"command","id":1.5})", "malformed", "'id'"},
                    Bad{R"({"type":"reboot","token":"s3cret"})", "unknown command", "reboot"},
                    Bad{R"({"type":"command","verb":"ALLSTOP","vessel":"abe"})", "bad token", "token"},
                    Bad{R"({"type":"command","token":"s3cre","verb":"ALLSTOP","vessel":"abe"})", "bad token", "wrong"},
                    Bad{R"({"type":"command","token":"s3cretX","verb":"ALLSTOP","vessel":"abe"})", "bad token", "wrong"},
                    Bad{R"({"type":"command","token":7,"verb":"ALLSTOP","vessel":"abe"})", "bad token", "token"},
                    Bad{R"({"type":"command","token":"s3cret","verb":"allstop","vessel":"abe"})", "unknown command", "allstop"},
                    Bad{R"({"type":"command","token":"s3cret","vessel":"abe"})", "malformed", "verb"},
                    Bad{R"({"type":"command","token":"s3cret","verb":"RETURN","vessel":"zed"})", "unknown vessel", "zed"},
                    Bad{R"({"type":"command","token":"s3cret","verb":"RETURN","vessel":["abe"]})", "malformed", "vessel"},
                    Bad{R"({"type":"point","token":"s3cret","x":1,"y":2})", "malformed", "name"},
                    Bad{R"({"type":"point","token":"s3cret","name":"p","x":1})", "malformed", "'y'"},
                    Bad{R"({"type":"point","token":"s3cret","name":"p","x":null,"y":1})", "malformed", "'x'"},
                    Bad{R"({"type":"point","token":"s3cret","name":"p","x":1e9,"y":1})", "bad value", "'x'"}));

TEST(PageRequests, AnOversizedFrameIsRefusedUnparsed) {
  const std::string big = R"({"type":"point","name":")" + std::string(5000, 'a') + "\"}";
  const auto p = parse(big);
  ASSERT_TRUE(p.refusal);
  EXPECT_EQ(p.refusal->category, "malformed");
  EXPECT_NE(p.refusal->reason.find("4096"), std::string::npos);
}

TEST(PageRequests, ACommandToAVesselThatTakesNoneIsRefusedWithWhy) {
  const std::map<std::string, std::string> contacts{{"ais_219000873", "is a recorded AIS contact (MMSI 219000873): it takes no commands"}};
  const auto p = parse_page_request(R"({"type":"command","id":2,"token":"s3cret","verb":"DEPLOY","vessel":"ais_219000873"})", "s3cret", kVessels,
                                    contacts);
  ASSERT_TRUE(p.refusal);
  EXPECT_EQ(p.refusal->category, "not commandable");
  EXPECT_EQ(p.refusal->reason, "'ais_219000873' is a recorded AIS contact (MMSI 219000873): it takes no commands");
  EXPECT_TRUE(parse_page_request(R"({"type":"command","token":"s3cret","verb":"DEPLOY","vessel":"abe"})", "s3cret", kVessels, contacts).request);
}

TEST(PageRequests, TheRefusalKeepsThePagesIdForItsReply) {
  const auto p = parse(R"({"type":"command","id":31,"token":"no","verb":"ALLSTOP","vessel":"abe"})");
  ASSERT_TRUE(p.refusal);
  ASSERT_TRUE(p.refusal->id);
  EXPECT_EQ(*p.refusal->id, 31);
}

}  // namespace
}  // namespace forehand::shoreside
