// Tests of `cgnp-worker render`: the real binary (CGNP_WORKER_BIN) is run as a child process
// and the picture it writes is read back. An SVG is parsed as XML and searched for what a
// person needs to see: the field, the twelve wall shapes, the ball's orange trail and the
// robot's blue one, with many points where the robot drove curves. Every test works in a
// fresh temporary folder that is removed at the end.
#include <stdlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include "command_runner.h"

namespace {

namespace fs = std::filesystem;
using namespace cgnp::testing;

// --- Files and processes -----------------------------------------------------------------

const std::string kPongKeeper = Source("configs/networks/pong_keeper.textproto");
const std::string kPursuitNetwork = Source("configs/thesis/appendix_a_target_pursuit.xml");
const std::string kGoalDefending = Source("configs/scenarios/goal_defending.textproto");
const std::string kTargetPursuit = Source("configs/scenarios/target_pursuit.textproto");

// The picture's size (kPictureWidth, kPictureHeight in worker/render/field_picture.h).
constexpr int kWidth = 1100;
constexpr int kHeight = 880;

// --- Reading the SVG ---------------------------------------------------------------------

struct Rgb {
  double r, g, b;
};

// The colours field_picture.cc draws with.
constexpr Rgb kGrass{0.25, 0.6, 0.3};
constexpr Rgb kWall{0.3, 0.3, 0.3};
constexpr Rgb kRobotTrail{0.1, 0.2, 0.9};
constexpr Rgb kBallTrail{1, 0.5, 0};

std::string Trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\n");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t\n") - begin + 1);
}

// A path's presentation properties: from its style attribute ("fill:none;stroke:rgb(...)"
// as cairo 1.16 writes them) or from attributes of the same name (as later cairo does).
std::map<std::string, std::string> Properties(const pugi::xml_node& path) {
  std::map<std::string, std::string> properties;
  for (const pugi::xml_attribute& a : path.attributes()) properties[a.name()] = a.value();
  std::stringstream style(path.attribute("style").value());
  std::string declaration;
  while (std::getline(style, declaration, ';')) {
    const auto colon = declaration.find(':');
    if (colon != std::string::npos) properties[Trim(declaration.substr(0, colon))] = Trim(declaration.substr(colon + 1));
  }
  return properties;
}

// "rgb(10%,20%,90%)", "rgb(25, 51, 229)" or "#1a33e6".
std::optional<Rgb> ParseColor(const std::string& text) {
  if (text.size() == 7 && text[0] == '#') {
    const unsigned long v = std::stoul(text.substr(1), nullptr, 16);
    return Rgb{((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0, (v & 255) / 255.0};
  }
  if (text.rfind("rgb(", 0) != 0) return std::nullopt;
  std::vector<double> parts;
  std::stringstream list(text.substr(4, text.find(')') - 4));
  std::string part;
  while (std::getline(list, part, ',')) {
    part = Trim(part);
    const bool percent = !part.empty() && part.back() == '%';
    const double value = std::stod(part);
    parts.push_back(percent ? value / 100 : value / 255);
  }
  if (parts.size() != 3) return std::nullopt;
  return Rgb{parts[0], parts[1], parts[2]};
}

bool Matches(const std::map<std::string, std::string>& properties, const std::string& name, const Rgb& want) {
  const auto it = properties.find(name);
  if (it == properties.end()) return false;
  const std::optional<Rgb> got = ParseColor(it->second);
  return got && std::fabs(got->r - want.r) < 0.01 && std::fabs(got->g - want.g) < 0.01 &&
         std::fabs(got->b - want.b) < 0.01;
}

// The number of straight segments (L commands) in a path's data.
int Segments(const std::string& d) { return static_cast<int>(std::count(d.begin(), d.end(), 'L')); }

struct Svg {
  int wall_paths = 0;                 // filled in the wall's grey
  int field_paths = 0;                // filled in the grass green
  std::vector<int> ball_trails;       // segments of each path stroked orange (and not filled)
  std::vector<int> robot_trails;      // segments of each path stroked in the robot's blue
  std::string title;
};

Svg ReadSvg(const std::string& text) {
  pugi::xml_document document;
  const pugi::xml_parse_result parsed = document.load_string(text.c_str());
  if (!parsed) throw std::runtime_error(std::string("the SVG does not parse: ") + parsed.description());
  const pugi::xml_node svg = document.child("svg");
  if (!svg) throw std::runtime_error("no <svg> element");
  Svg result;
  result.title = svg.child_value("title");
  for (const pugi::xpath_node& node : document.select_nodes("//*[local-name()='path' or local-name()='rect']")) {
    const pugi::xml_node path = node.node();
    const auto properties = Properties(path);
    if (Matches(properties, "fill", kWall)) ++result.wall_paths;
    if (Matches(properties, "fill", kGrass)) ++result.field_paths;
    const auto fill = properties.find("fill");
    if (fill == properties.end() || fill->second != "none") continue;
    const std::string d = path.attribute("d").value();
    if (Matches(properties, "stroke", kBallTrail)) result.ball_trails.push_back(Segments(d));
    if (Matches(properties, "stroke", kRobotTrail)) result.robot_trails.push_back(Segments(d));
  }
  return result;
}

int Max(const std::vector<int>& values) { return values.empty() ? 0 : *std::max_element(values.begin(), values.end()); }

// The width and height in a PNG's IHDR chunk; fails unless the file starts with the PNG
// signature and an IHDR.
::testing::AssertionResult IsPng(const std::string& bytes, int width, int height) {
  const std::string signature = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 24 || bytes.compare(0, 8, signature) != 0)
    return ::testing::AssertionFailure() << "no PNG signature";
  if (bytes.compare(12, 4, "IHDR") != 0) return ::testing::AssertionFailure() << "no IHDR chunk first";
  auto be32 = [&](size_t at) {
    std::uint32_t v = 0;
    for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return static_cast<int>(v);
  };
  if (be32(16) != width || be32(20) != height)
    return ::testing::AssertionFailure() << "size " << be32(16) << " x " << be32(20) << ", want " << width << " x "
                                         << height;
  return ::testing::AssertionSuccess();
}

// --- Tests -------------------------------------------------------------------------------

class RenderTest : public ::testing::Test {
 protected:
  // Runs the worker; stdout and stderr are captured outside the output folder, so that
  // `Files` sees only what the command wrote.
  Result Worker(const std::vector<std::string>& args) { return RunCommand(CGNP_WORKER_BIN, args, capture_.path()); }

  std::string Out(const std::string& name) const { return (dir_.path() / name).string(); }

  std::vector<std::string> Files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_.path())) names.push_back(entry.path().filename().string());
    return names;
  }

  Svg RenderSvg(const std::vector<std::string>& args) {
    std::vector<std::string> all = {"render", "--out", Out("picture.svg")};
    all.insert(all.end(), args.begin(), args.end());
    const Result run = Worker(all);
    EXPECT_TRUE(Succeeded(run));
    EXPECT_EQ(Files(), std::vector<std::string>{"picture.svg"});
    return ReadSvg(ReadAll(Out("picture.svg")));
  }

  TempDir dir_;
  TempDir capture_;
};

TEST_F(RenderTest, GoalDefendingSvgShowsTheFieldAndEveryDrawnShot) {
  const Svg svg = RenderSvg({"--network", kPongKeeper, "--scenario", kGoalDefending, "--shots", "5"});
  EXPECT_GE(svg.field_paths, 1);
  EXPECT_GE(svg.wall_paths, 12);
  // One ball trail and one keeper trail per shot (the keeper is reset before each).
  EXPECT_EQ(svg.ball_trails.size(), 5u);
  EXPECT_EQ(svg.robot_trails.size(), 5u);
  EXPECT_GE(Max(svg.ball_trails), 1);
  EXPECT_GE(Max(svg.robot_trails), 1);
  EXPECT_NE(svg.title.find("goal_defending"), std::string::npos) << svg.title;
  EXPECT_NE(svg.title.find("fitness"), std::string::npos) << svg.title;
  EXPECT_NE(svg.title.find("save_rate"), std::string::npos) << svg.title;
}

// The dashed keeper line stands where the scenario's platform puts it: two scenarios that
// differ only in keeper_line_mm, with a keeper that never moves (the same trails), draw
// different pictures.
TEST_F(RenderTest, TheKeeperLineIsDrawnWhereTheScenarioPutsIt) {
  auto picture = [&](const std::string& line_mm) {
    const std::string scenario = (capture_.path() / ("line" + line_mm + ".textproto")).string();
    WriteAll(scenario, "platform { keeper_line_mm: " + line_mm + " }\ngoal_defending { shots: 2 }\n");
    const Result run = Worker({"render", "--out", Out("line.svg"), "--network", Source("configs/networks/still_keeper.textproto"),
                               "--scenario", scenario});
    EXPECT_TRUE(Succeeded(run));
    return ReadAll(Out("line.svg"));
  };
  const std::string near = picture("75"), far = picture("187.5");
  EXPECT_FALSE(near.empty());
  EXPECT_NE(near, far);
  EXPECT_EQ(near, picture("75"));   // the same scenario draws the same picture
}

TEST_F(RenderTest, GoalDefendingDrawsTenShotsWithoutShotsOption) {
  // The scenario has 1000 shots; all are evaluated, the first ten drawn.
  const Svg svg = RenderSvg({"--network", kPongKeeper, "--scenario", kGoalDefending});
  EXPECT_EQ(svg.ball_trails.size(), 10u);
  EXPECT_EQ(svg.robot_trails.size(), 10u);
  EXPECT_NE(svg.title.find("1000"), std::string::npos) << svg.title;
}

TEST_F(RenderTest, TargetPursuitSvgShowsTheFirstTestsRobotsDrivingCurves) {
  const Svg svg = RenderSvg({"--network", kPursuitNetwork, "--scenario", kTargetPursuit});
  EXPECT_GE(svg.field_paths, 1);
  EXPECT_GE(svg.wall_paths, 12);
  // 6 x 4 starts x 4 headings: the first of the five tests.
  EXPECT_EQ(svg.robot_trails.size(), 96u);
  EXPECT_GT(Max(svg.robot_trails), 20);
  const long long curved = std::count_if(svg.robot_trails.begin(), svg.robot_trails.end(), [](int n) { return n > 20; });
  EXPECT_GT(curved, 10) << "few robot trails with more than 20 segments";
  EXPECT_NE(svg.title.find("target_pursuit"), std::string::npos) << svg.title;
  EXPECT_NE(svg.title.find("reached"), std::string::npos) << svg.title;
}

TEST_F(RenderTest, PngIsAValidPictureOfTheExpectedSize) {
  const Result run = Worker({"render", "--network", kPongKeeper, "--scenario", kGoalDefending, "--shots", "5",
                             "--out", Out("picture.png")});
  ASSERT_TRUE(Succeeded(run));
  EXPECT_EQ(Files(), std::vector<std::string>{"picture.png"});
  EXPECT_TRUE(IsPng(ReadAll(Out("picture.png")), kWidth, kHeight));
}

TEST_F(RenderTest, BadExtensionIsAnInputErrorAndWritesNothing) {
  for (const std::string name : {"picture.jpg", "picture", "picture.svg.txt"}) {
    const Result run = Worker({"render", "--network", kPongKeeper, "--scenario", kGoalDefending, "--shots", "5",
                               "--out", Out(name)});
    EXPECT_TRUE(IsInputError(run, name)) << name;
  }
  EXPECT_TRUE(Files().empty());
}

TEST_F(RenderTest, BadInputNamesTheFileAndWritesNothing) {
  const std::string missing = Out("no_such_network.textproto");
  EXPECT_TRUE(IsInputError(Worker({"render", "--network", missing, "--scenario", kGoalDefending, "--out",
                                   Out("picture.svg")}),
                           "no_such_network.textproto"));
  // --shots on a scenario without shots.
  EXPECT_TRUE(IsInputError(Worker({"render", "--network", kPursuitNetwork, "--scenario", kTargetPursuit, "--shots",
                                   "3", "--out", Out("picture.svg")}),
                           "target_pursuit.textproto"));
  // A folder that does not exist.
  EXPECT_TRUE(IsInputError(Worker({"render", "--network", kPongKeeper, "--scenario", kGoalDefending, "--shots", "1",
                                   "--out", Out("missing/picture.png")}),
                           "missing/picture.png"));
  EXPECT_TRUE(Files().empty());
}

}  // namespace
