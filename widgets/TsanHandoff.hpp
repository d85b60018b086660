#pragma once

// Tells ThreadSanitizer about a happens-before edge that a Qt mechanism gives but TSan cannot
// see: Debian's Qt 6 is not built with -fsanitize=thread, so the mutex and atomics inside
// QCoreApplication::postEvent (queued signals, QMetaObject::invokeMethod) and QThread::wait()
// are invisible to it. The sending thread calls tsanRelease(p) right before it posts (emit of
// a queued signal, invokeMethod), the receiving thread calls tsanAcquire(p) first thing in the
// slot, on the same address p (the result object or the worker). Every use names the Qt
// mechanism that orders it. Without TSan (every normal build) both are empty inline functions.
// Only for orderings Qt really gives: a race with no such ordering is fixed, not annotated.
// A release before the post does not cover what the post itself writes (a queued signal's
// copied arguments, invokeMethod's functor, Qt's event) nor what Qt reads before the slot's
// first line; where TSan reported that, a "post gate" is used instead: a std::mutex held
// across the whole emit/invokeMethod and taken by the receiver before Qt reads the event
// (SolverController::event, SweepRunner.cpp).

#if defined(__SANITIZE_THREAD__)
#include <sanitizer/tsan_interface.h>
#endif

namespace payload::widgets {

inline void tsanRelease([[maybe_unused]] const void* p) {
#if defined(__SANITIZE_THREAD__)
  if (p) __tsan_release(const_cast<void*>(p));
#endif
}

inline void tsanAcquire([[maybe_unused]] const void* p) {
#if defined(__SANITIZE_THREAD__)
  if (p) __tsan_acquire(const_cast<void*>(p));
#endif
}

}  // namespace payload::widgets
