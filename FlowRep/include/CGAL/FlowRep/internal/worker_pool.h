// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_WORKER_POOL_H
#define CGAL_FLOWREP_INTERNAL_WORKER_POOL_H

/// \file internal/worker_pool.h
/// `Worker_pool`: threads started once and reused by every `parallel_for()`
/// call, so that a call costs a wake-up, not a thread start (and the
/// thread_local scratch memory of the workers survives between calls).
/// Not part of the API.

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// The thread count of every parallel stage: `requested`, or all cores for 0
/// (`std::thread::hardware_concurrency()`, 2 if that is unknown).
inline unsigned resolve_thread_count(unsigned requested)
{
  if(requested > 0)
    return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw > 0 ? hw : 2u;
}

/*
  `threads - 1` worker threads plus the calling one. `parallel_for(n, fn)`
  calls fn(0) ... fn(n-1), each index exactly once, in no particular order,
  and returns when all calls have finished; the first exception thrown is
  rethrown then (the remaining indices are skipped). One `parallel_for()` at a
  time (the pool is not reentrant). If a worker cannot be started the pool
  simply has fewer.
*/
class Worker_pool
{
public:
  explicit Worker_pool(unsigned threads)
  {
    for(unsigned t = 1; t < threads; ++t) {
      try {
        m_workers.emplace_back([this] { work_loop(); });
      } catch(...) {
        break;
      }
    }
  }

  ~Worker_pool()
  {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_stop = true;
    }
    m_wake.notify_all();
    for(std::thread& t : m_workers)
      t.join();
  }

  Worker_pool(const Worker_pool&) = delete;
  Worker_pool& operator=(const Worker_pool&) = delete;

  /// Number of threads that run a `parallel_for()`, the calling one included.
  unsigned size() const { return unsigned(m_workers.size()) + 1; }

  template <class Fn>
  void parallel_for(std::size_t n, const Fn& fn)
  {
    if(m_workers.empty() || n < 2) {
      for(std::size_t i = 0; i < n; ++i)
        fn(i);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_task = [&fn](std::size_t i) { fn(i); };
      m_size = n;
      m_next.store(0);
      m_error = nullptr;
      m_open = true;
      ++m_generation;
    }
    m_wake.notify_all();
    run_indices();
    // all indices are taken: wait for the workers still running one, not for
    // those that have not woken up yet (they will find the call closed)
    std::unique_lock<std::mutex> lock(m_mutex);
    m_open = false;
    m_done.wait(lock, [this] { return m_active == 0; });
    m_task = nullptr;
    if(m_error)
      std::rethrow_exception(m_error);
  }

private:
  void run_indices()
  {
    try {
      for(std::size_t i = m_next.fetch_add(1); i < m_size; i = m_next.fetch_add(1))
        m_task(i);
    } catch(...) {
      std::lock_guard<std::mutex> lock(m_mutex);
      if(!m_error)
        m_error = std::current_exception();
      m_next.store(m_size); // the others stop at their next index
    }
  }

  void work_loop()
  {
    std::size_t seen = 0;
    for(;;) {
      {
        std::unique_lock<std::mutex> lock(m_mutex);
        m_wake.wait(lock, [&] { return m_stop || m_generation != seen; });
        if(m_stop)
          return;
        seen = m_generation;
        if(!m_open) // woke up after the call ended
          continue;
        ++m_active;
      }
      run_indices();
      bool last = false;
      {
        std::lock_guard<std::mutex> lock(m_mutex);
        last = --m_active == 0;
      }
      if(last)
        m_done.notify_one();
    }
  }

  std::vector<std::thread> m_workers;
  std::mutex m_mutex;
  std::condition_variable m_wake, m_done;
  std::function<void(std::size_t)> m_task; // set while a parallel_for() runs
  std::size_t m_size = 0;
  std::atomic<std::size_t> m_next{0};
  std::exception_ptr m_error;
  std::size_t m_active = 0;     // workers inside the current call
  std::size_t m_generation = 0; // one per parallel_for()
  bool m_open = false;          // a call is running and workers may join it
  bool m_stop = false;
};

// `fn(c)` for c in [0, n), in parallel chunks (each c independent).
template <class Fn>
void parallel_chunks(Worker_pool& pool, std::size_t n, const Fn& fn)
{
  const std::size_t chunk = 256;
  pool.parallel_for((n + chunk - 1) / chunk, [&](std::size_t k) {
    for(std::size_t c = k * chunk; c < (std::min)(n, (k + 1) * chunk); ++c)
      fn(c);
  });
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_WORKER_POOL_H
