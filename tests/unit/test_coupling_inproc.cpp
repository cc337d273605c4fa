// Coupled toys in one process (one thread per participant, in-process transport): every scheme
// reaches the monolithic solution, and wrong use is reported clearly.
#include <gtest/gtest.h>

#include <thread>

#include "coupling_lib/errors.hpp"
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
    auto r = run_chain(chain, chain_config(2, SchemeKind::serial_implicit, tol,
                                           AccelerationConfig::Kind::aitken));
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
  bad.data[0].readers = {"patch0"};
  EXPECT_NE(message(bad).find("read by its own writer"), std::string::npos);
  bad = membrane_chain_config(3);
  bad.scheme = SchemeKind::serial_implicit;
  bad.first = "patch0";
  EXPECT_NE(message(bad).find("couples exactly two participants"), std::string::npos);
  bad = c;
  bad.convergence.clear();
  EXPECT_NE(message(bad).find("needs convergence measures"), std::string::npos);
  EXPECT_THROW(Participant("fluid", c, {"x", true}), CouplingError);
}
