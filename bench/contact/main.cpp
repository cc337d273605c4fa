// Mortar integration and contact search time against the number of surface segments.
// Usage: bench_contact
#include <chrono>
#include <cmath>
#include <cstdio>

#include "base/cli.hpp"
#include "contact_broker/mortar.hpp"
#include "contact_broker/search.hpp"

using namespace asperity::contact;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  if (asperity::answered_help_or_version(argc, argv, "bench_contact", "usage: bench_contact\n  times the dual mortar coupling and the contact search (bench/README.md)\n")) return 0;
  std::printf(
      "dual mortar coupling of two wavy surfaces (slave n segments, master 1.3 n; gap and\n"
      "waviness below a segment length, search distance 2 segment lengths)\n");
  std::printf("%10s %14s %14s %14s %12s\n", "segments", "search ms", "mortar ms", "us/segment", "M entries");
  for (int n : {100, 1000, 10000, 100000}) {
    Surface slave, master;
    const int m = int(1.3 * n);
    for (int i = 0; i <= n; ++i) {
      double x = 1.0 - double(i) / n;  // lower body's top: walked right to left
      slave.x.emplace_back(x, 0.2 / n * std::sin(20 * x));
    }
    for (int i = 0; i < n; ++i) slave.segments.push_back({i, i + 1});
    for (int i = 0; i <= m; ++i) {
      double x = -0.05 + 1.1 * double(i) / m;
      master.x.emplace_back(x, 0.6 / n + 0.2 / n * std::cos(17 * x));
    }
    for (int i = 0; i < m; ++i) master.segments.push_back({i, i + 1});
    auto t0 = Clock::now();
    SegmentTree tree(master.x, master.segments);
    std::vector<int> found;
    for (const auto& s : slave.segments) {
      Box b;
      b.add(slave.x[size_t(s[0])]);
      b.add(slave.x[size_t(s[1])]);
      b.inflate(2.0 / n);  // a search distance of a few segment lengths
      tree.query(b, found);
    }
    double search = std::chrono::duration<double>(Clock::now() - t0).count();
    t0 = Clock::now();
    MortarCoupling mc = mortar_coupling(slave, master, 2.0 / n);
    double mortar = std::chrono::duration<double>(Clock::now() - t0).count();
    size_t pairs = 0;
    for (const auto& row : mc.M) pairs += row.size();
    std::printf("%10d %14.3f %14.3f %14.3f %12zu\n", n, 1e3 * search, 1e3 * mortar, 1e6 * mortar / n, pairs);
  }
  return 0;
}
