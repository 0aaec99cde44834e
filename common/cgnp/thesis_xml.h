#ifndef CGNP_CGNP_THESIS_XML_H_
#define CGNP_CGNP_THESIS_XML_H_

#include <string>

#include "proto/network.pb.h"

namespace cgnp {

// Importer for the thesis application's XML network save files (thesis Appendix A.1;
// configs/thesis/*.xml) into the project's network message.
//
// The root element is a GNP_NodeProcessing_GNP; its child elements, in document order, are
// the nodes (node ID = 0-based index among the element children):
//   GNP_Robot_IfStatement  -> if_statement
//   GNP_Robot_SetWheels    -> set_wheels
//   GNP_Robot_FuzzyLogic   -> fuzzy_logic (the element's text, dedented, is the FLL)
//   GNP_NodeProcessing_GNP -> network (inline, imported the same way, recursively)
// Every node carries executionTime (Repeated Executions; "-1" reads as 1), connectionNumber
// and con0..con{n-1}, optimizeCon, and optionally xLocModifier/yLocModifier (its layout).
// The root's own executionTime, connections and optimize flags mean nothing here and are
// ignored. Time costs are not in the files: they stay 0, the node type's default.
//
// The text must be UTF-8 (util/utf8.h) and nest networks at most kMaxNetworkNesting deep
// (cgnp/network_limits.h). Beyond that only the file's form is checked: numbers are parsed strictly (the whole value, finite),
// enumerations and flags must take their thesis values, connections must be listed as
// connectionNumber says and be non-negative. Whether connections point at existing nodes and
// variable names exist is left to the network's validation.
//
// Errors throw cgnp::InputError with one message "FILE:LINE:COL: what is wrong", lines and
// columns 1-based, pointing at the offending element (or at the parse error).

// Imports a thesis save file from its text; `file_name` is only used in error messages.
pb::Network ImportThesisXml(const std::string& xml_text, const std::string& file_name);

// Reads and imports the file at `path`.
pb::Network ImportThesisXmlFile(const std::string& path);

// True when `text` looks like a thesis save file rather than a text-format proto: its first
// non-blank character (after an optional UTF-8 byte order mark) is '<'. A text proto cannot
// start with '<', so loaders can dispatch on this without trying both parsers.
bool LooksLikeThesisXml(const std::string& text);

}  // namespace cgnp

#endif  // CGNP_CGNP_THESIS_XML_H_
