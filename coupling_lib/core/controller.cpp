#include "coupling_lib/core/controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "coupling_lib/core/errors.hpp"

namespace asperity::coupling {

Controller::Controller(const CouplingConfig& c, const std::map<std::string, int>& sizes,
                       const std::map<std::string, Eigen::VectorXd>& initial)
    : c_(c), sizes_(sizes) {
  for (const auto& d : c_.data) {
    auto it = initial.find(d.name);
    inputs_[d.name] = it != initial.end() ? it->second : Eigen::VectorXd::Zero(sizes_.at(d.name));
  }
  if (c_.implicit() && c_.acceleration.kind != AccelerationConfig::Kind::none) {
    accelerated_ = c_.acceleration.data;
    if (accelerated_.empty())
      for (const auto& d : c_.data)  // a compliance is the writer's linearisation, not an iterate
        if ((!c_.serial() || d.writer != c_.first) && !d.square()) accelerated_.push_back(d.name);
    accel_ = make_accelerator(c_.acceleration);
  }
  t_ = c_.start_time;
  size_ = std::min(c_.window_size, c_.end_time - c_.start_time);
  begin_window();
}

void Controller::begin_window() {
  iteration_ = 0;
  last_solved_inputs_.clear();
  window_start_inputs_ = inputs_;
  if (accel_) accel_->start_window(window_);
  WindowRecord r;
  r.window = window_;
  r.t_start = t_;
  r.size = size_;
  r.cutbacks = cutbacks_in_window_;
  r.backtracks = backtracks_in_window_;
  records_.push_back(r);
  backtracks_in_attempt_ = 0;
}

Eigen::VectorXd Controller::gather(const std::map<std::string, Eigen::VectorXd>& v) const {
  int n = 0;
  for (const auto& d : accelerated_) n += sizes_.at(d);
  Eigen::VectorXd x(n);
  int k = 0;
  for (const auto& d : accelerated_) {
    x.segment(k, sizes_.at(d)) = v.at(d);
    k += sizes_.at(d);
  }
  return x;
}

void Controller::scatter(const Eigen::VectorXd& x) {
  int k = 0;
  for (const auto& d : accelerated_) {
    inputs_[d] = x.segment(k, sizes_.at(d));
    k += sizes_.at(d);
  }
}

void Controller::update_weights(const std::map<std::string, Eigen::VectorXd>& outputs) {
  // Value scaling: each accelerated data set divided by its magnitude, so that data of very
  // different size (forces, displacements) weigh alike. The magnitude is the largest RMS the set
  // had so far: a velocity at rest during a hold (RMS ~ round-off) would otherwise weigh 1e10 and
  // its noise steer the quasi-Newton once the load moves again. Updated when a weight changed by
  // more than a factor 2 (rebuilding the stored secant columns costs O(n m^2)).
  int n = 0;
  for (const auto& d : accelerated_) n += sizes_.at(d);
  Eigen::VectorXd w = Eigen::VectorXd::Ones(n);
  if (c_.acceleration.scaling == AccelerationConfig::Scaling::value) {
    int k = 0;
    for (const auto& d : accelerated_) {
      const Eigen::VectorXd& h = outputs.at(d);
      double& rms = largest_rms_[d];
      rms = std::max(rms, h.size() ? h.norm() / std::sqrt(double(h.size())) : 0.0);
      double wd = rms > 0 ? 1.0 / rms : 1.0;
      w.segment(k, sizes_.at(d)).setConstant(wd);
      k += sizes_.at(d);
    }
  }
  if (!weights_set_) {
    weights_ = w;
    weights_set_ = true;
    return;
  }
  Eigen::VectorXd ratio = w.cwiseQuotient(weights_);
  if (ratio.maxCoeff() > 2 || ratio.minCoeff() < 0.5) {
    accel_->rescale(ratio);
    weights_ = w;
  }
}

std::string Controller::residual_text(const std::vector<MeasureResult>& m) const {
  std::string s;
  for (const auto& r : m) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s%s: |change| = %.3e, |value| = %.3e", s.empty() ? "" : "; ", r.data.c_str(),
                  r.change, r.norm);
    s += buf;
  }
  return s;
}

std::string Controller::where() const {
  char w[96];
  std::snprintf(w, sizeof w, "window %d (t = %.6g), iteration %d", window_ + 1, t_, iteration_ + 1);
  return w;
}

Controller::Decision Controller::iterate(const std::map<std::string, Eigen::VectorXd>& outputs, bool topology_changed,
                                         double cutback_factor, const std::string& cutback_reason,
                                         const std::string& unacceptable_reason) {
  records_.back().iterations = iteration_ + 1;
  // A participant that could not solve asks first: its outputs may be anything.
  if (cutback_factor > 0) return backtrack_or_cut_back(cutback_factor, cutback_reason);
  if (std::optional<Decision> bad = check_finite(outputs)) return *bad;
  if (!c_.implicit()) {
    finish_window(outputs, true);
    return {Action::window_done, ""};
  }
  const std::vector<MeasureResult> measures = measure(outputs);
  records_.back().measures = measures;
  const bool converged =
      std::all_of(measures.begin(), measures.end(), [](const MeasureResult& m) { return m.satisfied; });
  if (converged && iteration_ + 1 >= c_.min_iterations) {
    // A participant could iterate on this iterate but not end the window with it.
    if (!unacceptable_reason.empty())
      return cut_back(where() + ": converged on an iterate that cannot end the window (" + unacceptable_reason + ")",
                      0.5);
    finish_window(outputs, true);
    return {Action::window_done, ""};
  }
  if (iteration_ + 1 >= c_.max_iterations) return out_of_iterations(outputs, measures);
  return accelerate(outputs, topology_changed, measures);
}

Controller::Decision Controller::cut_back(const std::string& why, double factor) {
  if (cutbacks_in_window_ >= c_.max_cutbacks)
    return {Action::abort, why + "; no cut-back left (max_cutbacks = " + std::to_string(c_.max_cutbacks) + ")"};
  ++cutbacks_in_window_;
  size_ *= factor;
  inputs_ = window_start_inputs_;
  // An extrapolated first iterate was for the larger window: extrapolate over the smaller one.
  for (const auto& [name, rate] : rate_) inputs_[name] = previous_window_.at(name) + size_ * rate;
  if (accel_) accel_->window_failed();
  records_.pop_back();
  begin_window();
  return {Action::cutback, why};
}

Controller::Decision Controller::backtrack_or_cut_back(double factor, const std::string& reason) {
  // An iterate after the window's first is moved halfway back to the last one everybody solved
  // (the quasi-Newton step overshot); the secant from there to the new point is as good as any.
  if (!last_solved_inputs_.empty() && backtracks_in_attempt_ < c_.iterate_backtracks &&
      iteration_ + 1 < c_.max_iterations) {
    ++backtracks_in_attempt_;
    records_.back().backtracks = ++backtracks_in_window_;
    for (const auto& [name, back] : last_solved_inputs_) inputs_[name] = back + 0.5 * (inputs_.at(name) - back);
    if (accel_) accel_->step_shortened(0.5);
    const std::string w = where();
    ++iteration_;
    return {Action::iterate,
            w + ": " + reason + "; the iterate is moved halfway back to the last one all participants solved"};
  }
  return cut_back("cut-back requested: " + reason, factor);
}

std::optional<Controller::Decision> Controller::check_finite(const std::map<std::string, Eigen::VectorXd>& outputs) {
  for (const auto& d : c_.data) {
    auto o = outputs.find(d.name);
    if (o == outputs.end()) throw CouplingError("no output of data '" + d.name + "' in " + where());
    if (o->second.allFinite()) continue;
    if (c_.cutback_on_divergence)
      return cut_back("data '" + d.name + "' written by '" + d.writer + "' is not finite in " + where(), 0.5);
    return Decision{Action::abort,
                    "data '" + d.name + "' written by '" + d.writer + "' contains NaN or Inf in " + where()};
  }
  return std::nullopt;
}

std::vector<MeasureResult> Controller::measure(const std::map<std::string, Eigen::VectorXd>& outputs) const {
  // The change between the value readers used and the new value of every measured data set (for
  // data that is not accelerated, that is the previous iterate).
  std::vector<MeasureResult> measures;
  for (const auto& m : c_.convergence) {
    const Eigen::VectorXd& h = outputs.at(m.data);
    MeasureResult r{m.data, (h - inputs_.at(m.data)).norm(), h.norm(), true};
    if (m.relative && !(r.change <= *m.relative * r.norm)) r.satisfied = false;
    if (m.absolute && !(r.change <= *m.absolute)) r.satisfied = false;
    measures.push_back(r);
  }
  return measures;
}

void Controller::finish_window(const std::map<std::string, Eigen::VectorXd>& outputs, bool converged) {
  WindowRecord& rec = records_.back();
  rec.converged = converged;
  rec.columns = acceleration_columns();
  const double finished = size_;
  for (const auto& d : c_.data) inputs_[d.name] = outputs.at(d.name);
  if (accel_) accel_->end_window();
  t_ += size_;
  ++window_;
  cutbacks_in_window_ = 0;
  backtracks_in_window_ = 0;
  const double remaining = c_.end_time - t_;
  if (remaining <= 1e-9 * c_.end_time) {
    done_ = true;
    return;
  }
  // After a cut-back the windows return to the grid start + k * window_size, so that outputs and
  // metrics keep the times the case names.
  const double k = std::ceil((t_ - c_.start_time) / c_.window_size - 1e-6);
  const double to_grid = c_.start_time + k * c_.window_size - t_;
  size_ = std::min(to_grid > 1e-6 * c_.window_size ? to_grid : c_.window_size, remaining);
  for (const auto& d : c_.data) {  // the next window's first iterate
    const Eigen::VectorXd& now = outputs.at(d.name);
    auto prev = previous_window_.find(d.name);
    if (c_.extrapolation == 1 && prev != previous_window_.end() && !d.square()) {  // not a linearisation
      rate_[d.name] = (now - prev->second) / finished;
      inputs_[d.name] = now + size_ * rate_[d.name];
    }
    previous_window_[d.name] = now;
  }
  begin_window();
}

Controller::Decision Controller::out_of_iterations(const std::map<std::string, Eigen::VectorXd>& outputs,
                                                   const std::vector<MeasureResult>& measures) {
  std::string why = where() + ": not converged after max_iterations = " + std::to_string(c_.max_iterations) + " (" +
                    residual_text(measures) + ")";
  if (c_.cutback_on_max_iterations && cutbacks_in_window_ < c_.max_cutbacks) return cut_back(why, 0.5);
  if (!c_.allow_unconverged) {
    if (c_.cutback_on_max_iterations)
      why += "; no cut-back left (max_cutbacks = " + std::to_string(c_.max_cutbacks) + ")";
    return {Action::abort, why};
  }
  finish_window(outputs, false);
  return {Action::window_done, why};
}

Controller::Decision Controller::accelerate(const std::map<std::string, Eigen::VectorXd>& outputs,
                                            bool topology_changed, const std::vector<MeasureResult>& measures) {
  // Accelerate the accelerated data, pass the others on as they are.
  auto t0 = std::chrono::steady_clock::now();
  const std::map<std::string, Eigen::VectorXd> used = inputs_;  // x_k: what readers used
  last_solved_inputs_.clear();
  for (const auto& d : c_.data)
    if (!accel_ || std::count(accelerated_.begin(), accelerated_.end(), d.name))
      last_solved_inputs_[d.name] = used.at(d.name);
  for (const auto& d : c_.data) inputs_[d.name] = outputs.at(d.name);
  if (accel_) {
    if (topology_changed) {
      if (c_.acceleration.on_topology_change == AccelerationConfig::TopologyChange::drop_all) accel_->forget_history();
      else accel_->break_secant();
    }
    if (iteration_ == 0) update_weights(outputs);
    const Eigen::VectorXd xs = gather(used).cwiseProduct(weights_);
    const Eigen::VectorXd hs = gather(outputs).cwiseProduct(weights_);
    const double res = (hs - xs).norm();
    if (iteration_ == 0) first_residual_ = res;
    if (iteration_ > 1 && res > c_.divergence_factor * first_residual_) {
      std::string why = where() + ": the coupling residual grew from " + std::to_string(first_residual_) + " to " +
                        std::to_string(res) + " (scaled; " + residual_text(measures) + ")";
      return c_.cutback_on_divergence ? cut_back(why, 0.5) : Decision{Action::abort, why};
    }
    scatter(accel_->next(xs, hs).cwiseQuotient(weights_));
  }
  records_.back().acceleration_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++iteration_;
  return {Action::iterate, ""};
}

}  // namespace asperity::coupling
