// Coupling costs: round trip of a data exchange between two processes over ZeroMQ on loopback
// (protobuf encoding and checked decoding included), and the time of one IQN-ILS update.
// Usage: bench_coupling
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "base/cli.hpp"
#include "coupling_lib/core/acceleration.hpp"
#include "coupling_lib/core/codec.hpp"
#include "coupling_lib/core/transport.hpp"

using namespace asperity::coupling;
namespace wire = asperity::wire;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  if (asperity::answered_help_or_version(argc, argv, "bench_coupling", "usage: bench_coupling\n  times the coupling exchange between two processes (bench/README.md)\n")) return 0;
  // Exchange round trips: the child echoes every message back on its own connection.
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) return 1;
  int back_fd[2];
  if (pipe(back_fd) != 0) return 1;
  pid_t child = fork();
  if (child == 0) {
    auto t = make_zmq_transport("echo");
    std::string ep = t->endpoint();
    (void)!write(pipe_fd[1], ep.c_str(), ep.size() + 1);
    char buf[256] = {0};
    (void)!read(back_fd[0], buf, sizeof buf - 1);
    t->connect("bench", buf);
    std::string sender, bytes;
    while (t->receive(sender, bytes, 20000)) {
      wire::Envelope m = decode(bytes, sender, "bench");
      if (m.has_goodbye()) break;
      m.set_sender("echo");
      t->send("bench", encode(m));
    }
    _exit(0);
  }
  char buf[256] = {0};
  (void)!read(pipe_fd[0], buf, sizeof buf - 1);
  auto t = make_zmq_transport("bench");
  t->connect("echo", buf);
  std::string mine = t->endpoint();
  (void)!write(back_fd[1], mine.c_str(), mine.size() + 1);
  std::printf("exchange round trip between two processes (ZeroMQ over loopback TCP, protobuf):\n");
  std::printf("%12s %12s %12s %14s\n", "doubles", "median ms", "min ms", "MB/s (2 ways)");
  for (int n : {100, 1000, 10000, 100000, 1000000}) {
    wire::Envelope m;
    m.set_sender("bench");
    m.set_run_id("bench");
    wire::DataField* f = m.mutable_data()->add_fields();
    f->set_name("force");
    std::vector<double> values(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) values[size_t(i)] = 0.001 * i;
    set_values(*f, values.data(), values.size());
    const int reps = n >= 1000000 ? 10 : n >= 100000 ? 30 : 200;
    std::vector<double> times;
    for (int r = 0; r < reps + 3; ++r) {
      auto t0 = Clock::now();
      t->send("echo", encode(m));
      std::string sender, bytes;
      if (!t->receive(sender, bytes, 20000)) return 1;
      wire::Envelope back = decode(bytes, sender, "bench");
      if (value_count(back.data().fields(0)) != size_t(n)) return 1;
      copy_values(back.data().fields(0), values.data());
      if (r >= 3) times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    std::sort(times.begin(), times.end());
    double med = times[times.size() / 2];
    std::printf("%12d %12.4f %12.4f %14.1f\n", n, 1e3 * med, 1e3 * times.front(), 2 * 8.0 * n / med / 1e6);
  }
  wire::Envelope bye;
  bye.set_sender("bench");
  bye.set_run_id("bench");
  bye.mutable_goodbye();
  t->send("echo", encode(bye));
  waitpid(child, nullptr, 0);

  std::printf("\nIQN-ILS update (insert a secant column, QR2 filter, least squares, new iterate):\n");
  std::printf("%12s %8s %12s\n", "values", "columns", "ms/update");
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  for (int n : {1000, 10000, 100000})
    for (int cols : {10, 50, 100}) {
      IqnIls q(0.1, 1000, 1e-12, cols);
      q.start_window(0);
      Eigen::VectorXd x(n), h(n);
      for (int i = 0; i < n; ++i) x[i] = g(rng);
      for (int k = 0; k <= cols; ++k) {  // fill the history first
        for (int i = 0; i < n; ++i) h[i] = x[i] + g(rng);
        x = q.next(x, h);
      }
      const int reps = 10;
      auto t0 = Clock::now();
      for (int k = 0; k < reps; ++k) {
        for (int i = 0; i < n; ++i) h[i] = x[i] + g(rng);
        x = q.next(x, h);
      }
      double dt = std::chrono::duration<double>(Clock::now() - t0).count() / reps;
      std::printf("%12d %8d %12.3f\n", n, q.columns(), 1e3 * dt);
    }
  return 0;
}
