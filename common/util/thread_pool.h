#ifndef CGNP_UTIL_THREAD_POOL_H_
#define CGNP_UTIL_THREAD_POOL_H_

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace cgnp {

// A fixed set of threads running submitted jobs in submission order. The destructor
// finishes the jobs already submitted, then joins.
class ThreadPool {
 public:
  // Throws std::runtime_error ("cannot start thread 7 of 100000: Resource temporarily
  // unavailable") when the system refuses a thread, after stopping the ones started.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  void Submit(std::function<void()> job);
  // Blocks until every job submitted so far has finished.
  void Wait();

  int size() const { return static_cast<int>(threads_.size()); }

 private:
  void Work();
  void StopAndJoin();

  std::mutex mutex_;
  std::condition_variable work_available_;
  std::condition_variable idle_;
  std::deque<std::function<void()>> jobs_;
  int running_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

// The cores this process may run on: its CPU affinity, and a container's CPU quota
// (cgroup v2 cpu.max, or v1 cfs_quota/period) when that is smaller. At least 1.
int UsableCores();

// A --threads flag's value: `threads` when set (> 0), else UsableCores().
int ThreadsOrUsableCores(int threads);

}  // namespace cgnp

#endif  // CGNP_UTIL_THREAD_POOL_H_
