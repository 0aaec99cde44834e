// Box2D's profiling timer, made free.
//
// b2World::Step times each of its phases with b2Timer (for b2Profile, which nothing here
// reads), and every b2Timer call reads the clock: on this platform's virtual clock that was
// 29% of a keeper evaluation's time (perf, 1000 shots). These definitions take the place of
// libbox2d's own (an executable's symbols come before a shared library's, and libbox2d calls
// its timer through the PLT), so the simulation no longer reads the clock at all. Physics
// results do not change: the profile is written, never read. b2Profile fields are 0.
#include <box2d/b2_timer.h>

b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}

void b2Timer::Reset() {}

float b2Timer::GetMilliseconds() const { return 0.0f; }
