// Controller::update must not touch the heap once constructed. This executable counts every
// heap allocation: operator new/delete are replaced, and so are the C functions malloc,
// calloc, realloc and aligned_alloc (Eigen allocates through std::malloc, which a replaced
// operator new never sees). Under AddressSanitizer, which owns those symbols, its allocator
// hook counts instead. The count is read around the update() calls only (gtest itself
// allocates freely outside that window).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <algorithm>
#include <random>

#include "sphereguard/runtime/controller.h"
#include "runtime/test_models.h"

// GCC cannot see that these new/delete replacements pair malloc with free consistently.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<long> g_allocations{0};
}

#if defined(__SANITIZE_ADDRESS__) || (defined(__has_feature) && __has_feature(address_sanitizer))
// From the sanitizer runtime (libasan exports it; GCC ships no header for it).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void countAllocation(const volatile void*, std::size_t) { g_allocations.fetch_add(1, std::memory_order_relaxed); }
void ignoreFree(const volatile void*) {}
const int kHooksInstalled = __sanitizer_install_malloc_and_free_hooks(countAllocation, ignoreFree);
}  // namespace
#else
// glibc's own entry points, under the names it exports for exactly this use.
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t count, std::size_t size);
extern "C" void* __libc_realloc(void* p, std::size_t size);
extern "C" void* __libc_memalign(std::size_t alignment, std::size_t size);
extern "C" void __libc_free(void* p);
extern "C" {
void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, size);
}
void free(void* p) { __libc_free(p); }
}
#endif

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t alignment) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t align = static_cast<std::size_t>(alignment);
  if (void* p = std::aligned_alloc(align, (size + align - 1) / align * align)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t alignment) { return operator new(size, alignment); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace sg::runtime {
namespace {

struct Counts {
  long allocations = 0;
  int ticks = 0;
  int repulsing = 0, guard_acted = 0, collisions = 0, invalid = 0;
};

Counts countAllocations(config::ControlModel source, int ticks) {
  Controller controller{ControllerModel(source)};
  Input input = controller.makeInput();
  Output output = controller.makeOutput();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Counts counts;
  for (int t = 0; t < ticks; ++t) {
    for (int a = 0; a < kArmCount; ++a) {
      input.arms[static_cast<size_t>(a)].q = test::randomConfiguration(controller.model().arm(a), rng);
      for (int k = 0; k < 6; ++k) input.arms[static_cast<size_t>(a)].twist[k] = 0.5 * unit(rng);
      if (t % 50 == 7) input.arms[static_cast<size_t>(a)].twist.setZero();  // at rest
    }
    if (t % 97 == 5) input.arms[kLeft].q[2] = std::nan("");               // invalid input
    const long before = g_allocations.load();
    controller.update(input, output);
    counts.allocations += g_allocations.load() - before;
    ++counts.ticks;
    counts.repulsing += output.status == Status::Repulsing;
    counts.guard_acted += output.diagnostics.guard_acted;
    counts.collisions += output.status == Status::PredictedCollision;
    counts.invalid += output.status == Status::InvalidInput;
  }
  return counts;
}

TEST(RuntimeAllocations, CounterSeesAllocations) {
  const long before = g_allocations.load();
  auto* probe = new std::vector<double>(100);
  delete probe;
  EXPECT_GE(g_allocations.load() - before, 2);
}

// The C allocation functions too (volatile: the calls must not be optimized away), and an
// Eigen matrix of dynamic size, which allocates through them.
TEST(RuntimeAllocations, CounterSeesCAllocations) {
  void* volatile block = nullptr;
  long before = g_allocations.load();
  block = std::malloc(64);
  EXPECT_GE(g_allocations.load() - before, 1);
  before = g_allocations.load();
  block = std::realloc(block, 4096);
  EXPECT_GE(g_allocations.load() - before, 1);
  std::free(block);
  before = g_allocations.load();
  block = std::calloc(8, 64);
  EXPECT_GE(g_allocations.load() - before, 1);
  std::free(block);
  before = g_allocations.load();
  {
    Eigen::MatrixXd matrix(20, 20);
    matrix.setZero();
    EXPECT_EQ(matrix.sum(), 0.0);
  }
  EXPECT_GE(g_allocations.load() - before, 1);
}

TEST(RuntimeAllocations, ZeroPerTickInPaperAndGuardedModes) {
  for (const auto mode : {config::ControllerMode::Paper, config::ControllerMode::Guarded}) {
    for (const bool options : {false, true}) {
      config::ControlModel source = test::makeTwoArmModel(10, mode);
      // Body pairs in paper mode too (unset, they are off there): the run should exercise them.
      source.controller.body_pairs = true;
      source.controller.nullspace = options;
      source.controller.all_active_pairs = options;
      source.controller.intra_arm_pairs = options;
      const Counts counts = countAllocations(source, 3000);
      EXPECT_EQ(counts.allocations, 0) << "mode " << static_cast<int>(mode) << " options " << options;
      // The run must really have exercised repulsion, collisions, invalid inputs and (guarded) the guard.
      EXPECT_GT(counts.repulsing, 100);
      EXPECT_GT(counts.collisions, 100);
      EXPECT_GT(counts.invalid, 10);
      if (mode == config::ControllerMode::Guarded) {
        EXPECT_GT(counts.guard_acted, 20);
      }
      std::printf("mode %d options %d: %ld allocations in %d ticks (repulsing %d, guard %d, collision %d)\n",
                  static_cast<int>(mode), options, counts.allocations, counts.ticks, counts.repulsing,
                  counts.guard_acted, counts.collisions);
    }
  }
}

// The stateful part (path recording, block detection, the retreat) on two sliders that cross
// and must yield.
TEST(RuntimeAllocations, ZeroPerTickWhileYielding) {
  Controller controller{ControllerModel(test::makeCrossingSlidersModel())};
  Input input = controller.makeInput();
  Output output = controller.makeOutput();
  std::array<double, 2> q{0.0, 0.0};
  long allocations = 0;
  int yielding = 0;
  for (int tick = 0; tick < 1000; ++tick) {
    for (int a = 0; a < 2; ++a) {
      input.arms[static_cast<size_t>(a)].q[0] = q[static_cast<size_t>(a)];
      input.arms[static_cast<size_t>(a)].twist.setZero();
      input.arms[static_cast<size_t>(a)].twist[a] = std::clamp(1.5 * (0.8 - q[static_cast<size_t>(a)]), -0.2, 0.2);
    }
    const long before = g_allocations.load();
    controller.update(input, output);
    allocations += g_allocations.load() - before;
    yielding += output.status == Status::Yielding;
    for (int a = 0; a < 2; ++a) q[static_cast<size_t>(a)] += controller.model().dt() * output.qdot[static_cast<size_t>(a)][0];
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(yielding, 10);
}

}  // namespace
}  // namespace sg::runtime
