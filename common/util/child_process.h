#ifndef CGNP_UTIL_CHILD_PROCESS_H_
#define CGNP_UTIL_CHILD_PROCESS_H_

// Starting and ending child processes: local workers, Graphviz, benchmark and test
// processes all start here, so that redirections, process groups and the end of a child
// are handled one way.
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace cgnp {

// Where a child's standard streams go and what it is tied to.
struct ChildOptions {
  std::string stdin_path = "/dev/null";
  std::string stdout_path = {};            // "" : inherited from this process
  std::string stderr_path = {};            // "" : inherited; kSameAsStdout: joined to stdout (2>&1)
  bool append = false;                     // open the output files for appending, else truncate
  std::optional<pid_t> process_group = {}; // 0: a new group led by the child; > 0: join that
                                           // group; none: this process's group
  bool die_with_parent = false;            // SIGTERM when this process dies (PR_SET_PDEATHSIG)
};
inline const std::string kSameAsStdout = "&1";

// One child process, started by the constructor (fork, then exec of argv[0] with PATH not
// searched). A child that could not be started (no such program, a file that would not
// open) is an error of the constructor, never an exit status: std::system_error names the
// program and the reason. The object owns the child: when it goes, a child still running
// is killed (SIGCONT then SIGKILL, to its whole group when it leads one) and reaped, so
// nothing outlives its owner by accident.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options = {});
  ~ChildProcess();
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }

  // Whether it still runs (reaps it once it has ended).
  bool Running();
  // Waits for the end: the exit status, or 128 + the signal that ended it.
  int Wait();
  // As Wait, giving up at `deadline` (nothing: still running).
  std::optional<int> WaitUntil(std::chrono::steady_clock::time_point deadline);

  // Sends `signal` to the child, or to its group when it leads one.
  void Signal(int signal) const;
  // SIGTERM, then SIGKILL if it has not ended by `deadline`; reaps it. Returns the status.
  int Stop(std::chrono::steady_clock::time_point deadline);
  // SIGCONT and SIGKILL (a stopped child gets the kill too); reaps it.
  void Kill();

 private:
  int Status() const;

  pid_t pid_ = -1;
  bool leads_group_ = false;
  bool reaped_ = false;
  int wait_status_ = 0;
};

}  // namespace cgnp

#endif  // CGNP_UTIL_CHILD_PROCESS_H_
