#include "cgnp/trace.h"

#include <cstdio>

namespace cgnp {

std::string_view TraceActionName(TraceAction action) {
  switch (action) {
    case TraceAction::kBegin: return "Begin";
    case TraceAction::kJudge: return "Judge";
    case TraceAction::kProcess: return "Process";
    case TraceAction::kNewLayer: return "New Layer";
    case TraceAction::kTransition: return "Transition";
  }
  return "?";
}

CsvTraceWriter::CsvTraceWriter(std::ostream& out) : out_(out) {
  out_ << "execution,step,action,layer,node,re,time\n";
}

void CsvTraceWriter::Step(TraceAction action, int layer, int node, int repeats_left,
                          Ticks time_left) {
  if (action == TraceAction::kBegin) {
    ++execution_;
    step_ = 0;
  }
  char time[32];
  std::snprintf(time, sizeof time, "%g", TicksToAllowance(time_left));
  out_ << execution_ << ',' << ++step_ << ',' << TraceActionName(action) << ',' << layer << ','
       << node << ',' << repeats_left << ',' << time << '\n';
}

}  // namespace cgnp
