#include "cgnp/thesis_xml.h"

#include <string>

#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include "util/input_error.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

using google::protobuf::util::MessageDifferencer;

std::string ThesisPath(const std::string& name) {
  return std::string(CGNP_SOURCE_DIR) + "/configs/thesis/" + name;
}

pb::Network ImportAppendix(const std::string& name) {
  return ImportThesisXmlFile(ThesisPath(name));
}

// ---- The four appendix networks ----

TEST(ThesisXmlTest, AppendixATargetPursuit) {
  const pb::Network net = ImportAppendix("appendix_a_target_pursuit.xml");
  ASSERT_EQ(net.nodes_size(), 3);
  EXPECT_EQ(net.start(), 0);
  EXPECT_FALSE(net.optimize_start());
  EXPECT_TRUE(net.name().empty());

  const pb::Node& judge = net.nodes(0);
  ASSERT_TRUE(judge.has_if_statement());
  const pb::IfStatement& s = judge.if_statement();
  EXPECT_EQ(s.variable(), "AbsTargetAngle");
  EXPECT_EQ(s.comparison(), pb::IfStatement::GREATER);
  EXPECT_EQ(s.compare(), 81);
  EXPECT_FALSE(s.has_optimize_comparison());
  EXPECT_FALSE(s.has_optimize_compare());
  EXPECT_FALSE(s.optimize_variable());
  EXPECT_EQ(judge.repeats(), 1);  // executionTime="-1"
  ASSERT_EQ(judge.connections_size(), 2);
  EXPECT_EQ(judge.connections(0), 1);
  EXPECT_EQ(judge.connections(1), 2);
  EXPECT_FALSE(judge.optimize_connections());
  EXPECT_EQ(judge.time_cost(), 0);
  EXPECT_FALSE(judge.optimize_repeats());
  EXPECT_EQ(judge.max_repeats(), 0);

  const pb::Node& spin = net.nodes(1);
  ASSERT_TRUE(spin.has_set_wheels());
  const pb::SetWheels& w = spin.set_wheels();
  EXPECT_EQ(w.speed_left(), 0.895);
  EXPECT_EQ(w.speed_right(), 0);  // derived for ROTATE
  EXPECT_EQ(w.movement(), pb::SetWheels::ROTATE);
  EXPECT_TRUE(w.flip_if_negative_target_angle());
  EXPECT_FALSE(w.has_optimize_left());
  EXPECT_FALSE(w.has_optimize_right());
  EXPECT_EQ(spin.repeats(), 3);
  ASSERT_EQ(spin.connections_size(), 1);
  EXPECT_EQ(spin.connections(0), 0);

  const pb::Node& fuzzy = net.nodes(2);
  ASSERT_TRUE(fuzzy.has_fuzzy_logic());
  EXPECT_TRUE(fuzzy.fuzzy_logic().mirror_left_targets());
  EXPECT_EQ(fuzzy.layout().x(), -1);
  EXPECT_EQ(fuzzy.layout().y(), -104);
  EXPECT_EQ(fuzzy.repeats(), 1);
}

TEST(ThesisXmlTest, AppendixAFllEqualsTheFllFile) {
  const pb::Network net = ImportAppendix("appendix_a_target_pursuit.xml");
  ASSERT_EQ(net.nodes_size(), 3);
  EXPECT_EQ(net.nodes(2).fuzzy_logic().fll(), ReadFile(ThesisPath("target_pursuit_default.fll")));
}

TEST(ThesisXmlTest, AppendixBTargetRotation) {
  const pb::Network net = ImportAppendix("appendix_b_target_rotation.xml");
  ASSERT_EQ(net.nodes_size(), 14);
  EXPECT_EQ(net.start(), 4);
  EXPECT_TRUE(net.nodes(4).optimize_connections());
  EXPECT_EQ(net.nodes(4).if_statement().comparison(), pb::IfStatement::LESS);
  EXPECT_EQ(net.nodes(4).if_statement().compare(), 90);
  EXPECT_EQ(net.nodes(8).set_wheels().speed_left(), -0.69);
  EXPECT_FALSE(net.nodes(8).set_wheels().flip_if_negative_target_angle());
}

TEST(ThesisXmlTest, AppendixCGoalDefending) {
  const pb::Network net = ImportAppendix("appendix_c_goal_defending.xml");
  ASSERT_EQ(net.nodes_size(), 9);
  EXPECT_EQ(net.start(), 0);
  EXPECT_EQ(net.nodes(2).if_statement().compare(), 86.4);
  EXPECT_EQ(net.nodes(3).set_wheels().movement(), pb::SetWheels::NO_ROTATION);
  EXPECT_EQ(net.nodes(3).set_wheels().speed_left(), 0.96);
  EXPECT_EQ(net.nodes(3).set_wheels().speed_right(), 0);
}

TEST(ThesisXmlTest, AppendixDGoalKeeper) {
  const pb::Network net = ImportAppendix("appendix_d_goal_keeper.xml");
  ASSERT_EQ(net.nodes_size(), 7);
  EXPECT_EQ(net.start(), 1);
  EXPECT_FALSE(net.optimize_start());

  const int nested[] = {0, 3, 4};
  const int sizes[] = {3, 14, 9};
  const int repeats[] = {4, 1, 4};
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("node " + std::to_string(nested[i]));
    const pb::Node& node = net.nodes(nested[i]);
    ASSERT_TRUE(node.has_network());
    EXPECT_TRUE(node.network().has_inline_());
    EXPECT_EQ(node.network().inline_().nodes_size(), sizes[i]);
    EXPECT_EQ(node.repeats(), repeats[i]);
    EXPECT_FALSE(node.network().optimize());
    EXPECT_EQ(node.network().target(), pb::TARGET_INHERIT);
    EXPECT_TRUE(node.optimize_connections());
  }
  EXPECT_EQ(net.nodes(3).network().inline_().start(), 4);

  const pb::IfStatement& s = net.nodes(1).if_statement();
  EXPECT_EQ(s.compare(), 113.72);
  EXPECT_EQ(s.variable(), "RobotLeftGoalDistance");
  EXPECT_EQ(s.comparison(), pb::IfStatement::GREATER);
}

TEST(ThesisXmlTest, AppendixDSubNetworksEqualAppendicesAToC) {
  const pb::Network net = ImportAppendix("appendix_d_goal_keeper.xml");
  ASSERT_EQ(net.nodes_size(), 7);
  EXPECT_TRUE(MessageDifferencer::Equals(net.nodes(0).network().inline_(),
                                         ImportAppendix("appendix_a_target_pursuit.xml")));
  EXPECT_TRUE(MessageDifferencer::Equals(net.nodes(3).network().inline_(),
                                         ImportAppendix("appendix_b_target_rotation.xml")));
  EXPECT_TRUE(MessageDifferencer::Equals(net.nodes(4).network().inline_(),
                                         ImportAppendix("appendix_c_goal_defending.xml")));
}

// ---- Small inline documents ----

constexpr char kIf[] =
    R"(<GNP_Robot_IfStatement executionTime="-1" connectionNumber="2" optimizeCon="0" )"
    R"(con0="0" con1="0" operate="1" compare="5" selectedDataType="TargetAngle"/>)";
constexpr char kWheels[] =
    R"(<GNP_Robot_SetWheels executionTime="3" connectionNumber="1" optimizeCon="0" con0="0" )"
    R"(speedL="0.5" speedR="-0.25" movementType="0" optimizeLWheel="1" optimizeRWheel="1" )"
    R"(flipIfNegativeTargetAngle="0"/>)";
constexpr char kFuzzyOpen[] =
    R"(<GNP_Robot_FuzzyLogic executionTime="1" connectionNumber="1" optimizeCon="0" con0="0">)";
constexpr char kFuzzyClose[] = "</GNP_Robot_FuzzyLogic>";
constexpr char kSubOpen[] =
    R"(<GNP_NodeProcessing_GNP executionTime="4" connectionNumber="1" optimizeCon="0" )"
    R"(con0="0" start="0" optimizeGNP="1">)";
constexpr char kSubClose[] = "</GNP_NodeProcessing_GNP>";

// A root network around `nodes`: the root tag is line 1, so the first node line is line 2.
std::string Doc(const std::string& nodes) {
  return "<GNP_NodeProcessing_GNP start=\"0\">\n" + nodes + "</GNP_NodeProcessing_GNP>\n";
}

// `text` with its only occurrence of `from` replaced by `to`.
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Line 2 of Doc(): a node whose attribute `from` reads `to` instead.
std::string Line(const char* node, const std::string& from, const std::string& to) {
  return Replace(node, from, to) + "\n";
}

// Expects ImportThesisXml to throw one InputError on "bad.xml" at `line` mentioning `what`.
void ExpectError(const std::string& xml, int line, const std::string& what) {
  SCOPED_TRACE(xml);
  try {
    ImportThesisXml(xml, "bad.xml");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("bad.xml:" + std::to_string(line) + ":", 0), 0u) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(ThesisXmlTest, MinimalDocument) {
  const pb::Network net = ImportThesisXml(Doc(std::string(kIf) + "\n" + kWheels + "\n"), "x");
  ASSERT_EQ(net.nodes_size(), 2);
  EXPECT_FALSE(net.nodes(0).has_layout());  // no xLocModifier/yLocModifier
  const pb::SetWheels& w = net.nodes(1).set_wheels();
  EXPECT_EQ(w.movement(), pb::SetWheels::NORMAL);
  EXPECT_EQ(w.speed_left(), 0.5);
  EXPECT_EQ(w.speed_right(), -0.25);  // kept for NORMAL
  EXPECT_FALSE(w.has_optimize_left());
  EXPECT_FALSE(w.has_optimize_right());
}

TEST(ThesisXmlTest, WheelOptimisationOffIsWrittenDown) {
  std::string node = Replace(kWheels, R"(optimizeLWheel="1")", R"(optimizeLWheel="0")");
  node = Replace(node, R"(optimizeRWheel="1")", R"(optimizeRWheel="0")");
  const pb::SetWheels w = ImportThesisXml(Doc(node + "\n"), "x").nodes(0).set_wheels();
  ASSERT_TRUE(w.has_optimize_left());
  EXPECT_FALSE(w.optimize_left());
  ASSERT_TRUE(w.has_optimize_right());
  EXPECT_FALSE(w.optimize_right());
}

TEST(ThesisXmlTest, RightWheelIgnoredUnlessNormal) {
  std::string node = Replace(kWheels, R"(movementType="0")", R"(movementType="2")");
  node = Replace(node, R"(optimizeRWheel="1")", R"(optimizeRWheel="0")");
  node = Replace(node, R"(speedR="-0.25")", "");
  const pb::SetWheels w = ImportThesisXml(Doc(node + "\n"), "x").nodes(0).set_wheels();
  EXPECT_EQ(w.movement(), pb::SetWheels::NO_ROTATION);
  EXPECT_EQ(w.speed_right(), 0);
  EXPECT_FALSE(w.has_optimize_right());
}

TEST(ThesisXmlTest, FuzzyBodyIsDedented) {
  const std::string body =
      "\r\n   \r\n\t\tEngine: E  \r\n\t\t  InputVariable: A\r\n\r\n\t\tRuleBlock: \r\n   \r\n";
  const pb::Network net =
      ImportThesisXml(Doc(std::string(kFuzzyOpen) + body + kFuzzyClose + "\n"), "x");
  EXPECT_EQ(net.nodes(0).fuzzy_logic().fll(), "Engine: E\n  InputVariable: A\n\nRuleBlock:\n");
}

TEST(ThesisXmlTest, FuzzyBodyMayBeCdata) {
  const std::string body = "\n  <![CDATA[Engine: E\n  RuleBlock: <x>]]>\n";
  const pb::Network net =
      ImportThesisXml(Doc(std::string(kFuzzyOpen) + body + kFuzzyClose + "\n"), "x");
  EXPECT_EQ(net.nodes(0).fuzzy_logic().fll(), "Engine: E\n  RuleBlock: <x>\n");
}

TEST(ThesisXmlTest, NestedNetworkReadsItsOwnStartAndFlags) {
  const std::string xml =
      Doc(std::string(kSubOpen) + "\n" + kIf + "\n" + kWheels + "\n" + kSubClose + "\n");
  const pb::Network net = ImportThesisXml(Replace(xml, R"(start="0" opt)", R"(start="1" opt)"),
                                          "x");
  ASSERT_EQ(net.nodes_size(), 1);
  const pb::Node& node = net.nodes(0);
  EXPECT_EQ(node.repeats(), 4);
  EXPECT_TRUE(node.network().optimize());
  EXPECT_EQ(node.network().inline_().start(), 1);
  EXPECT_EQ(node.network().inline_().nodes_size(), 2);
}

TEST(ThesisXmlTest, LooksLikeThesisXml) {
  EXPECT_TRUE(LooksLikeThesisXml("<?xml version=\"1.0\"?><GNP_NodeProcessing_GNP/>"));
  EXPECT_TRUE(LooksLikeThesisXml(" \n\t<GNP_NodeProcessing_GNP/>"));
  EXPECT_TRUE(LooksLikeThesisXml("\xEF\xBB\xBF<a/>"));
  EXPECT_TRUE(LooksLikeThesisXml(ReadFile(ThesisPath("appendix_d_goal_keeper.xml"))));
  EXPECT_FALSE(LooksLikeThesisXml("start: 0\nnodes { repeats: 1 }\n"));
  EXPECT_FALSE(LooksLikeThesisXml("# comment\n<"));
  EXPECT_FALSE(LooksLikeThesisXml(""));
  EXPECT_FALSE(LooksLikeThesisXml("  \n"));
}

TEST(ThesisXmlTest, MissingFileNamesIt) {
  const std::string path = "/nonexistent/net.xml";
  try {
    ImportThesisXmlFile(path);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
  }
}

TEST(ThesisXmlTest, ErrorsInTheFileNameTheFile) {
  const std::string path = ThesisPath("appendix_a_target_pursuit.xml");
  const std::string truncated = ReadFile(path).substr(0, 1500);
  try {
    ImportThesisXml(truncated, path);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
  }
}

// ---- Malformed input ----

TEST(ThesisXmlErrorTest, ColumnPointsAtTheTag) {
  try {
    ImportThesisXml(Doc("  \t<Nope/>\n"), "bad.xml");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bad.xml:2:4: ", 0), 0u) << e.what();
  }
  // Columns count characters, not bytes, and not the byte order mark.
  try {
    ImportThesisXml("\xEF\xBB\xBF" + Doc("<!--\xC3\xA9\xC3\xA9--><Nope/>\n"), "bad.xml");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bad.xml:2:10: ", 0), 0u) << e.what();
  }
  try {
    ImportThesisXml("\xEF\xBB\xBF<Nope/>", "bad.xml");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bad.xml:1:1: ", 0), 0u) << e.what();
  }
}

TEST(ThesisXmlErrorTest, NotWellFormed) {
  ExpectError("<GNP_NodeProcessing_GNP start=\"0\">\n\n  <a></b>\n</GNP_NodeProcessing_GNP>\n", 3,
              "malformed XML");
  ExpectError(Doc(Line(kIf, R"(compare="5")", R"(compare="5)")), 2, "malformed XML");
  ExpectError("<GNP_NodeProcessing_GNP start=\"0\"", 1, "malformed XML");
}

TEST(ThesisXmlErrorTest, Truncated) {
  ExpectError(Doc(kFuzzyOpen).substr(0, 60), 2, "malformed XML");
  // Appendix A cut in the middle of the engine, on line 21.
  const std::string appendix = ReadFile(ThesisPath("appendix_a_target_pursuit.xml"));
  std::size_t cut = 0;
  for (int i = 0; i < 20; ++i) cut = appendix.find('\n', cut) + 1;
  ExpectError(appendix.substr(0, cut + 12), 21, "malformed XML");
  ExpectError(Doc(std::string(kFuzzyOpen) + "\n  Engine: E\n  RuleBlock:\n"), 5,
              "malformed XML");
}

TEST(ThesisXmlErrorTest, NoElement) {
  ExpectError("", 1, "no XML element");
  ExpectError("<?xml version=\"1.0\"?>\n\n", 3, "no XML element");
}

TEST(ThesisXmlErrorTest, WrongRoot) {
  ExpectError("<?xml version=\"1.0\"?>\n<Network start=\"0\"/>\n", 2, "<Network>");
  ExpectError("<GNP_Robot_IfStatement/>\n", 1, "expected <GNP_NodeProcessing_GNP>");
  ExpectError(Doc("") + "<GNP_NodeProcessing_GNP start=\"0\"/>\n", 3, "more than one root");
}

TEST(ThesisXmlErrorTest, UnknownElement) {
  const std::string xml = Doc(std::string(kIf) + "\n<GNP_Robot_Teleport/>\n");
  ExpectError(xml, 3, "unknown element <GNP_Robot_Teleport>");
  ExpectError(xml, 3, "GNP_Robot_IfStatement, GNP_Robot_SetWheels, GNP_Robot_FuzzyLogic");
}

TEST(ThesisXmlErrorTest, MissingAttribute) {
  ExpectError("<GNP_NodeProcessing_GNP>\n</GNP_NodeProcessing_GNP>\n", 1,
              "missing attribute start");
  ExpectError(Doc(Line(kIf, R"(compare="5" )", "")), 2, "missing attribute compare");
  ExpectError(Doc(Line(kIf, R"(selectedDataType="TargetAngle")", "")), 2,
              "missing attribute selectedDataType");
  ExpectError(Doc(Line(kIf, R"(executionTime="-1" )", "")), 2, "missing attribute executionTime");
  ExpectError(Doc(Line(kIf, R"(optimizeCon="0" )", "")), 2, "missing attribute optimizeCon");
  ExpectError(Doc(Line(kWheels, R"(speedR="-0.25" )", "")), 2, "missing attribute speedR");
  ExpectError(Doc(Line(kWheels, R"(flipIfNegativeTargetAngle="0")", "")), 2,
              "missing attribute flipIfNegativeTargetAngle");
  ExpectError(Doc(Replace(kSubOpen, R"( optimizeGNP="1")", "") + "\n" + kIf + "\n" + kSubClose +
                  "\n"),
              2, "missing attribute optimizeGNP");
}

TEST(ThesisXmlErrorTest, BadNumbers) {
  for (const char* bad : {"abc", "", "5x", " 5", "5 ", "+5", "0x10", "nan", "inf", "-inf",
                          "1e999"}) {
    SCOPED_TRACE(bad);
    ExpectError(Doc(Line(kIf, R"(compare="5")", std::string("compare=\"") + bad + "\"")), 2,
                "compare=");
  }
  ExpectError(Doc(Line(kWheels, R"(speedL="0.5")", R"(speedL="1,5")")), 2, "not a number");
  ExpectError(Doc(Line(kWheels, R"(speedL="0.5")", R"(speedL="NaN")")), 2, "not a finite");
  ExpectError(Doc(Replace(kIf, "executionTime", R"(xLocModifier="left" executionTime)") + "\n"),
              2, "xLocModifier");
  ExpectError(Doc(Line(kIf, R"(operate="1")", R"(operate="1.0")")), 2, "not an integer");
  ExpectError(Doc(Line(kIf, R"(con1="0")", R"(con1="99999999999")")), 2, "out of range");
  ExpectError(Replace(Doc(""), R"(start="0")", R"(start="first")"), 1, "not an integer");
}

TEST(ThesisXmlErrorTest, BadFlags) {
  ExpectError(Doc(Line(kIf, R"(optimizeCon="0")", R"(optimizeCon="true")")), 2, "must be 0 or 1");
  ExpectError(Doc(Line(kWheels, R"(optimizeLWheel="1")", R"(optimizeLWheel="2")")), 2,
              "optimizeLWheel=\"2\" must be 0 or 1");
}

TEST(ThesisXmlErrorTest, BadExecutionTime) {
  ExpectError(Doc(Line(kIf, R"(executionTime="-1")", R"(executionTime="0")")), 2,
              "executionTime=\"0\"");
  ExpectError(Doc(Line(kIf, R"(executionTime="-1")", R"(executionTime="-2")")), 2,
              "must be -1 or at least 1");
}

TEST(ThesisXmlErrorTest, EnumOutOfRange) {
  ExpectError(Doc(Line(kIf, R"(operate="1")", R"(operate="2")")), 2, "operate=\"2\" must be");
  ExpectError(Doc(Line(kIf, R"(operate="1")", R"(operate="-1")")), 2, "operate=\"-1\" must be");
  ExpectError(Doc(Line(kWheels, R"(movementType="0")", R"(movementType="3")")), 2,
              "movementType=\"3\" must be");
}

TEST(ThesisXmlErrorTest, ConnectionNumberMismatch) {
  ExpectError(Doc(Line(kIf, R"(con1="0" )", "")), 2,
              "connectionNumber=\"2\" but there is no con1");
  ExpectError(Doc(Line(kIf, R"(con1="0")", R"(con1="0" con2="1")")), 2, "con2=\"1\"");
  ExpectError(Doc(Line(kIf, R"(con1="0")", R"(con7="0")")), 2, "con7");
  ExpectError(Doc(Line(kIf, R"(con1="0")", R"(con01="0")")), 2, "con01");
  ExpectError(Doc(Line(kIf, R"(connectionNumber="2")", R"(connectionNumber="-1")")), 2,
              "connectionNumber=\"-1\" must not be negative");
}

TEST(ThesisXmlErrorTest, NegativeConnection) {
  ExpectError(Doc(Line(kWheels, R"(con0="0")", R"(con0="-1")")), 2,
              "con0=\"-1\" must not be negative");
  ExpectError(Replace(Doc(""), R"(start="0")", R"(start="-1")"), 1, "must not be negative");
}

TEST(ThesisXmlErrorTest, EmptyFuzzyBody) {
  ExpectError(Doc(std::string(kFuzzyOpen) + "\n   \n\t\n" + kFuzzyClose + "\n"), 2,
              "no fuzzy engine");
  ExpectError(Doc(Replace(kFuzzyOpen, ">", "/>") + "\n"), 2, "no fuzzy engine");
}

TEST(ThesisXmlErrorTest, DuplicateAttribute) {
  ExpectError(Doc(Line(kIf, R"(compare="5")", R"(compare="5" compare="6")")), 2,
              "duplicate attribute compare");
}

TEST(ThesisXmlErrorTest, MisplacedContent) {
  ExpectError(Doc(Replace(kIf, "/>", ">\n  stray</GNP_Robot_IfStatement>") + "\n"), 3,
              "unexpected text");
  ExpectError(Doc(Replace(kWheels, "/>", ">\n" + std::string(kIf) + "</GNP_Robot_SetWheels>") +
                  "\n"),
              3, "unexpected element <GNP_Robot_IfStatement>");
  ExpectError(Doc(std::string(kFuzzyOpen) + "Engine: E\n" + kIf + kFuzzyClose + "\n"), 3,
              "unexpected element");
  ExpectError(Doc(std::string(kIf) + "\n\n  Engine: E\n"), 4, "unexpected text");
}

TEST(ThesisXmlErrorTest, ErrorInNestedNetworkPointsIntoIt) {
  const std::string xml = Doc(std::string(kSubOpen) + "\n" + kIf + "\n" +
                              Line(kWheels, R"(speedL="0.5")", R"(speedL="fast")") + kSubClose +
                              "\n");
  ExpectError(xml, 4, "speedL=\"fast\"");
}

TEST(ThesisXmlErrorTest, NestingTooDeep) {
  std::string inner = std::string(kIf) + "\n";
  for (int i = 0; i < 40; ++i) inner = std::string(kSubOpen) + "\n" + inner + kSubClose + "\n";
  ExpectError(Doc(inner), 34, "nested deeper than 32");
}

}  // namespace
}  // namespace cgnp
