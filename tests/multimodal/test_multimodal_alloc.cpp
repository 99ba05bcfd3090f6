// load() runs inside the integrator's right-hand side: it must not allocate.
// Counts global operator new calls around it (this file replaces the global
// allocation functions for the whole test program; the counter is harmless).

#include "ReferenceTank.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace slosh;
using namespace slosh::multimodal;

TEST_CASE("LoadDoesNotAllocate", "[multimodal]") {
  for (auto f : {Formulation::asymptotic, Formulation::exact}) {
    auto p = slosh_test::reference_tank(0.2, 11);
    p.formulation = f;
    p.damping_ratios.assign(11, 0.01);
    const MultimodalTank tank(p);
    TankLoad out;
    out.resize(tank.dof());
    std::vector<double> q(11, 0.01), v(11, 0.02);
    RollMotion m{0.0, 0.01, 0.0, 0.0};
    const long before = allocations.load();
    for (int k = 0; k < 10; ++k) tank.load(m, q.data(), v.data(), out);
    CHECK(allocations.load() - before == 0);
  }
}
