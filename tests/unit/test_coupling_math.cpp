// The numerics of coupling: QR updates, accelerators on linear fixed points, and the codec
// (including a randomized decoder test over 100k mutated messages).
#include <gtest/gtest.h>

#include <random>

#include "coupling_lib/core/acceleration.hpp"
#include "coupling_lib/core/codec.hpp"
#include "coupling_lib/core/errors.hpp"
#include "coupling_lib/core/qr.hpp"

using namespace asperity::coupling;
namespace wire = asperity::wire;

TEST(Qr, InsertFrontAndRemoveKeepAnOrthonormalFactorisation) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  const int n = 30;
  QrFactorization qr(n);
  std::vector<Eigen::VectorXd> cols;  // newest first
  auto check = [&] {
    ASSERT_EQ(qr.cols(), int(cols.size()));
    if (cols.empty()) return;
    Eigen::MatrixXd V(n, cols.size());
    for (size_t j = 0; j < cols.size(); ++j) V.col(Eigen::Index(j)) = cols[j];
    EXPECT_LT((qr.Q() * qr.R() - V).norm(), 1e-12 * V.norm());
    EXPECT_LT((qr.Q().transpose() * qr.Q() - Eigen::MatrixXd::Identity(qr.cols(), qr.cols())).norm(), 1e-12);
    EXPECT_LT(qr.R().triangularView<Eigen::StrictlyLower>().toDenseMatrix().norm(), 1e-14);
  };
  for (int step = 0; step < 60; ++step) {
    if (step % 4 == 3 && !cols.empty()) {
      int j = int(rng() % cols.size());
      qr.remove(j);
      cols.erase(cols.begin() + j);
    } else {
      Eigen::VectorXd v(n);
      for (int i = 0; i < n; ++i) v[i] = g(rng);
      if (int(cols.size()) < n && qr.insert_front(v)) cols.insert(cols.begin(), v);
    }
    check();
  }
  // A column in the span of the others is refused.
  Eigen::VectorXd dependent = cols[0] + 2 * cols[1];
  EXPECT_FALSE(qr.insert_front(dependent));
  // Least squares against the normal equations.
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b[i] = g(rng);
  Eigen::MatrixXd V(n, cols.size());
  for (size_t j = 0; j < cols.size(); ++j) V.col(Eigen::Index(j)) = cols[j];
  Eigen::VectorXd a = qr.solve(b), ref = (V.transpose() * V).ldlt().solve(V.transpose() * b);
  EXPECT_LT((a - ref).norm(), 1e-9 * ref.norm());
}

namespace {
// H(x) = A x + b with spectral radius > 1: plain fixed-point iteration diverges.
struct LinearMap {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  explicit LinearMap(int n, unsigned seed = 3) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g;
    A = Eigen::MatrixXd(n, n);
    b = Eigen::VectorXd(n);
    for (int i = 0; i < n; ++i) {
      b[i] = g(rng);
      for (int j = 0; j < n; ++j) A(i, j) = 0.6 * g(rng);
    }
  }
  Eigen::VectorXd operator()(const Eigen::VectorXd& x) const { return A * x + b; }
  Eigen::VectorXd fixed_point() const { return (Eigen::MatrixXd::Identity(A.rows(), A.cols()) - A).lu().solve(b); }
};
}  // namespace

TEST(IqnIls, SolvesALinearFixedPointInAtMostNPlusOneIterations) {
  const int n = 8;
  LinearMap H(n);
  ASSERT_GT(H.A.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
  IqnIls q(0.1, 0, 1e-12, 100);
  q.start_window(0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n), star = H.fixed_point();
  int its = 0;
  for (; its < 3 * n; ++its) {
    Eigen::VectorXd h = H(x);
    if ((h - x).norm() <= 1e-10 * h.norm()) break;
    x = q.next(x, h);
  }
  EXPECT_LE(its, n + 2);
  EXPECT_LT((x - star).norm(), 1e-8 * star.norm());
}

TEST(IqnIls, ReusedColumnsSpeedUpTheNextWindow) {
  const int n = 6;
  LinearMap H(n);
  auto solve_window = [&](IqnIls& q, int w, Eigen::VectorXd x) {
    q.start_window(w);
    for (int its = 1; its < 50; ++its) {
      Eigen::VectorXd h = H(x);
      if ((h - x).norm() <= 1e-10 * h.norm()) return its;
      x = q.next(x, h);
    }
    return 50;
  };
  IqnIls reuse(0.1, 4, 1e-12, 100), none(0.1, 0, 1e-12, 100);
  Eigen::VectorXd x0 = Eigen::VectorXd::Ones(n);
  solve_window(reuse, 0, x0);
  solve_window(none, 0, x0);
  // The operator is the same in the second window: reused secants make it converge at once.
  EXPECT_LE(solve_window(reuse, 1, 2 * x0), 2);
  EXPECT_GT(solve_window(none, 1, 2 * x0), 3);
}

// IQN-IMVJ: the inverse Jacobian learnt in one window makes the next converge at once, and after
// windows whose secants span the space it is the exact one, J = I + (A - I)^-1 (x* = h - J r).
TEST(IqnImvj, KeepsTheInverseJacobianAcrossWindows) {
  const int n = 6;
  LinearMap H(n);
  auto solve_window = [&](Accelerator& q, int w, Eigen::VectorXd x, Eigen::VectorXd* end = nullptr) {
    q.start_window(w);
    int its = 1;
    for (; its < 50; ++its) {
      Eigen::VectorXd h = H(x);
      if ((h - x).norm() <= 1e-10 * h.norm()) break;
      x = q.next(x, h);
    }
    q.end_window();
    if (end) *end = x;
    return its;
  };
  IqnImvj imvj(0.1, 1e-12, 100, 1000);
  IqnIls ils(0.1, 0, 1e-12, 100);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Ones(n);
  // The first window has no Jacobian yet: the same iterations as IQN-ILS without reuse.
  EXPECT_EQ(solve_window(imvj, 0, x0), solve_window(ils, 0, x0));
  EXPECT_TRUE(imvj.has_jacobian());
  Eigen::VectorXd end;
  const int next = solve_window(imvj, 1, 3 * x0, &end);
  EXPECT_LE(next, 2);
  EXPECT_GT(solve_window(ils, 1, 3 * x0), n);
  EXPECT_LT((end - H.fixed_point()).norm(), 1e-8 * H.fixed_point().norm());
  // The first step of a window with the exact Jacobian lands on the fixed point.
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd exact = I + (H.A - I).inverse();
  IqnImvj fresh(0.1, 1e-12, 100, 1000);
  solve_window(fresh, 0, x0);
  fresh.start_window(1);
  const Eigen::VectorXd x = -2 * x0, step = fresh.next(x, H(x));
  EXPECT_LT((step - H.fixed_point()).norm(), 1e-8 * H.fixed_point().norm());
  EXPECT_LT((step - (H(x) - exact * (H(x) - x))).norm(), 1e-8 * step.norm());
}

// A rescaled Jacobian is the Jacobian of the rescaled problem: with the exact J learnt, the first
// step in coordinates scaled by f still lands on the fixed point. Forgetting keeps J.
TEST(IqnImvj, RescalingKeepsTheJacobianAndForgettingKeepsIt) {
  const int n = 5;
  LinearMap H(n, 11);
  IqnImvj q(0.1, 1e-12, 100, 1000);
  q.start_window(0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int its = 0; its < 3 * n && (H(x) - x).norm() > 1e-12 * H(x).norm(); ++its) x = q.next(x, H(x));
  q.end_window();
  Eigen::VectorXd f(n);
  f << 2, 0.5, 3, 1, 0.25;
  q.rescale(f);
  q.start_window(1);
  q.forget_history();
  EXPECT_TRUE(q.has_jacobian());
  EXPECT_EQ(q.columns(), 0);
  const Eigen::VectorXd y = Eigen::VectorXd::Ones(n);
  const Eigen::VectorXd step = q.next(y.cwiseProduct(f), H(y).cwiseProduct(f)).cwiseQuotient(f);
  EXPECT_LT((step - H.fixed_point()).norm(), 1e-7 * H.fixed_point().norm());
  EXPECT_THROW(IqnImvj(0.1, 1e-12, 100, 4).next(Eigen::VectorXd::Zero(n), Eigen::VectorXd::Ones(n)), CouplingError);
  // A window that failed (cut back) drops J: its steps led there (contact lift-off: elements
  // inverted in every smaller retry while J was kept).
  q.window_failed();
  EXPECT_FALSE(q.has_jacobian());
}

TEST(IqnIls, AStepThatLeftTheResidualUnchangedDropsTheSecantsAndRelaxes) {
  // A participant insensitive to the last step returns the same residual: its secant is zero, and
  // the least squares over the old columns would propose the same step forever (seen on the
  // leakage test after a hold). The accelerator relaxes instead.
  const int n = 4;
  LinearMap H(n);
  IqnIls q(0.25, 4, 1e-12, 100);
  q.start_window(0);
  Eigen::VectorXd x0 = Eigen::VectorXd::Ones(n);
  Eigen::VectorXd x1 = q.next(x0, H(x0));
  Eigen::VectorXd x2 = q.next(x1, H(x1));
  ASSERT_EQ(q.columns(), 1);
  const Eigen::VectorXd r = H(x1) - x1;  // x2's outputs gave x1's residual again
  const Eigen::VectorXd x3 = q.next(x2, x2 + r);
  EXPECT_EQ(q.columns(), 0);
  EXPECT_LT((x3 - (x2 + 0.25 * r)).norm(), 1e-14 * x3.norm());
  // and a later, informative step builds secants again
  q.next(x3, H(x3));
  EXPECT_EQ(q.columns(), 1);
}

TEST(IqnIls, ColumnsOfEarlierWindowsAreDroppedWhenTheirStepRaisesTheResidual) {
  // Window 0 learns H1; window 1 solves H2 with A2 - I = -12 (A1 - I) (another flow): the first
  // quasi-Newton step from H1's secants, H1's Newton step, raises the residual 13-fold.
  const int n = 6;
  LinearMap H1(n), H2(n, 4);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  H2.A = I - 12 * (H1.A - I);
  struct Run {
    int iterations = 0, columns_after_growth = -1;
    double growth = 0;
    bool converged = false;
  };
  auto solve = [&](double drop_above) {
    IqnIls q(0.1, 4, 1e-12, 100, drop_above);
    Run run;
    Eigen::VectorXd x = Eigen::VectorXd::Ones(n);
    q.start_window(0);
    for (int its = 0; its < 50 && (H1(x) - x).norm() > 1e-10 * H1(x).norm(); ++its) x = q.next(x, H1(x));
    q.start_window(1);
    double prev = -1;
    for (run.iterations = 1; run.iterations < 60; ++run.iterations) {
      const Eigen::VectorXd h = H2(x);
      const double r = (h - x).norm();
      if (r <= 1e-10 * h.norm()) break;
      const bool grew = prev > 0 && r > 10 * prev;
      if (prev > 0) run.growth = std::max(run.growth, r / prev);
      x = q.next(x, h);
      if (grew && run.columns_after_growth < 0) run.columns_after_growth = q.columns();
      prev = r;
    }
    run.converged = (x - H2.fixed_point()).norm() < 1e-8 * H2.fixed_point().norm();
    return run;
  };
  const Run kept = solve(0), dropped = solve(10);
  ASSERT_GT(kept.growth, 10) << "the test needs a misleading first step";
  // the step after the growth used this window's single secant only
  EXPECT_EQ(dropped.columns_after_growth, 1);
  EXPECT_GT(kept.columns_after_growth, 1);
  // with its own secants the window converges as a fresh one would (n + 2); H1's columns kept
  // in the least-squares model, it did not converge in 60 iterations
  EXPECT_TRUE(dropped.converged);
  EXPECT_LE(dropped.iterations, n + 3);
  EXPECT_FALSE(kept.converged);
}

TEST(Aitken, ConvergesOnAContraction) {
  const int n = 4;
  LinearMap H(n);
  H.A *= 0.9 / H.A.eigenvalues().cwiseAbs().maxCoeff();
  Aitken a(0.5);
  a.start_window(0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < 200; ++k) x = a.next(x, H(x));
  EXPECT_LT((x - H.fixed_point()).norm(), 1e-8);
}

TEST(Aitken, AShortenedStepKeepsTheSecantExact) {
  // On a scalar affine map Aitken's second iterate is the secant root, i.e. the fixed point; an
  // iterate moved halfway back (a backtrack) must not spoil that, so the update must use the step
  // actually taken.
  auto h = [](double x) { return 0.3 * x + 1; };
  const double fixed = 1 / 0.7;
  auto second_iterate = [&](bool told) {
    Aitken a(0.5);
    a.start_window(0);
    Eigen::VectorXd x0(1), hx(1);
    x0 << 0;
    hx << h(0);
    Eigen::VectorXd x1 = a.next(x0, hx);  // 0.5: the participant cannot solve it
    x1 = x0 + 0.5 * (x1 - x0);
    if (told) a.step_shortened(0.5);
    hx << h(x1[0]);
    return a.next(x1, hx)[0];
  };
  EXPECT_NEAR(second_iterate(true), fixed, 1e-12);
  EXPECT_GT(std::abs(second_iterate(false) - fixed), 0.5);  // twice the step: far past the root
}

namespace {
wire::Envelope sample_message() {
  wire::Envelope m;
  m.set_sender("fluid");
  m.set_run_id("run-1");
  wire::DataExchange* d = m.mutable_data();
  d->set_window(3);
  d->set_iteration(2);
  wire::DataField* f = d->add_fields();
  f->set_name("force");
  std::vector<double> v(64);
  for (int i = 0; i < 64; ++i) v[size_t(i)] = 0.5 * i;
  set_values(*f, v.data(), v.size());
  return m;
}
std::string error_of(const std::string& bytes, const std::string& sender = "fluid",
                     std::size_t max_bytes = kDefaultMaxMessageBytes) {
  try {
    decode(bytes, sender, "run-1", max_bytes);
  } catch (const ProtocolError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(Codec, RoundTripAndCheckedRejections) {
  wire::Envelope m = sample_message();
  std::string bytes = encode(m);
  wire::Envelope back = decode(bytes, "fluid", "run-1");
  ASSERT_TRUE(back.has_data());
  std::vector<double> got(value_count(back.data().fields(0)));
  copy_values(back.data().fields(0), got.data());
  EXPECT_EQ(got.size(), 64u);
  EXPECT_EQ(got[63], 31.5);
  wire::Envelope odd = sample_message();
  odd.mutable_data()->mutable_fields(0)->mutable_values()->push_back('x');
  EXPECT_NE(error_of(encode(odd)).find("not a whole number of doubles"), std::string::npos);
  EXPECT_NE(error_of(bytes.substr(0, bytes.size() / 2)).find("malformed or truncated"), std::string::npos);
  EXPECT_NE(error_of(bytes, "fluid", 100).find("exceeds the limit"), std::string::npos);
  EXPECT_NE(error_of(bytes, "solid").find("claims to be from 'fluid'"), std::string::npos);
  m.set_protocol_version(99);
  std::string wrong;
  m.SerializeToString(&wrong);
  EXPECT_NE(error_of(wrong).find("protocol version 99"), std::string::npos);
  wire::Envelope other = sample_message();
  other.set_run_id("run-2");
  EXPECT_NE(error_of(encode(other)).find("belongs to run 'run-2'"), std::string::npos);
  wire::Envelope mesh;
  mesh.set_sender("fluid");
  mesh.set_run_id("run-1");
  wire::Mesh* g = mesh.mutable_hello()->add_meshes();
  g->set_name("gamma");
  g->set_dim(2);
  for (double x : {0.0, 0.0, 1.0, 0.0}) g->add_coords(x);
  g->add_segments(0);
  g->add_segments(5);
  EXPECT_NE(error_of(encode(mesh)).find("segment refers to node 5 of 2"), std::string::npos);
  wire::Envelope empty;
  empty.set_sender("fluid");
  empty.set_run_id("run-1");
  EXPECT_NE(error_of(encode(empty)).find("has no body"), std::string::npos);
}

// Random byte flips, truncations, insertions and garbage: decode either returns a message or
// throws ProtocolError; it never crashes or throws anything else.
TEST(Codec, SurvivesOneHundredThousandMutatedMessages) {
  std::mt19937 rng(2026);
  std::vector<std::string> seeds;
  wire::Envelope m = sample_message();
  seeds.push_back(encode(m));
  wire::Envelope s;
  s.set_sender("fluid");
  s.set_run_id("run-1");
  s.mutable_status()->set_action(wire::Status::ITERATE);
  s.mutable_status()->add_fields()->set_name("d");
  seeds.push_back(encode(s));
  wire::Envelope h;
  h.set_sender("fluid");
  h.set_run_id("run-1");
  wire::Mesh* g = h.mutable_hello()->add_meshes();
  g->set_name("g");
  g->set_dim(2);
  for (int i = 0; i < 8; ++i) g->add_coords(i);
  g->add_segments(0);
  g->add_segments(1);
  seeds.push_back(encode(h));
  int accepted = 0, rejected = 0;
  for (int k = 0; k < 100000; ++k) {
    std::string b = seeds[size_t(k) % seeds.size()];
    int edits = 1 + int(rng() % 4);
    for (int e = 0; e < edits && !b.empty(); ++e) {
      size_t at = rng() % b.size();
      switch (rng() % 4) {
        case 0:
          b[at] = char(rng());
          break;
        case 1:
          b.resize(at);
          break;
        case 2:
          b.insert(at, 1, char(rng()));
          break;
        case 3:
          b[at] ^= char(1u << (rng() % 8));
          break;
      }
    }
    try {
      decode(b, "fluid", "run-1", 4096);
      ++accepted;
    } catch (const ProtocolError&) {
      ++rejected;
    }
  }
  EXPECT_EQ(accepted + rejected, 100000);
  EXPECT_GT(rejected, 50000);  // most mutations are detected
  std::cout << "mutated messages: " << accepted << " decoded, " << rejected << " rejected\n";
}
