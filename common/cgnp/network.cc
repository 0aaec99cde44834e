#include "cgnp/network.h"

namespace cgnp {

Network::Network(std::string name, int start, bool optimize_start,
                 std::vector<std::unique_ptr<Node>> nodes)
    : name_(std::move(name)), start_(start), optimize_start_(optimize_start),
      nodes_(std::move(nodes)) {
  Reset();
}

Network::Network(const Network& other)
    : name_(other.name_), start_(other.start_), optimize_start_(other.optimize_start_),
      current_(other.current_), repeats_left_(other.repeats_left_) {
  for (const auto& n : other.nodes_) nodes_.push_back(n->Clone());
}

Network& Network::operator=(const Network& other) {
  if (this != &other) {
    Network copy(other);
    std::swap(name_, copy.name_);
    std::swap(start_, copy.start_);
    std::swap(optimize_start_, copy.optimize_start_);
    std::swap(nodes_, copy.nodes_);
    current_ = copy.current_;
    repeats_left_ = copy.repeats_left_;
  }
  return *this;
}

void Network::Reset() {
  if (!nodes_.empty()) Enter(start_);
}

void Network::Enter(int index) {
  current_ = index;
  repeats_left_ = nodes_[index]->common.repeats;
  nodes_[index]->Reset();
}

bool Network::Execute(ExecutionContext& ctx) {
  Ticks time_left = kTicksPerAllowance;
  auto trace = [&](TraceAction action) {
    if (ctx.trace) ctx.trace->Step(action, ctx.layer, current_, repeats_left_, time_left);
  };
  trace(ctx.layer == 1 ? TraceAction::kBegin : TraceAction::kNewLayer);
  while (time_left >= nodes_[current_]->common.cost) {
    Node& node = *nodes_[current_];
    const bool processing = !node.is_judgement();
    --repeats_left_;
    time_left -= node.common.cost;
    // The row comes first: a nested network's rows follow its parent's Process row.
    trace(processing ? TraceAction::kProcess : TraceAction::kJudge);
    const int branch = node.Execute(ctx);
    if (repeats_left_ <= 0) {
      Enter(node.common.connections[branch]);
      trace(TraceAction::kTransition);
    }
    if (processing) return true;
  }
  return false;
}

std::vector<bool> Network::Reachable() const {
  std::vector<bool> seen(nodes_.size(), false);
  std::vector<int> todo = {start_};
  while (!todo.empty()) {
    const int i = todo.back();
    todo.pop_back();
    if (i < 0 || i >= size() || seen[i]) continue;
    seen[i] = true;
    for (int next : nodes_[i]->common.connections) todo.push_back(next);
  }
  return seen;
}

}  // namespace cgnp
