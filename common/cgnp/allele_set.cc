#include "cgnp/allele_set.h"

#include <cmath>
#include <sstream>

#include "util/input_error.h"

namespace cgnp {
namespace {

// Grid positions are compared within this fraction of the increment: files store decimal
// approximations of grid values (0.1 * 3 is not 0.3 in binary).
constexpr double kGridTolerance = 1e-6;

std::string Format(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

AlleleSet AlleleSet::Range(double min, double max, double increment, bool min_exclusive,
                           bool max_exclusive) {
  pb::AlleleSet proto;
  proto.set_min(min);
  proto.set_max(max);
  proto.set_increment(increment);
  proto.set_min_exclusive(min_exclusive);
  proto.set_max_exclusive(max_exclusive);
  return FromProto(proto, "allele set");
}

AlleleSet AlleleSet::Enumerated(std::vector<double> values) {
  pb::AlleleSet proto;
  for (double v : values) proto.add_values(v);
  return FromProto(proto, "allele set");
}

AlleleSet AlleleSet::Integers(int first, int last) {
  return Range(first, last, 1.0);
}

AlleleSet AlleleSet::FromProto(const pb::AlleleSet& proto, const std::string& where) {
  AlleleSet set;
  set.proto_ = proto;
  if (proto.values_size() > 0) {
    for (double v : proto.values()) {
      if (!std::isfinite(v)) throw InputError(where + ": allele values must be finite");
      set.values_.push_back(v);
    }
    set.size_ = set.values_.size();
    return set;
  }
  const double min = proto.min(), max = proto.max(), inc = proto.increment();
  if (!std::isfinite(min) || !std::isfinite(max) || !std::isfinite(inc))
    throw InputError(where + ": allele set bounds must be finite numbers");
  if (!(inc > 0)) throw InputError(where + ": allele set needs an increment > 0");
  if (max < min) throw InputError(where + ": allele set has max " + Format(max) + " < min " + Format(min));
  const double steps = (max - min) / inc;
  double last_step = std::floor(steps + kGridTolerance);
  if (steps > 1e15) throw InputError(where + ": allele set has too many values");
  double first_step = 0;
  if (proto.min_exclusive()) first_step = 1;
  // max is excluded only when it lies on the grid; otherwise the grid stops short of it.
  if (proto.max_exclusive() && std::fabs(steps - last_step) <= kGridTolerance) last_step -= 1;
  if (last_step < first_step) throw InputError(where + ": allele set " + set.ToString() + " is empty");
  set.first_ = min + first_step * inc;
  set.increment_ = inc;
  set.size_ = static_cast<std::uint64_t>(last_step - first_step) + 1;
  return set;
}

pb::AlleleSet AlleleSet::ToProto() const { return proto_; }

std::uint64_t AlleleSet::size() const { return size_; }

double AlleleSet::value(std::uint64_t index) const {
  if (!values_.empty()) return values_[index];
  // Computed from the index alone, the same way everywhere: no accumulated sums.
  return proto_.min() + static_cast<double>(index + (proto_.min_exclusive() ? 1 : 0)) * increment_;
}

std::optional<std::uint64_t> AlleleSet::IndexOf(double v) const {
  if (!std::isfinite(v)) return std::nullopt;
  if (!values_.empty()) {
    for (size_t i = 0; i < values_.size(); ++i)
      if (values_[i] == v) return i;
    return std::nullopt;
  }
  const double position = (v - first_) / increment_;
  const double nearest = std::round(position);
  if (std::fabs(position - nearest) > kGridTolerance) return std::nullopt;
  if (nearest < 0 || nearest >= static_cast<double>(size_)) return std::nullopt;
  return static_cast<std::uint64_t>(nearest);
}

std::string AlleleSet::ToString() const {
  std::ostringstream out;
  if (!values_.empty()) {
    out << "{";
    for (size_t i = 0; i < values_.size(); ++i) out << (i ? ", " : "") << values_[i];
    out << "}";
    return out.str();
  }
  out << (proto_.min_exclusive() ? "(" : "[") << proto_.min() << ".." << proto_.max()
      << (proto_.max_exclusive() ? ")" : "]") << " step " << proto_.increment();
  return out.str();
}

}  // namespace cgnp
