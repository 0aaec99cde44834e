#ifndef CGNP_CGNP_ALLELE_SET_H_
#define CGNP_CGNP_ALLELE_SET_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "proto/network.pb.h"

namespace cgnp {

// The values one gene may take, as GAlib's GARealAlleleSet: the grid min, min + increment,
// ..., not past max, with each end included unless it is exclusive; or an enumerated list.
// Every set is finite and ordered, so a value is also an index (0 .. size() - 1): the GA
// draws indices, hill climbing steps between neighbouring indices, and values are always
// computed the same way from an index (min + index * increment), so that a value decoded on
// one machine is bit-identical to the value drawn on another.
class AlleleSet {
 public:
  // The grid [min, max] in steps of `increment` (> 0).
  static AlleleSet Range(double min, double max, double increment, bool min_exclusive = false,
                         bool max_exclusive = false);
  // Exactly these values, in this order.
  static AlleleSet Enumerated(std::vector<double> values);
  // The integers first..last.
  static AlleleSet Integers(int first, int last);
  // From the file format; throws InputError ("<where>: ...") when it is empty or malformed.
  static AlleleSet FromProto(const pb::AlleleSet& proto, const std::string& where);
  pb::AlleleSet ToProto() const;

  std::uint64_t size() const;
  double value(std::uint64_t index) const;
  // The index of `value`, or nothing when it is not in the set. Grid values match within a
  // millionth of the increment, since text files carry decimal approximations.
  std::optional<std::uint64_t> IndexOf(double value) const;
  bool Contains(double value) const { return IndexOf(value).has_value(); }

  // "-1..1 step 0.001", "{0, 1}": for messages and descriptions.
  std::string ToString() const;

 private:
  AlleleSet() = default;

  std::vector<double> values_;   // enumerated, when not empty
  double first_ = 0;             // first grid value (min, or min + increment if exclusive)
  double increment_ = 0;
  std::uint64_t size_ = 0;
  pb::AlleleSet proto_;          // as given, for ToProto and ToString
};

}  // namespace cgnp

#endif  // CGNP_CGNP_ALLELE_SET_H_
