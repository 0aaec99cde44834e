#ifndef CGNP_COORDINATOR_SPACE_RESERVE_H_
#define CGNP_COORDINATOR_SPACE_RESERVE_H_

#include <string>

namespace cgnp {

// Disk space set aside in the output folder when a run starts (a hidden file of 1 MiB), so
// that when the disk fills up mid-run, releasing it leaves room to write summary.json with
// status "failed". The file is removed when the reserve goes.
class SpaceReserve {
 public:
  // Reserves in folder `out`; when that fails (the disk is full already), holds nothing and
  // error() says why.
  explicit SpaceReserve(const std::string& out);
  ~SpaceReserve();
  SpaceReserve(const SpaceReserve&) = delete;
  SpaceReserve& operator=(const SpaceReserve&) = delete;

  // Frees the space for the last writes.
  void Release();
  const std::string& error() const { return error_; }

  static constexpr long kBytes = 1 << 20;

 private:
  std::string path_;
  std::string error_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_SPACE_RESERVE_H_
