// The viewer's /api/stand and the "stand" of /api/view: footing stand's intervals, within the
// server's limits.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "footing/output.hpp"
#include "footing/scenario.hpp"
#include "footing/server.hpp"
#include "footing/stand.hpp"

namespace {

using json = nlohmann::json;

const footing::ViewerBase kBase{};
const json kLowFriction = {"terrain.type=sinusoid", "robot.friction.kinetic=0",
                           "robot.friction.static=0.2"};

// The intervals the library gives for the built-in default with `kLowFriction`.
json library_intervals(double from, double to, long count) {
  std::vector<std::string> sets = kLowFriction;
  const footing::Model model = footing::compile(footing::load_scenario(std::nullopt, sets).model);
  return json::parse(footing::to_json(footing::stand(model, from, to, count)).dump())["intervals"];
}

TEST(StandApi, AnswersWithTheLibrarysIntervals) {
  const auto r = footing::handle_request(
      "POST", "/api/stand",
      json{{"set", kLowFriction}, {"from", 0}, {"to", 0.4}, {"count", 101}}.dump(), kBase);
  ASSERT_EQ(r.status, 200) << r.body;
  const json doc = json::parse(r.body);
  EXPECT_EQ(doc["intervals"], library_intervals(0, 0.4, 101));
  EXPECT_EQ(doc["mu"], 0.2);
  EXPECT_EQ(doc["seeds"], 101);
  // Its run recorded as footing stand records it, so that footing plot can rebuild the scenario.
  EXPECT_EQ(doc["scenario"], "built-in default");
  EXPECT_EQ(doc["set"], kLowFriction);
  const json plain = json::parse(
      footing::handle_request("POST", "/api/stand", json{{"count", 11}}.dump(), kBase).body);
  EXPECT_EQ(plain["set"], json::array());
}

TEST(StandApi, TheViewCarriesTheSweepsIntervals) {
  const auto r = footing::handle_request(
      "POST", "/api/view",
      json{{"set", kLowFriction}, {"q", 0.1}, {"sweep", {{"from", 0}, {"to", 0.4}, {"count", 200}}}}
          .dump(),
      kBase);
  ASSERT_EQ(r.status, 200) << r.body;
  const json view = json::parse(r.body);
  EXPECT_EQ(view["stand"], library_intervals(0, 0.4, 200));
  EXPECT_FALSE(
      json::parse(footing::handle_request("POST", "/api/view", R"({"q": 0.1})", kBase).body)
          .contains("stand"));
}

TEST(StandApi, RefusesWhatTheLimitsRefuse) {
  const auto status = [](const json& body) {
    return footing::handle_request("POST", "/api/stand", body.dump(), kBase).status;
  };
  EXPECT_EQ(status({{"from", 0.4}, {"to", 0.1}}), 400);
  EXPECT_EQ(status({{"count", 1001}}), 400);
  EXPECT_EQ(status({{"from", "x"}}), 400);
  EXPECT_EQ(status({{"to", 1e300}}), 400);
  EXPECT_EQ(status(json::object()), 200);  // one period about the scenario's q, 200 seeds
}

}  // namespace
