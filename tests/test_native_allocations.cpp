// The native engine's hot loop allocates nothing (issue 17, item 5): after
// the first hop, a hop on the native engine makes no heap allocation. The
// test binary's global operator new is replaced by one that counts while
// counting is on; a run of many hops reads the count at the apex of its
// second hop and at its last apex, and the two must be equal. The scenarios
// are the benchmark's: [P1] Fig. 6 (TSLIP) and the Fig. 11 base (XTSLIP),
// VPPC-FP with dead-beat height control.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include "scenario/scenario.h"
#include "sim/hopper.h"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace vppsim {
namespace {

// Allocations between the apex of hop 2 and the apex of the last hop.
long allocationsAfterTheFirstHop(const std::string& file, int hops) {
  const Scenario sc = readScenarioFile(std::string(VPPSIM_SCENARIO_DIR) + "/" + file);
  Hopper hopper(sc.model, ControlSelection(sc.control.begin(), sc.control.end()));
  RunSettings rs;
  static_cast<RunLimits&>(rs) = sc.simulate;
  rs.engine = Engine::Native;
  rs.hops = hops;
  rs.max_time = 1e3;
  long at_second = -1, at_last = -1;
  rs.on_apex = [&](const ApexRecord& apex) {
    if (apex.hop == 2) at_second = allocations.load();
    if (apex.hop == hops) at_last = allocations.load();
  };
  counting = true;
  const RunResult r = hopper.run(sc.initial, rs);
  counting = false;
  EXPECT_EQ(r.outcome, Outcome::Completed) << r.reason;
  std::printf("[NativeAllocations] %s: %ld allocations between the apexes of hop 2 and hop %d\n",
              file.c_str(), at_last - at_second, hops);
  EXPECT_GE(at_second, 0);
  return at_last - at_second;
}

TEST(NativeAllocations, TslipHopsAllocateNothingAfterTheFirst) {
  EXPECT_EQ(allocationsAfterTheFirstHop("tslip-fig6-vppc-fp.xml", 40), 0);
}

TEST(NativeAllocations, XtslipHopsAllocateNothingAfterTheFirst) {
  EXPECT_EQ(allocationsAfterTheFirstHop("xtslip-fig11-compare.xml", 40), 0);
}

// The counter counts: a vector that grows allocates.
TEST(NativeAllocations, TheCounterSeesAnAllocation) {
  counting = true;
  const long before = allocations.load();
  std::vector<double>* v = new std::vector<double>(100);
  const long after = allocations.load();
  counting = false;
  delete v;
  EXPECT_GE(after - before, 2);
}

}  // namespace
}  // namespace vppsim
