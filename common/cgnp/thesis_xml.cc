#include "cgnp/thesis_xml.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <pugixml.hpp>

#include "cgnp/network_limits.h"
#include "util/input_error.h"
#include "util/text_file.h"
#include "util/utf8.h"

namespace cgnp {
namespace {

constexpr std::string_view kNetworkTag = "GNP_NodeProcessing_GNP";
constexpr std::string_view kIfTag = "GNP_Robot_IfStatement";
constexpr std::string_view kSetWheelsTag = "GNP_Robot_SetWheels";
constexpr std::string_view kFuzzyTag = "GNP_Robot_FuzzyLogic";
constexpr std::string_view kConnectionPrefix = "con";
constexpr std::string_view kBom = "\xEF\xBB\xBF";

// The network nesting limit (cgnp/network_limits.h): a deeper file would import but could
// not be sent to a worker. The limit also keeps the recursion well inside the stack.
constexpr int kMaxNesting = kMaxNetworkNesting;

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

bool IsBlank(std::string_view text) {
  return std::all_of(text.begin(), text.end(), [](char c) { return IsBlank(c); });
}

std::string_view StripTrailingBlanks(std::string_view line) {
  while (!line.empty() && IsBlank(line.back())) line.remove_suffix(1);
  return line;
}

std::string_view LeadingBlanks(std::string_view line) {
  std::size_t n = 0;
  while (n < line.size() && IsBlank(line[n])) ++n;
  return line.substr(0, n);
}

std::string_view CommonPrefix(std::string_view a, std::string_view b) {
  const auto mismatch = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
  return a.substr(0, mismatch.first - a.begin());
}

// The engine is indented to sit inside the XML. FLL does not care, but a stored engine should
// read (and diff) the same as the .fll file it was pasted from. Returns "" when there is no
// text at all.
std::string Dedent(std::string_view text) {
  std::vector<std::string_view> lines;
  for (std::size_t begin = 0; begin <= text.size();) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    lines.push_back(StripTrailingBlanks(text.substr(begin, end - begin)));
    begin = end + 1;
  }
  const auto first = std::find_if(lines.begin(), lines.end(), [](auto l) { return !l.empty(); });
  const auto last = std::find_if(lines.rbegin(), lines.rend(), [](auto l) { return !l.empty(); });
  if (first == lines.end()) return "";
  std::string_view indent = LeadingBlanks(*first);
  for (auto it = first; it != last.base(); ++it) {
    if (!it->empty()) indent = CommonPrefix(indent, LeadingBlanks(*it));
  }
  std::string out;
  for (auto it = first; it != last.base(); ++it) {
    if (!it->empty()) out += it->substr(indent.size());
    out += '\n';
  }
  return out;
}

// Walks the parsed document into a pb::Network; every failure is an InputError placed at a
// line and column of the original text.
class Importer {
 public:
  Importer(const std::string& text, const std::string& file_name)
      : text_(text), file_name_(file_name) {}

  pb::Network Run();

 private:
  [[noreturn]] void FailAt(std::ptrdiff_t offset, const std::string& what) const;
  [[noreturn]] void Fail(pugi::xml_node node, const std::string& what) const;
  std::string Place(std::ptrdiff_t offset) const;

  void ImportNetwork(pugi::xml_node element, int depth, pb::Network* network) const;
  void ImportNode(pugi::xml_node element, int depth, pb::Node* node) const;
  void ImportCommon(pugi::xml_node element, pb::Node* node) const;
  void ImportConnections(pugi::xml_node element, pb::Node* node) const;
  void ImportIf(pugi::xml_node element, pb::IfStatement* out) const;
  void ImportSetWheels(pugi::xml_node element, pb::SetWheels* out) const;
  void ImportFuzzy(pugi::xml_node element, pb::FuzzyLogic* out) const;
  void ImportSubNetwork(pugi::xml_node element, int depth, pb::SubNetwork* out) const;

  void CheckAttributesUnique(pugi::xml_node element) const;
  void CheckNoContent(pugi::xml_node element) const;
  void CheckTextOnly(pugi::xml_node element) const;

  pugi::xml_attribute Required(pugi::xml_node element, const char* name) const;
  int ReadInt(pugi::xml_node element, const char* name) const;
  int ReadIndex(pugi::xml_node element, const char* name) const;
  double ReadDouble(pugi::xml_node element, const char* name) const;
  bool ReadBool(pugi::xml_node element, const char* name) const;
  int ReadEnum(pugi::xml_node element, const char* name, int size, const char* meaning) const;

  const std::string& text_;
  const std::string& file_name_;
};

// `name="value"`, for messages.
std::string Quote(pugi::xml_attribute attribute) {
  return std::string(attribute.name()) + "=\"" + attribute.value() + "\"";
}

std::string Importer::Place(std::ptrdiff_t offset) const {
  const std::size_t end = std::min(static_cast<std::size_t>(offset), text_.size());
  // pugixml counts the byte order mark; an editor does not show it.
  std::size_t line_start = std::string_view(text_).starts_with(kBom) ? kBom.size() : 0;
  int line = 1;
  for (std::size_t i = line_start; i < end; ++i) {
    if (text_[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  // Columns count UTF-8 characters, as editors do, not bytes.
  int column = 1;
  for (std::size_t i = line_start; i < end; ++i) {
    if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) ++column;
  }
  return file_name_ + ":" + std::to_string(line) + ":" + std::to_string(column);
}

void Importer::FailAt(std::ptrdiff_t offset, const std::string& what) const {
  if (offset < 0) throw InputError(file_name_ + ": " + what);
  throw InputError(Place(offset) + ": " + what);
}

void Importer::Fail(pugi::xml_node node, const std::string& what) const {
  std::ptrdiff_t offset = node.offset_debug();
  if (node.type() == pugi::node_element) {
    // offset_debug() gives the name; point at the '<' where the tag starts.
    if (offset > 0 && text_[offset - 1] == '<') --offset;
  } else {
    // Text starts right after the previous tag; point at its first visible character.
    while (offset >= 0 && static_cast<std::size_t>(offset) < text_.size() &&
           IsBlank(text_[offset])) {
      ++offset;
    }
  }
  FailAt(offset, what);
}

pb::Network Importer::Run() {
  pugi::xml_document document;
  const pugi::xml_parse_result result = document.load_buffer(
      text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
  if (result.status == pugi::status_no_document_element) {
    FailAt(result.offset, "no XML element: not a thesis network save file");
  }
  if (!result) FailAt(result.offset, std::string("malformed XML: ") + result.description());
  const pugi::xml_node root = document.document_element();
  if (root.name() != kNetworkTag) {
    Fail(root, "root element is <" + std::string(root.name()) + ">, expected <" +
                   std::string(kNetworkTag) + ">: not a thesis network save file");
  }
  // pugixml accepts several top-level elements; XML (and the thesis application) does not.
  for (pugi::xml_node n = root.next_sibling(); n; n = n.next_sibling()) {
    if (n.type() == pugi::node_element) Fail(n, "more than one root element");
  }
  pb::Network network;
  ImportNetwork(root, 0, &network);
  return network;
}

void Importer::ImportNetwork(pugi::xml_node element, int depth, pb::Network* network) const {
  CheckAttributesUnique(element);
  network->set_start(ReadIndex(element, "start"));
  for (const pugi::xml_node child : element.children()) {
    if (child.type() == pugi::node_element) {
      ImportNode(child, depth, network->add_nodes());
    } else if ((child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) &&
               !IsBlank(child.value())) {
      Fail(child, "unexpected text in <" + std::string(kNetworkTag) +
                      ">: a network holds only node elements");
    }
  }
}

void Importer::ImportNode(pugi::xml_node element, int depth, pb::Node* node) const {
  const std::string_view name = element.name();
  CheckAttributesUnique(element);
  if (name == kIfTag) {
    CheckNoContent(element);
    ImportCommon(element, node);
    ImportIf(element, node->mutable_if_statement());
  } else if (name == kSetWheelsTag) {
    CheckNoContent(element);
    ImportCommon(element, node);
    ImportSetWheels(element, node->mutable_set_wheels());
  } else if (name == kFuzzyTag) {
    CheckTextOnly(element);
    ImportCommon(element, node);
    ImportFuzzy(element, node->mutable_fuzzy_logic());
  } else if (name == kNetworkTag) {
    ImportCommon(element, node);
    ImportSubNetwork(element, depth, node->mutable_network());
  } else {
    Fail(element, "unknown element <" + std::string(name) + ">; known node elements: " +
                      std::string(kIfTag) + ", " + std::string(kSetWheelsTag) + ", " +
                      std::string(kFuzzyTag) + ", " + std::string(kNetworkTag));
  }
}

void Importer::ImportCommon(pugi::xml_node element, pb::Node* node) const {
  const int value = ReadInt(element, "executionTime");
  // The thesis writes -1 on judgement nodes, which run once per visit.
  if (value == 0 || value < -1) {
    Fail(element, std::string(element.name()) + ": " + Quote(element.attribute("executionTime")) +
                      " must be -1 or at least 1 (Repeated Executions)");
  }
  node->set_repeats(value == -1 ? 1 : value);
  ImportConnections(element, node);
  node->set_optimize_connections(ReadBool(element, "optimizeCon"));
  // Only touched when present, so that a file without coordinates has no layout at all.
  if (element.attribute("xLocModifier")) {
    node->mutable_layout()->set_x(ReadDouble(element, "xLocModifier"));
  }
  if (element.attribute("yLocModifier")) {
    node->mutable_layout()->set_y(ReadDouble(element, "yLocModifier"));
  }
}

// The N of a "conN" attribute name, -1 when the name is not of that form, -2 when it is but
// N is not written canonically ("con01") or does not fit an int.
int ConnectionIndex(std::string_view name) {
  if (!name.starts_with(kConnectionPrefix)) return -1;
  const std::string_view digits = name.substr(kConnectionPrefix.size());
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(),
                                     [](char c) { return c >= '0' && c <= '9'; })) {
    return -1;
  }
  if (digits.size() > 1 && digits.front() == '0') return -2;
  int index = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
  return error == std::errc() ? index : -2;
}

void Importer::ImportConnections(pugi::xml_node element, pb::Node* node) const {
  const int count = ReadIndex(element, "connectionNumber");
  const pugi::xml_attribute number = element.attribute("connectionNumber");
  const std::string where = std::string(element.name()) + ": ";
  // Surplus conN would otherwise be dropped without a word.
  for (const pugi::xml_attribute attribute : element.attributes()) {
    const int index = ConnectionIndex(attribute.name());
    if (index == -2) Fail(element, where + "malformed connection attribute " + Quote(attribute));
    if (index >= count) {
      Fail(element, where + Quote(attribute) + " is beyond " + Quote(number));
    }
  }
  for (int i = 0; i < count; ++i) {
    const std::string name = std::string(kConnectionPrefix) + std::to_string(i);
    if (!element.attribute(name.c_str())) {
      Fail(element, where + Quote(number) + " but there is no " + name);
    }
    node->add_connections(ReadIndex(element, name.c_str()));
  }
}

void Importer::ImportIf(pugi::xml_node element, pb::IfStatement* out) const {
  out->set_variable(Required(element, "selectedDataType").value());
  const int operate = ReadEnum(element, "operate", 2, "0 (less than) or 1 (greater than)");
  out->set_comparison(operate == 0 ? pb::IfStatement::LESS : pb::IfStatement::GREATER);
  out->set_compare(ReadDouble(element, "compare"));
}

void Importer::ImportSetWheels(pugi::xml_node element, pb::SetWheels* out) const {
  static constexpr pb::SetWheels::Movement kMovements[] = {
      pb::SetWheels::NORMAL, pb::SetWheels::ROTATE, pb::SetWheels::NO_ROTATION};
  out->set_speed_left(ReadDouble(element, "speedL"));
  const int movement = ReadEnum(element, "movementType", 3,
                                "0 (normal), 1 (rotate on the spot) or 2 (no rotation)");
  out->set_movement(kMovements[movement]);
  // Unset means optimised: only a "0" is worth writing down.
  if (!ReadBool(element, "optimizeLWheel")) out->set_optimize_left(false);
  // Otherwise the right wheel follows the left, and the file's speedR is only a copy.
  if (out->movement() == pb::SetWheels::NORMAL) {
    out->set_speed_right(ReadDouble(element, "speedR"));
    if (!ReadBool(element, "optimizeRWheel")) out->set_optimize_right(false);
  }
  out->set_flip_if_negative_target_angle(ReadBool(element, "flipIfNegativeTargetAngle"));
}

void Importer::ImportFuzzy(pugi::xml_node element, pb::FuzzyLogic* out) const {
  std::string body;
  for (const pugi::xml_node child : element.children()) body += child.value();
  std::string fll = Dedent(body);
  if (fll.empty()) {
    Fail(element, std::string(kFuzzyTag) + ": no fuzzy engine: the element's text (FLL) is empty");
  }
  out->set_fll(std::move(fll));
  // The thesis's engines only have "Right" terms; left targets are served by mirroring.
  out->set_mirror_left_targets(true);
}

void Importer::ImportSubNetwork(pugi::xml_node element, int depth, pb::SubNetwork* out) const {
  if (depth + 1 > kMaxNesting) {
    Fail(element, "networks nested deeper than " + std::to_string(kMaxNesting) + " levels");
  }
  out->set_optimize(ReadBool(element, "optimizeGNP"));
  out->set_target(pb::TARGET_INHERIT);
  ImportNetwork(element, depth + 1, out->mutable_inline_());
}

// pugixml does not check this, and a repeated conN or speedL would silently lose a value.
void Importer::CheckAttributesUnique(pugi::xml_node element) const {
  std::set<std::string_view> names;
  for (const pugi::xml_attribute attribute : element.attributes()) {
    if (!names.insert(attribute.name()).second) {
      Fail(element, std::string(element.name()) + ": duplicate attribute " + attribute.name());
    }
  }
}

// If and set-wheels nodes are empty elements; anything inside is a misplaced node or engine.
void Importer::CheckNoContent(pugi::xml_node element) const {
  for (const pugi::xml_node child : element.children()) {
    if (child.type() == pugi::node_element) {
      Fail(child, "unexpected element <" + std::string(child.name()) + "> inside <" +
                      element.name() + ">");
    }
    if (!IsBlank(child.value())) {
      Fail(child, "unexpected text inside <" + std::string(element.name()) + ">");
    }
  }
}

void Importer::CheckTextOnly(pugi::xml_node element) const {
  for (const pugi::xml_node child : element.children()) {
    if (child.type() == pugi::node_element) {
      Fail(child, "unexpected element <" + std::string(child.name()) + "> inside <" +
                      element.name() + ">: its content is the engine's FLL text");
    }
  }
}

pugi::xml_attribute Importer::Required(pugi::xml_node element, const char* name) const {
  const pugi::xml_attribute attribute = element.attribute(name);
  if (!attribute) {
    Fail(element, std::string(element.name()) + ": missing attribute " + name);
  }
  return attribute;
}

int Importer::ReadInt(pugi::xml_node element, const char* name) const {
  const pugi::xml_attribute attribute = Required(element, name);
  const std::string_view text = attribute.value();
  const char* const end = text.data() + text.size();
  int value = 0;
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (stop != end || text.empty()) {
    Fail(element, std::string(element.name()) + ": " + Quote(attribute) + " is not an integer");
  }
  if (error != std::errc()) {
    Fail(element, std::string(element.name()) + ": " + Quote(attribute) + " is out of range");
  }
  return value;
}

// Node indices: how far they reach is the validation's business, but a negative one is
// never an index (the root's con0="-1" is not read).
int Importer::ReadIndex(pugi::xml_node element, const char* name) const {
  const int value = ReadInt(element, name);
  if (value < 0) {
    Fail(element, std::string(element.name()) + ": " + Quote(element.attribute(name)) +
                      " must not be negative");
  }
  return value;
}

double Importer::ReadDouble(pugi::xml_node element, const char* name) const {
  const pugi::xml_attribute attribute = Required(element, name);
  const std::string_view text = attribute.value();
  const char* const end = text.data() + text.size();
  double value = 0;
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (stop != end || text.empty()) {
    Fail(element, std::string(element.name()) + ": " + Quote(attribute) + " is not a number");
  }
  // from_chars reads "inf" and "nan"; neither is a speed, a comparison value or a position.
  if (error != std::errc() || !std::isfinite(value)) {
    Fail(element, std::string(element.name()) + ": " + Quote(attribute) +
                      " is not a finite number");
  }
  return value;
}

bool Importer::ReadBool(pugi::xml_node element, const char* name) const {
  const pugi::xml_attribute attribute = Required(element, name);
  const std::string_view text = attribute.value();
  if (text != "0" && text != "1") {
    Fail(element, std::string(element.name()) + ": " + Quote(attribute) + " must be 0 or 1");
  }
  return text == "1";
}

int Importer::ReadEnum(pugi::xml_node element, const char* name, int size,
                       const char* meaning) const {
  const int value = ReadInt(element, name);
  if (value < 0 || value >= size) {
    Fail(element, std::string(element.name()) + ": " + Quote(element.attribute(name)) +
                      " must be " + meaning);
  }
  return value;
}

}  // namespace

pb::Network ImportThesisXml(const std::string& xml_text, const std::string& file_name) {
  CheckUtf8Text(xml_text, file_name);
  return Importer(xml_text, file_name).Run();
}

pb::Network ImportThesisXmlFile(const std::string& path) {
  return ImportThesisXml(ReadFile(path), path);
}

bool LooksLikeThesisXml(const std::string& text) {
  std::string_view rest = text;
  if (rest.starts_with(kBom)) rest.remove_prefix(kBom.size());
  const auto first = std::find_if(rest.begin(), rest.end(), [](char c) { return !IsBlank(c); });
  return first != rest.end() && *first == '<';
}

}  // namespace cgnp
