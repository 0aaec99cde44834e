#ifndef CGNP_WORKER_SCENARIOS_RESOLVER_H_
#define CGNP_WORKER_SCENARIOS_RESOLVER_H_

#include <cmath>
#include <sstream>
#include <string>

#include "util/input_error.h"

namespace cgnp {

// Resolves a scenario's fields one by one: a field left unset takes its default, then its
// range is checked. Every scenario type resolves its own message with it (ScenarioType's
// `resolve`), so that messages name the file and the field the same way everywhere.
class Resolver {
 public:
  explicit Resolver(std::string file) : file_(std::move(file)) {}

  // For a field whose 0 is not a valid value: sets (m.*get)() to `fallback` when it is 0;
  // throws InputError ("file: where: value is out of range [lo, hi]") when it is then
  // outside [lo, hi].
  template <typename Message, typename T>
  void Resolve(Message& m, T (Message::*get)() const, void (Message::*set)(T), const std::string& where,
               T fallback, T lo, T hi) const {
    const T given = (m.*get)();
    (m.*set)(Checked(given == T{} ? fallback : given, given, where, lo, hi));
  }

  // For an `optional` field, whose 0 is a valid value: `fallback` only when it is unset.
  template <typename Message, typename T>
  void Resolve(Message& m, bool (Message::*has)() const, T (Message::*get)() const, void (Message::*set)(T),
               const std::string& where, T fallback, T lo, T hi) const {
    const T given = (m.*get)();
    (m.*set)(Checked((m.*has)() ? given : fallback, given, where, lo, hi));
  }

  const std::string& file() const { return file_; }

 private:
  // `v` when it is finite and in [lo, hi]; otherwise throws, naming the value as given.
  template <typename T>
  T Checked(T v, T given, const std::string& where, T lo, T hi) const {
    if (!std::isfinite(static_cast<double>(v)) || v < lo || v > hi) {
      std::ostringstream msg;
      msg << file_ << ": " << where << ": " << given << " is out of range [" << lo << ", " << hi << "]";
      throw InputError(msg.str());
    }
    return v;
  }

  std::string file_;
};

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_RESOLVER_H_
