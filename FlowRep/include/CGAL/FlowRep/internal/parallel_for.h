// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_PARALLEL_FOR_H
#define CGAL_FLOWREP_INTERNAL_PARALLEL_FOR_H

/// \file internal/parallel_for.h
/// `parallel_for(n, threads, fn)`: fn(0) ... fn(n-1) on up to `threads`
/// threads (the calling one included), each index exactly once, in no
/// particular order; the first exception thrown is rethrown after all threads
/// have joined. Not part of the API.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

template <class Fn>
void parallel_for(std::size_t n, unsigned threads, const Fn& fn)
{
  const std::size_t workers = (std::min<std::size_t>)(threads == 0 ? 1 : threads, n);
  if(workers <= 1) {
    for(std::size_t i = 0; i < n; ++i)
      fn(i);
    return;
  }
  std::atomic<std::size_t> next(0);
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&]() {
    try {
      for(std::size_t i = next.fetch_add(1); i < n; i = next.fetch_add(1))
        fn(i);
    } catch(...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if(!error)
        error = std::current_exception();
      next.store(n); // the others stop at their next index
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  try {
    for(std::size_t t = 1; t < workers; ++t)
      pool.emplace_back(work);
  } catch(...) { // no thread could be started: the calling thread does it all
  }
  work();
  for(std::thread& t : pool)
    t.join();
  if(error)
    std::rethrow_exception(error);
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_PARALLEL_FOR_H
