// pthread_mutex_clocklock for ThreadSanitizer builds (linked into every executable of a
// CURVETRACK_SANITIZE=thread build; CMakeLists.txt).
//
// Fast DDS and libstdc++'s timed mutexes lock with pthread_mutex_clocklock (glibc 2.30+), which
// GCC 12's TSan runtime does not intercept: TSan then never sees those mutexes locked and reports
// every unlock as "unlock of an unlocked mutex", and lock orders and happens-before edges through
// them go wrong. This definition interposes glibc's (the executable comes first in symbol lookup)
// and forwards to pthread_mutex_timedlock, which TSan does intercept, with the deadline moved to
// CLOCK_REALTIME. Only for sanitizer builds: a jump of the wall clock would shift the deadline.
#include <pthread.h>
#include <time.h>

#include <cerrno>

extern "C" int pthread_mutex_clocklock(pthread_mutex_t* mutex, clockid_t clock, const struct timespec* abstime) noexcept
{
  if (clock == CLOCK_REALTIME) return pthread_mutex_timedlock(mutex, abstime);
  if (clock != CLOCK_MONOTONIC) return EINVAL;
  timespec now_clock{}, now_real{};
  clock_gettime(clock, &now_clock);
  clock_gettime(CLOCK_REALTIME, &now_real);
  long long ns = (static_cast<long long>(abstime->tv_sec) - now_clock.tv_sec) * 1000000000LL +
                 (abstime->tv_nsec - now_clock.tv_nsec) + now_real.tv_nsec;
  timespec deadline{};
  deadline.tv_sec = now_real.tv_sec + static_cast<time_t>(ns / 1000000000LL);
  ns %= 1000000000LL;
  if (ns < 0) {
    ns += 1000000000LL;
    deadline.tv_sec -= 1;
  }
  deadline.tv_nsec = static_cast<long>(ns);
  return pthread_mutex_timedlock(mutex, &deadline);
}
