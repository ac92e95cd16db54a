// A tick performs zero heap allocations: counted through a replaced global operator new
// and interposed malloc/calloc/realloc (glibc's __libc_* entry points do the work).
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "support/fixtures.hpp"

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void __libc_free(void*);
}

namespace {
std::atomic<long> g_allocations{0};
}

extern "C" void* malloc(size_t n) {
  ++g_allocations;
  return __libc_malloc(n);
}
extern "C" void* calloc(size_t n, size_t s) {
  ++g_allocations;
  return __libc_calloc(n, s);
}
extern "C" void* realloc(void* p, size_t n) {
  ++g_allocations;
  return __libc_realloc(p, n);
}
extern "C" void free(void* p) { __libc_free(p); }

void* operator new(size_t n) {
  ++g_allocations;
  if (void* p = __libc_malloc(n)) return p;
  std::abort();  // built without exceptions, like the core
}
void* operator new[](size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, size_t) noexcept { __libc_free(p); }

using namespace tandem;

int main() {
  constexpr int N = 7;
  const plants::Gantry<N> robot;
  auto demo_tables = test::lineDemonstration(1000, 0.5, 0.3);
  const Demonstration& demo = demo_tables->demonstration();
  ControllerParams<N> params;
  ControllerState<N> state;
  ControllerModel<plants::Gantry<N>> model;
  if (!initialize(robot, params, demo, test::identityPlacement(demo), model, state).ok()) return 2;
  Measurement<N> m;
  Command<N> cmd;
  m.obstacle_count = 2;
  m.obstacles[0] = Obstacle{Vec3(0.2, 0.05, 0.0), 0.03, true};
  m.obstacles[1] = Obstacle{Vec3(0.4, -0.05, 0.0), 0.03, true};

  // Sanity: the counter sees allocations at all.
  const long before_probe = g_allocations.load();
  delete new int(1);
  std::free(std::malloc(8));
  if (g_allocations.load() - before_probe != 2) {
    std::printf("FAIL: the allocation counter does not count\n");
    return 1;
  }

  const long before = g_allocations.load();
  for (int k = 0; k < 5000; ++k) {
    m.counter = static_cast<std::uint32_t>(k + 1);
    m.q[0] = 0.1 * k / 5000.0;
    m.qdot[0] = 0.1;
    m.w_est[1] = (k / 500) % 2 ? 30.0 : 0.0;  // human pushes
    m.has_start_goal = k % 100 == 0;
    m.x_start = Vec3(0, 0, 0);
    m.x_goal = Vec3(0.5, 0.0, k % 200 == 0 ? 0.0 : 0.1);
    if (k == 3000) m.qdot[2] = NAN;  // the safe state and the recovery too
    if (k == 3001) m.qdot[2] = 0.0;
    tick(model, state, m, cmd);
  }
  const long count = g_allocations.load() - before;
  std::printf("%ld heap allocations in 5000 ticks\n", count);
  if (count != 0) {
    std::printf("FAIL: a tick allocates\n");
    return 1;
  }
  std::printf("OK\n");
  return 0;
}
