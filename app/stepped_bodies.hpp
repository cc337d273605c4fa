#pragma once
// What the standalone runs of several bodies of one field type share (the solids, the poro
// layers): their fields stepped together with step halving, their output and monitors. A solver
// adds how its bodies are read, how a failed step is worded and what it adds to the metrics.
// Monitor: the solver's monitor type (monitor_value, monitor_names by argument-dependent lookup).
#include <memory>
#include <string>
#include <vector>

#include "app/body_adapter.hpp"
#include "app/standalone_run.hpp"

namespace asperity::app {

template <class Field, class Monitor>
class SteppedBodies : public StandaloneFields {
 public:
  std::vector<std::string> output_names() const override {
    std::vector<std::string> n;
    for (const auto& f : fields_) n.push_back(f->setup().name);
    return n;
  }
  const Mesh<2>& output_mesh(size_t b) const override { return fields_[b]->mesh(); }
  std::vector<OutputField> output_fields(size_t b) const override { return fields_[b]->output_fields(); }
  long dofs() const override {
    long n = 0;
    for (const auto& f : fields_) n += f->n_free_dofs();
    return n;
  }
  std::string describe() const override {
    return std::to_string(fields_.size()) + " " + (fields_.size() > 1 ? plural_ : singular_) + ", " +
           std::to_string(dofs()) + " unknowns";
  }
  int step(int s, double t_from, double t_to, SteppingStats& stats) override {
    auto failure = [&](size_t b, int step, double t, const NewtonReport& rep) {
      return newton_failure(*fields_[b], step, t, rep);
    };
    return advance_fields(stepped_, t_from, t_to, s, 0, max_cutbacks_, stats, log_, failure);
  }
  std::vector<std::string> monitor_names() const override { return detail::names_of(monitors_); }
  std::vector<double> monitor_values() const override {
    std::vector<double> v;
    for (const Monitor& m : monitors_) v.push_back(detail::value_of(m, *fields_[size_t(m.spec.body_index)]));
    return v;
  }

 protected:
  SteppedBodies(const cfg::CaseFile& c, const Logger& log, std::string singular, std::string plural)
      : log_(log),
        singular_(std::move(singular)),
        plural_(std::move(plural)),
        max_cutbacks_(c.root()["time"]["max_cutbacks"].as<int>()) {}
  // After the subclass filled fields_: the list stepped together and the monitors.
  template <class ReadMonitors>
  void set_up(ReadMonitors read_monitors) {
    std::vector<const Field*> views;
    for (const auto& f : fields_) views.push_back(f.get()), stepped_.push_back(f.get());
    monitors_ = read_monitors(views);
  }
  // The message of a step that failed after every halving.
  virtual std::string newton_failure(const Field& f, int step, double t, const NewtonReport& rep) const = 0;

  const Logger& log_;
  std::vector<std::unique_ptr<Field>> fields_;
  std::vector<Field*> stepped_;
  std::vector<Monitor> monitors_;

 private:
  std::string singular_, plural_;
  int max_cutbacks_;
};

}  // namespace asperity::app
