// Coupled toys in one process (one thread per participant, in-process transport): every scheme
// reaches the monolithic solution, and wrong use is reported clearly.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <thread>

#include "coupling_lib/core/errors.hpp"
#include "coupling_lib/examples/membranes.hpp"

using namespace asperity::coupling;
using namespace asperity::coupling::toy;

namespace {
int run_counter = 0;

struct ChainRun {
  std::vector<PatchResult> results;
  std::vector<ParticipantReport> reports;
  std::vector<std::string> errors;
};

ChainRun run_chain(const std::vector<PatchSpec>& chain, const CouplingConfig& cfg) {
  ChainRun out;
  const int n = int(chain.size());
  out.results.resize(size_t(n));
  out.reports.resize(size_t(n));
  out.errors.resize(size_t(n));
  ParticipantOptions o;
  o.in_process = true;
  o.run_id = "inproc-" + std::to_string(++run_counter);
  std::vector<std::thread> threads;
  for (int k = 0; k < n; ++k)
    threads.emplace_back([&, k] {
      try {
        Participant p(cfg.participants[size_t(k)], cfg, o);
        out.results[size_t(k)] = run_membrane_participant(k, chain, p);
        out.reports[size_t(k)] = p.report();
      } catch (const std::exception& e) {
        out.errors[size_t(k)] = e.what();
      }
    });
  for (auto& t : threads) t.join();
  return out;
}

CouplingConfig chain_config(int patches, SchemeKind scheme, double tol,
                            AccelerationConfig::Kind accel = AccelerationConfig::Kind::iqn_ils) {
  CouplingConfig c = membrane_chain_config(patches);
  c.scheme = scheme;
  c.first = "patch0";
  c.window_size = 0.25;
  c.end_time = 1.0;
  c.max_iterations = 100;
  c.acceleration.kind = accel;
  c.acceleration.initial_relaxation = 0.5;
  // The quasi-Newton bound n + 2 holds for exact secants; the QR2 filter may only drop columns
  // that are dependent to round-off here (a looser filter trades iterations for robustness).
  c.acceleration.filter = 1e-12;
  for (const auto& d : c.data) c.convergence.push_back({d.name, tol, std::nullopt});
  return c;
}

double interface_error(const ChainRun& r, const std::vector<PatchSpec>& chain) {
  auto exact = monolithic_interfaces(chain, 1.0);
  double e = 0;
  for (const auto& pr : r.results)
    for (const auto& [k, d] : pr.interfaces) e = std::max(e, (d - exact[size_t(k)]).norm() / exact[size_t(k)].norm());
  return e;
}
}  // namespace

TEST(CoupledToys, SerialImplicitIqnMatchesMonolithicWithinInterfaceSizePlusTwo) {
  auto chain = default_chain(2, 5);
  auto r = run_chain(chain, chain_config(2, SchemeKind::serial_implicit, 1e-10));
  for (const auto& e : r.errors) ASSERT_EQ(e, "");
  EXPECT_LT(interface_error(r, chain), 1e-8);
  // Linear problem, 5 interface unknowns accelerated: at most 5 + 2 iterations per window.
  for (int its : r.reports[0].iterations) EXPECT_LE(its, 5 + 2);
  EXPECT_EQ(r.reports[0].windows, 4);
  EXPECT_EQ(r.reports[0].iterations, r.reports[1].iterations);
}

TEST(CoupledToys, DifferenceToMonolithicShrinksWithTheTolerance) {
  auto chain = default_chain(2, 5);
  double previous = 1;
  for (double tol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    auto r = run_chain(chain, chain_config(2, SchemeKind::serial_implicit, tol, AccelerationConfig::Kind::aitken));
    for (const auto& e : r.errors) ASSERT_EQ(e, "");
    double err = interface_error(r, chain);
    EXPECT_LT(err, 100 * tol) << "tol " << tol;
    EXPECT_LT(err, previous) << "tol " << tol;
    previous = err;
  }
}

TEST(CoupledToys, ParallelImplicitAndThreeParticipantMultiCoupling) {
  for (int patches : {2, 3}) {
    auto chain = default_chain(patches, 4);
    auto r = run_chain(chain, chain_config(patches, SchemeKind::parallel_implicit, 1e-10));
    for (const auto& e : r.errors) ASSERT_EQ(e, "") << patches << " patches";
    EXPECT_LT(interface_error(r, chain), 1e-8) << patches << " patches";
    // All exchanged data are accelerated together: 2 data per interface x 4 values.
    const int unknowns = 2 * 4 * (patches - 1);
    for (int its : r.reports[0].iterations) EXPECT_LE(its, unknowns + 2);
  }
}

TEST(CoupledToys, MaxIterationsIsAFailureForEveryParticipant) {
  auto chain = default_chain(2, 5);
  auto c = chain_config(2, SchemeKind::serial_implicit, 1e-12, AccelerationConfig::Kind::constant);
  c.max_iterations = 3;
  auto r = run_chain(chain, c);
  for (const auto& e : r.errors) {
    EXPECT_NE(e.find("not converged after max_iterations = 3"), std::string::npos) << e;
    EXPECT_NE(e.find("window 1"), std::string::npos) << e;
  }
  c.allow_unconverged = true;
  r = run_chain(chain, c);
  for (const auto& e : r.errors) EXPECT_EQ(e, "");
  EXPECT_EQ(r.reports[0].iterations, (std::vector<int>{3, 3, 3, 3}));
}

TEST(CoupledToys, ExplicitSchemesExchangeOncePerWindow) {
  auto chain = default_chain(2, 3);
  for (SchemeKind s : {SchemeKind::serial_explicit, SchemeKind::parallel_explicit}) {
    auto c = chain_config(2, s, 1e-6);
    c.convergence.clear();
    auto r = run_chain(chain, c);
    for (const auto& e : r.errors) ASSERT_EQ(e, "") << to_string(s);
    EXPECT_EQ(r.reports[1].iterations, (std::vector<int>{1, 1, 1, 1})) << to_string(s);
  }
}

TEST(CouplingConfigErrors, NamesWhatToFix) {
  auto message = [](CouplingConfig c) {
    try {
      c.validate();
    } catch (const CouplingError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CouplingConfig c = chain_config(2, SchemeKind::serial_implicit, 1e-6);
  EXPECT_EQ(message(c), "no error");
  CouplingConfig bad = c;
  bad.first = "patch9";
  EXPECT_NE(message(bad).find("first 'patch9' is not a participant"), std::string::npos);
  bad = c;
  bad.data[0].readers = {"patch0"};  // read back by its writer: fine in implicit schemes ...
  EXPECT_EQ(message(bad), "no error");
  bad.scheme = SchemeKind::serial_explicit;  // ... meaningless in explicit ones
  bad.convergence.clear();
  EXPECT_NE(message(bad).find("is read only by its writer"), std::string::npos);
  bad = membrane_chain_config(3);
  bad.scheme = SchemeKind::serial_implicit;
  bad.first = "patch0";
  EXPECT_NE(message(bad).find("couples exactly two participants"), std::string::npos);
  bad = c;
  bad.convergence.clear();
  EXPECT_NE(message(bad).find("needs convergence measures"), std::string::npos);
  EXPECT_THROW(Participant("fluid", c, {"x", true}), CouplingError);
}

namespace {
// Two scalar participants on a one-node mesh: a = 0.5 b + 1 (first), b = 2 - 0.8 a (controller).
CouplingConfig scalar_config() {
  CouplingConfig c;
  c.participants = {"a", "b"};
  c.scheme = SchemeKind::serial_implicit;
  c.first = "a";
  c.window_size = 0.5;
  c.end_time = 1.0;
  c.max_iterations = 30;
  c.meshes = {{"point", "a", 1}};
  c.data = {{"x", "point", 1, "a", {"b"}}, {"y", "point", 1, "b", {"a"}}};
  c.convergence = {{"x", 1e-12, std::nullopt}, {"y", 1e-12, std::nullopt}};
  c.acceleration.kind = AccelerationConfig::Kind::iqn_ils;
  return c;
}

struct ScalarRun {
  std::string error_a, error_b;
  ParticipantReport report_a, report_b;
  int steps_a = 0;
};

// `hook(participant, window, iteration, value)` may alter the written value or call the API.
ScalarRun run_scalar(const CouplingConfig& c, double a_dt_fraction,
                     std::function<double(Participant&, double)> hook_a = nullptr,
                     std::function<void(Participant&)> hook_b = nullptr) {
  ScalarRun out;
  ParticipantOptions o;
  o.in_process = true;
  o.run_id = "scalar-" + std::to_string(++run_counter);
  std::thread tb([&] {
    try {
      Participant p("b", c, o);
      p.initialize();
      double x = 0, y;
      while (p.is_coupling_ongoing()) {
        p.read_data("point", "x", std::span<double>(&x, 1));
        y = 2 - 0.8 * x;
        p.write_data("point", "y", std::span<const double>(&y, 1));
        if (hook_b) hook_b(p);
        p.advance(p.max_time_step_size());
      }
      p.finalize();
      out.report_b = p.report();
    } catch (const std::exception& e) {
      out.error_b = e.what();
    }
  });
  try {
    Participant p("a", c, o);
    double point = 0;
    p.set_mesh("point", std::span<const double>(&point, 1));
    p.initialize();
    double y = 0, x;
    while (p.is_coupling_ongoing()) {
      // Sub-steps: only the last write of the window is exchanged.
      double dt = std::min(a_dt_fraction * c.window_size, p.max_time_step_size());
      p.read_data("point", "y", std::span<double>(&y, 1));
      x = 0.5 * y + 1 + p.time();  // time-dependent: every window needs iterations
      if (hook_a) x = hook_a(p, x);
      p.write_data("point", "x", std::span<const double>(&x, 1));
      p.advance(dt);
      ++out.steps_a;
    }
    p.finalize();
    out.report_a = p.report();
  } catch (const std::exception& e) {
    out.error_a = e.what();
  }
  tb.join();
  return out;
}
}  // namespace

TEST(CouplingApi, SubcyclingInsideAWindow) {
  // a takes 4 steps per window; exchanges happen only at window ends.
  auto r = run_scalar(scalar_config(), 0.25);
  ASSERT_EQ(r.error_a, "");
  ASSERT_EQ(r.error_b, "");
  EXPECT_EQ(r.report_a.windows, 2);
  int iterations = r.report_a.iterations_total;
  EXPECT_EQ(r.steps_a, 4 * iterations);
}

TEST(CouplingApi, NotANumberIsReportedWithDataWindowAndIteration) {
  auto r = run_scalar(scalar_config(), 1.0, [](Participant& p, double x) {
    return p.window() == 1 && p.iteration() == 1 ? std::nan("") : x;
  });
  for (const auto& e : {r.error_a, r.error_b}) {
    EXPECT_NE(e.find("data 'x' written by 'a' contains NaN or Inf in window 2"), std::string::npos) << e;
    EXPECT_NE(e.find("iteration 2"), std::string::npos) << e;
  }
}

TEST(CouplingApi, WindowCutbackRestartsTheWindowSmaller) {
  bool asked = false;
  auto r = run_scalar(scalar_config(), 1.0, [&](Participant& p, double x) {
    if (!asked && p.window() == 0 && p.iteration() == 1) {
      p.request_window_cutback(0.5, "too much change");
      asked = true;
    }
    return x;
  });
  ASSERT_EQ(r.error_a, "");
  ASSERT_EQ(r.error_b, "");
  // The first window was redone as 0.25; then 0.5 windows until t = 1: 0.25, 0.5, 0.25.
  EXPECT_EQ(r.report_a.windows, 3);
  ASSERT_FALSE(r.report_b.records.empty());
  EXPECT_DOUBLE_EQ(r.report_b.records[0].size, 0.25);
  EXPECT_EQ(r.report_b.records[0].cutbacks, 1);
}

TEST(CouplingApi, AWindowNotConvergedInMaxIterationsIsCutBackWhenAsked) {
  // a's output jitters while the windows have their full size (a map the iteration cannot
  // converge on, like a force that jumps with the interface): with cutback_on_max_iterations the
  // window is redone at half size, where a is smooth; without, the run stops with the reason; with
  // no cut-back left, the reason says so.
  auto jitter = [](Participant& p, double x) {
    return p.max_time_step_size() > 0.3 ? x + 1e-3 * ((p.iteration() % 2) ? 1 : -1) : x;
  };
  CouplingConfig c = scalar_config();
  c.max_iterations = 8;
  c.cutback_on_max_iterations = true;
  auto r = run_scalar(c, 1.0, jitter);
  ASSERT_EQ(r.error_a, "");
  ASSERT_EQ(r.error_b, "");
  ASSERT_FALSE(r.report_b.records.empty());
  EXPECT_DOUBLE_EQ(r.report_b.records[0].size, 0.25);
  EXPECT_EQ(r.report_b.records[0].cutbacks, 1);
  EXPECT_TRUE(r.report_b.records[0].converged);

  c.cutback_on_max_iterations = false;
  auto stopped = run_scalar(c, 1.0, jitter);
  EXPECT_NE(stopped.error_a.find("window 1 (t = 0), iteration 8: not converged after max_iterations = 8"),
            std::string::npos)
      << stopped.error_a;

  c.cutback_on_max_iterations = true;
  c.max_cutbacks = 0;
  auto exhausted = run_scalar(c, 1.0, jitter);
  EXPECT_NE(exhausted.error_a.find("no cut-back left (max_cutbacks = 0)"), std::string::npos) << exhausted.error_a;
}

TEST(CouplingApi, ACutbackRequestWinsOverNotANumber) {
  // A participant that could not solve asks for a cut-back and writes whatever it has (here NaN):
  // the window is redone smaller instead of the run stopping on the NaN.
  bool asked = false;
  auto r = run_scalar(scalar_config(), 1.0, [&](Participant& p, double x) {
    if (!asked && p.window() == 0 && p.iteration() == 1) {
      p.request_window_cutback(0.5, "Newton did not converge");
      asked = true;
      return std::nan("");
    }
    return x;
  });
  ASSERT_EQ(r.error_a, "");
  ASSERT_EQ(r.error_b, "");
  ASSERT_FALSE(r.report_b.records.empty());
  EXPECT_DOUBLE_EQ(r.report_b.records[0].size, 0.25);
  EXPECT_EQ(r.report_b.records[0].cutbacks, 1);
}

TEST(CouplingApi, AnIterateAParticipantCannotSolveIsMovedHalfwayBack) {
  // a cannot solve the window's second iterate (a quasi-Newton step that overshot): the iterate is
  // moved halfway back to the first, which both solved, and the window converges at its full size
  // to the same fixed point, without a cut-back.
  CouplingConfig c = scalar_config();
  c.iterate_backtracks = 3;
  auto plain = run_scalar(c, 1.0);
  ASSERT_EQ(plain.error_a, "");
  std::vector<double> read_at;  // the y that a read in window 1, per iteration
  bool failed = false;
  auto r = run_scalar(c, 1.0, [&](Participant& p, double x) {
    if (p.window() != 0) return x;
    read_at.push_back(2 * (x - 1 - p.time()));  // y from x = y / 2 + 1 + t
    if (!failed && p.iteration() == 1) {
      failed = true;
      p.request_window_cutback(0.5, "Newton did not converge");
      return std::nan("");
    }
    return x;
  });
  ASSERT_EQ(r.error_a, "");
  ASSERT_EQ(r.error_b, "");
  const WindowRecord& w = r.report_b.records.at(0);
  EXPECT_EQ(w.cutbacks, 0);
  EXPECT_EQ(w.backtracks, 1);
  EXPECT_DOUBLE_EQ(w.size, 0.5);
  EXPECT_TRUE(w.converged);
  EXPECT_EQ(w.iterations, plain.report_b.records.at(0).iterations + 1);
  ASSERT_GE(read_at.size(), 3u);
  EXPECT_NEAR(read_at[2], read_at[0] + 0.5 * (read_at[1] - read_at[0]), 1e-12);
  EXPECT_NEAR(r.report_b.records.back().measures.at(0).norm, plain.report_b.records.back().measures.at(0).norm, 1e-10);

  // A participant that cannot solve any iterate of the full window: three backtracks, then the
  // window is cut back (and the half window, where it can, converges).
  auto never = run_scalar(c, 1.0, [](Participant& p, double x) {
    if (p.window() == 0 && p.max_time_step_size() > 0.3 && p.iteration() >= 1)
      p.request_window_cutback(0.5, "Newton did not converge");
    return x;
  });
  ASSERT_EQ(never.error_a, "");
  ASSERT_EQ(never.error_b, "");
  EXPECT_EQ(never.report_b.records.at(0).cutbacks, 1);
  EXPECT_DOUBLE_EQ(never.report_b.records.at(0).size, 0.25);
  EXPECT_EQ(never.report_b.records.at(0).backtracks, 3);  // all in the full window, none in the half
}

TEST(CouplingApi, TopologyChangeDropsTheSecants) {
  CouplingConfig c = scalar_config();
  c.acceleration.reuse = 10;
  auto plain = run_scalar(c, 1.0);
  auto changed = run_scalar(c, 1.0, [](Participant& p, double x) {
    if (p.window() == 1 && p.iteration() == 0) p.mark_topology_changed();
    return x;
  });
  ASSERT_EQ(changed.error_a, "");
  ASSERT_EQ(changed.error_b, "");
  // With reuse, the second window starts from the first window's secant; after a topology change
  // it must start over with relaxation and needs more iterations.
  EXPECT_GT(changed.report_a.iterations[1], plain.report_a.iterations[1]);
}

TEST(CouplingApi, MisuseIsExplained) {
  CouplingConfig c = scalar_config();
  ParticipantOptions o;
  o.in_process = true;
  o.run_id = "misuse";
  Participant a("a", c, o);
  double v[2] = {0, 0};
  EXPECT_THROW(a.set_mesh("nomesh", std::span<const double>(v, 1)), CouplingError);
  try {
    a.write_data("point", "y", std::span<const double>(v, 1));
    FAIL();
  } catch (const CouplingError& e) {
    EXPECT_NE(std::string(e.what()).find("its writer is 'b'"), std::string::npos);
  }
  a.set_mesh("point", std::span<const double>(v, 1));
  try {
    a.write_data("point", "x", std::span<const double>(v, 2));
    FAIL();
  } catch (const CouplingError& e) {
    EXPECT_NE(std::string(e.what()).find("2 values given, mesh 'point' needs 1"), std::string::npos);
  }
  EXPECT_THROW(a.advance(0.1), CouplingError);  // before initialize
}

TEST(CouplingApi, ExtrapolationStartsAWindowFromTheLastTwo) {
  // The converged y of window k is linear in the window's start time (x = 0.5 y + 1 + t,
  // y = 2 - 0.8 x): with extrapolation 1 the first iterate of every window from the third on is
  // already the answer, without it the previous window's value; both converge to the same values.
  std::map<int, std::vector<int>> total;
  for (int order : {0, 1}) {
    CouplingConfig c = scalar_config();
    c.window_size = 0.25;
    c.end_time = 1.0;
    c.extrapolation = order;
    std::map<int, double> first_read;
    auto r = run_scalar(c, 1.0, [&](Participant& p, double x) {
      double y = 0;
      p.read_data("point", "y", std::span<double>(&y, 1));
      if (p.iteration() == 0) first_read[p.window()] = y;
      return x;
    });
    ASSERT_EQ(r.error_a, "");
    ASSERT_EQ(r.error_b, "");
    for (int k = 2; k < 4; ++k) {
      const double t = 0.25 * k, y_k = 2 - 0.8 * (2 + t) / 1.4, y_prev = 2 - 0.8 * (2 + t - 0.25) / 1.4;
      EXPECT_NEAR(first_read[k], order == 1 ? y_k : y_prev, 1e-9) << "order " << order << ", window " << k;
    }
    total[order].push_back(r.report_a.iterations_total);
  }
  EXPECT_LT(total[1][0], total[0][0]);
}

TEST(CouplingApi, AWindowCutBackExtrapolatesOverItsSmallerSize) {
  // Window 3 (start 0.5) is cut back to half in its first iteration: its new first iterate is
  // the last converged value plus half the extrapolated change, not the full-size extrapolation
  // (which overshoots the smaller window by as much again; FSI2's flag inverted on it).
  CouplingConfig c = scalar_config();
  c.window_size = 0.25;
  c.end_time = 1.0;
  c.extrapolation = 1;
  double full = 0, cut = 0;
  bool asked = false;
  auto r = run_scalar(c, 1.0, [&](Participant& p, double x) {
    if (p.window() == 2 && p.iteration() == 0) {
      double y = 0;
      p.read_data("point", "y", std::span<double>(&y, 1));
      (p.max_time_step_size() > 0.2 ? full : cut) = y;
    }
    if (p.window() == 2 && !asked) {
      p.request_window_cutback(0.5, "smaller, please");
      asked = true;
    }
    return x;
  });
  ASSERT_EQ(r.error_a, "");
  ASSERT_EQ(r.error_b, "");
  const double y_last = 2 - 0.8 * (2 + 0.25) / 1.4;  // window 2's converged y
  ASSERT_GT(std::abs(full - y_last), 1e-3);
  EXPECT_NEAR(cut - y_last, 0.5 * (full - y_last), 1e-9);
}

TEST(CouplingApi, AnIterateThatCannotEndTheWindowIsIteratedOnButNotAccepted) {
  // a marks iterates of window 1 as not acceptable to end it with (the fluid when its interface
  // moved more than a cell). Marked iterates before the converging one change nothing; when the
  // converging one is marked, the window is redone at half size.
  auto plain = run_scalar(scalar_config(), 1.0);
  ASSERT_EQ(plain.error_a, "");
  const int n = plain.report_b.records.at(0).iterations;
  ASSERT_GE(n, 3);
  auto marking = [](int from, int to) {
    return [from, to](Participant& p, double x) {
      if (p.window() == 0 && p.max_time_step_size() > 0.3 && p.iteration() >= from && p.iteration() < to)
        p.reject_if_converged("moved more than a cell");
      return x;
    };
  };
  auto early = run_scalar(scalar_config(), 1.0, marking(0, n - 1));
  ASSERT_EQ(early.error_a, "");
  EXPECT_EQ(early.report_b.records.at(0).cutbacks, 0);
  EXPECT_EQ(early.report_b.records.at(0).iterations, n);
  EXPECT_DOUBLE_EQ(early.report_b.records.at(0).size, 0.5);
  auto last = run_scalar(scalar_config(), 1.0, marking(n - 1, n));
  ASSERT_EQ(last.error_a, "");
  ASSERT_EQ(last.error_b, "");
  EXPECT_EQ(last.report_b.records.at(0).cutbacks, 1);
  EXPECT_DOUBLE_EQ(last.report_b.records.at(0).size, 0.25);
  EXPECT_TRUE(last.report_b.records.at(0).converged);
}

namespace {
// The scalar pair from `start` to 1.0; b (the controller) gets `restart` before initialize.
// Returns y as a read it first, and b's window values after the first window.
std::pair<double, std::map<std::string, std::vector<double>>> scalar_from(
    double start, const std::map<std::string, std::vector<double>>& restart) {
  CouplingConfig c = scalar_config();
  c.start_time = start;
  ParticipantOptions o;
  o.in_process = true;
  o.run_id = "scalar-restart-" + std::to_string(++run_counter);
  std::map<std::string, std::vector<double>> after_first;
  std::thread tb([&] {
    Participant p("b", c, o);
    if (!restart.empty()) p.set_restart_values(restart);
    p.initialize();
    double x = 0, y;
    while (p.is_coupling_ongoing()) {
      if (p.window() == 1 && after_first.empty()) after_first = p.window_values();
      p.read_data("point", "x", std::span<double>(&x, 1));
      y = 2 - 0.8 * x;
      p.write_data("point", "y", std::span<const double>(&y, 1));
      p.advance(p.max_time_step_size());
    }
    p.finalize();
  });
  Participant p("a", c, o);
  double point = 0, y = 0, x, first = -1;
  p.set_mesh("point", std::span<const double>(&point, 1));
  p.initialize();
  while (p.is_coupling_ongoing()) {
    p.read_data("point", "y", std::span<double>(&y, 1));
    if (first < 0) first = y;
    x = 0.5 * y + 1 + p.time();
    p.write_data("point", "x", std::span<const double>(&x, 1));
    p.advance(p.max_time_step_size());
  }
  p.finalize();
  tb.join();
  return {first, after_first};
}
}  // namespace

TEST(CouplingApi, ARestartStartsFromTheRestartedWindowsValues) {
  // y lives on a's mesh but b writes it, so b cannot send it as initial data: a restart used to
  // start the first window from y = 0. The controller's window values, saved with its restart
  // state, give it the value the run had there.
  auto [first, saved] = scalar_from(0.0, {});
  EXPECT_EQ(first, 0.0);
  ASSERT_EQ(saved.count("y"), 1u);
  const double y_end_of_window_0 = 2 - 0.8 * (2 + 0.0) / 1.4;  // the fixed point at t = 0
  EXPECT_NEAR(saved["y"][0], y_end_of_window_0, 1e-9);
  auto [restarted_first, unused] = scalar_from(0.5, saved);
  EXPECT_NEAR(restarted_first, y_end_of_window_0, 1e-12);
  auto [cold_first, unused2] = scalar_from(0.5, {});
  EXPECT_EQ(cold_first, 0.0);
}
