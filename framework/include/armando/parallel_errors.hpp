// Exceptions out of OpenMP loops.
//
// An exception that leaves an OpenMP region ends the process in std::terminate: no message,
// no log, no checkpoint. Every parallel loop whose body can throw (anything that calls a
// plugin, an EOS, a check) wraps the body in capture() and calls rethrow() after the region:
//
//   ParallelErrors errors;
//   #pragma omp parallel for
//   for (std::size_t i = 0; i < n; ++i)
//     errors.capture(i, [&] { work(i); });
//   errors.rethrow();
//
// The exception kept is the one of the lowest iteration index, so the failure reported is
// the same whatever the thread count; iterations above a failed one are skipped (they cannot
// change which failure is reported). The cost without a failure is one relaxed atomic load
// per iteration.
#pragma once

#include <atomic>
#include <cstddef>
#include <exception>
#include <limits>
#include <mutex>

#include "armando/error.hpp"

namespace armando {

class ParallelErrors {
 public:
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

  template <class Body>
  void capture(std::size_t index, Body&& body) noexcept {
    if (index > first_.load(std::memory_order_relaxed)) return;
    try {
      body();
    } catch (...) {
      record(index, std::current_exception());
    }
  }

  bool failed() const { return first_.load(std::memory_order_relaxed) != none; }
  // The iteration index of the failure kept (none without one).
  std::size_t index() const { return first_.load(std::memory_order_relaxed); }

  // After the parallel region: throw the kept exception, if any. One object per loop.
  void rethrow() const {
    if (failed()) std::rethrow_exception(error_);
  }

 private:
  void record(std::size_t index, std::exception_ptr e) noexcept {
    std::lock_guard<std::mutex> lock(mutex_);
    if (index < first_.load(std::memory_order_relaxed)) {
      error_ = std::move(e);
      first_.store(index, std::memory_order_relaxed);
    }
  }

  std::atomic<std::size_t> first_{none};
  std::mutex mutex_;
  std::exception_ptr error_;
};

// After a loop over particles: a failure that does not name its particle (a RunError from a
// term, say) is rethrown as a ParticleError at the index of the iteration that failed.
inline void rethrow_naming_particle(const ParallelErrors& errors) {
  if (!errors.failed()) return;
  try {
    errors.rethrow();
  } catch (const ParticleError&) {
    throw;
  } catch (const RunError& e) {
    throw ParticleError(errors.index(), "", e.what());
  }
}

}  // namespace armando
