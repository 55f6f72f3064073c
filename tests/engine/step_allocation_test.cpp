// A step allocates nothing once the run is going: every field, FFT buffer and work array is
// made when the simulation is built, so the millions of steps of a sweep never touch the heap.
// Counted through operator new, aligned or not (std::vector, std::string, std::map, make_unique:
// what C++ code allocates with); FFTW's buffers (fftw_malloc) are made at construction. The first
// allocations a step makes are named by their call stacks.
#include <execinfo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <new>
#include <string>

#include "scene/scene.hpp"
#include "scene/simulation.hpp"

// Under AddressSanitizer (the fuzz build) its own allocator stays in place and the tests skip.
#if defined(__SANITIZE_ADDRESS__)
#define AMOEBA_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AMOEBA_ASAN 1
#endif
#endif

namespace {

std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
constexpr int kStacks = 3;
void* stacks[kStacks][24];
int depths[kStacks];

void count_one() {
  if (!counting.load(std::memory_order_relaxed)) return;
  const long k = allocations.fetch_add(1);
  if (k < kStacks) depths[k] = backtrace(stacks[k], 24);
}

void* counted(std::size_t size) {
  count_one();
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}

void* counted_aligned(std::size_t size, std::align_val_t align) {
  count_one();
  const auto a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (std::max<std::size_t>(size, 1) + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}

}  // namespace

#ifndef AMOEBA_ASAN
void* operator new(std::size_t size) {
  return counted(size);
}
void* operator new[](std::size_t size) {
  return counted(size);
}
void* operator new(std::size_t size, std::align_val_t a) {
  return counted_aligned(size, a);
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return counted_aligned(size, a);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
#endif

namespace amoeba {
namespace {

std::string first_stacks() {
  std::string out;
  for (int k = 0; k < std::min<long>(allocations.load(), kStacks); ++k) {
    char** names = backtrace_symbols(stacks[k], depths[k]);  // malloc, not counted
    out += "allocation " + std::to_string(k + 1) + ":\n";
    for (int i = 1; i < depths[k] && names; ++i) out += std::string("  ") + names[i] + "\n";
    std::free(names);
  }
  return out;
}

struct Counted {
  long allocations = 0;
  long steps = 0;
};

// Steps `sim` to `t_end` through the policy's dt (as the runner does), counting allocations
// and steps from `t_count` on.
Counted allocations_while_stepping(Simulation& sim, double t_count, double t_end) {
  while (sim.state().t < t_count) sim.step(sim.next_dt(t_count));
  const long first = sim.state().step;
  allocations = 0;
  counting = true;
  while (sim.state().t < t_end) sim.step(sim.next_dt(t_end));
  counting = false;
  return {allocations.load(), sim.state().step - first};
}

// The README's motile point at `default`: every effect of a moving cell, IMEX with the
// sub-cycled cytosol, the Stokes flow, reinitialisation.
#ifdef AMOEBA_ASAN
#define SKIP_UNDER_ASAN() GTEST_SKIP() << "AddressSanitizer's allocator is not counted"
#else
#define SKIP_UNDER_ASAN() (void)0
#endif

TEST(StepAllocation, AMotileStepAtDefaultAllocatesNothing) {
  SKIP_UNDER_ASAN();
  const std::string dir = std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes";
  std::ifstream in(dir + "/motile.json");
  Simulation sim(load_scene(nlohmann::json::parse(in), dir));
  const Counted n = allocations_while_stepping(sim, 2.0, 20.0);
  EXPECT_EQ(n.allocations, 0) << first_stacks();
  EXPECT_GT(n.steps, 300) << "too few steps counted to mean anything";
}

// The other integrator and every other diffusion scheme a scene may choose.
TEST(StepAllocation, EveryOtherIntegratorAndDiffusionSchemeStepsWithoutAllocating) {
  SKIP_UNDER_ASAN();
  const std::string dir = std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes";
  for (const char* variant : {"forward_euler", "explicit", "stabilised", "implicit",
                              "implicit_cytosol", "legendre_cytosol"}) {
    SCOPED_TRACE(variant);
    std::ifstream in(dir + "/motile.json");
    nlohmann::json j = nlohmann::json::parse(in);
    if (std::string(variant) == "forward_euler")
      j["time"]["integrator"] = "forward_euler";
    else
      j["effects"]["diffusion"]["scheme"] = variant;
    // The FFT-filtered increment keeps masses positive only at smaller steps in this scene.
    if (std::string(variant) == "stabilised") j["effects"]["diffusion"]["dt_max"] = 0.002;
    Simulation sim(load_scene(j, dir));
    const Counted n = allocations_while_stepping(sim, 1.0, 5.0);
    EXPECT_EQ(n.allocations, 0) << first_stacks();
    EXPECT_GT(n.steps, 50);
  }
}

}  // namespace
}  // namespace amoeba
