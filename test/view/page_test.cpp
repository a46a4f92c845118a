#include <gtest/gtest.h>

#include "roost/view/encoding.hpp"
#include "roost/view/page.hpp"

namespace roost::view {
namespace {

TEST(Page, IsOneSelfContainedFile) {
  MatchEncoder enc("game.jsonl");
  Cycle c;
  c.mode = "BeforeKickOff";
  enc.add(c);
  const std::string page = renderPage(enc.finish());
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(page.find("@ROOST_"), std::string::npos);  // every marker filled
  EXPECT_NE(page.find("id=\"roost-data\">{"), std::string::npos);
  EXPECT_NE(page.find("window.roostView"), std::string::npos);  // the script is inline
  EXPECT_NE(page.find("#scoreboard"), std::string::npos);       // and the style
  // Nothing is fetched from anywhere.
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
}

TEST(Page, ATeamNameCannotCloseTheDataElement) {
  MatchEncoder enc("game.jsonl");
  Cycle c;
  c.mode = "PlayOn";
  RobotState r;
  r.side = "left";
  r.unum = 1;
  r.team = "</script><script>alert(1)</script><!--";
  c.robots.push_back(r);
  enc.add(c);
  const std::string page = renderPage(enc.finish());
  const auto data = page.find("id=\"roost-data\">");
  const auto end = page.find("</script>", data);
  EXPECT_NE(page.substr(data, end - data).find("<\\/script>"), std::string::npos);
  EXPECT_EQ(page.substr(data, end - data).find("<!--"), std::string::npos);
}

}  // namespace
}  // namespace roost::view
