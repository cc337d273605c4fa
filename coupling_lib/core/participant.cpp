#include "coupling_lib/core/participant.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

#include "base/run_context.hpp"
#include "base/text.hpp"
#include "coupling_lib/core/channel.hpp"
#include "coupling_lib/core/codec.hpp"
#include "coupling_lib/core/controller.hpp"
#include "coupling_lib/core/errors.hpp"

namespace asperity::coupling {

namespace {
using Clock = std::chrono::steady_clock;
double now_s() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

void to_wire(const std::string& name, const MeshView& m, wire::Mesh& w) {
  w.set_name(name);
  w.set_dim(unsigned(m.dim));
  for (double x : m.coords) w.add_coords(x);
  for (const auto& s : m.segments) w.add_segments(unsigned(s[0])), w.add_segments(unsigned(s[1]));
}
MeshView from_wire(const wire::Mesh& w) {
  MeshView m;
  m.dim = int(w.dim());
  m.coords.assign(w.coords().begin(), w.coords().end());
  for (int i = 0; i + 1 < w.segments_size(); i += 2) m.segments.push_back({int(w.segments(i)), int(w.segments(i + 1))});
  return m;
}
void add_field(google::protobuf::RepeatedPtrField<wire::DataField>* fields, const std::string& name,
               const Eigen::VectorXd& v) {
  wire::DataField* f = fields->Add();
  f->set_name(name);
  set_values(*f, v.data(), size_t(v.size()));
}
Eigen::VectorXd values_of(const wire::DataField& f) {
  Eigen::VectorXd v(Eigen::Index(value_count(f)));
  copy_values(f, v.data());
  return v;
}
}  // namespace

struct Participant::Impl {
  Impl(std::string name, CouplingConfig config, ParticipantOptions options);
  ~Impl();

  void set_mesh(const std::string& mesh, std::span<const double> coords, std::span<const std::array<int, 2>> segments);
  const MeshView& mesh(const std::string& name) const;
  void initialize();
  double max_time_step_size() const { return window_start_ + window_size_ - t_; }
  void write_data(const std::string& mesh, const std::string& data, std::span<const double> values);
  void read_data(const std::string& mesh, const std::string& data, std::span<double> values) const;
  void advance(double dt);
  void finalize();
  void abort(const std::string& reason);
  void request_window_cutback(double factor, const std::string& reason);
  void reject_if_converged(const std::string& reason);
  bool is_controller() const { return name_ == config_.controller_name(); }

  const DataConfig& checked_data(const std::string& mesh, const std::string& data) const;
  std::vector<std::string> peers() const;
  void controller_initialize();
  void member_initialize();
  void complete_window_controller();
  void complete_window_member();
  // The named steps of complete_window_controller.
  struct IterationOutputs {
    std::map<std::string, Eigen::VectorXd> values;  // every data set as written in this iteration
    bool topology_changed = false;
    double cutback = 0;
    std::string cutback_reason, unacceptable;
  };
  IterationOutputs gather_outputs();
  wire::Status tell_peers(const Controller::Decision& dec);  // the decision and the next inputs
  void observe(const Controller::Decision& dec, double accel_s);
  void apply(const wire::Status& s);
  void receive_first_data();  // serial controller: the first participant's outputs
  wire::DataExchange my_exchange();

  std::string name_;
  CouplingConfig config_;
  ParticipantOptions options_;
  std::unique_ptr<Channel> channel_;
  std::unique_ptr<Controller> controller_;
  std::function<void(const IterationEvent&)> observer_;
  std::map<std::string, MeshView> meshes_;
  std::map<std::string, Eigen::VectorXd> read_, written_, restart_values_;
  std::map<std::string, Eigen::VectorXd> member_outputs_;  // serial controller: first's outputs
  bool initialized_ = false, finalized_ = false, ongoing_ = true;
  bool write_checkpoint_ = false, read_checkpoint_ = false, window_complete_ = false;
  bool topology_changed_ = false;
  double cutback_factor_ = 0;
  std::string cutback_reason_, unacceptable_reason_;
  double t_ = 0, window_start_ = 0, window_size_ = 0;
  int window_ = 0, iteration_ = 0;
  mutable ParticipantReport report_;
  double last_advance_end_ = -1;
  double iteration_solve_s_ = 0;                // this participant's solver time in this iteration
  std::map<std::string, double> peer_solve_s_;  // controller: every participant's, this iteration
  double last_decision_ = -1;                   // controller: when the previous iteration was decided
  Logger log_;
};

namespace {
wire::Status::Action to_wire(Controller::Action a) {
  switch (a) {
    case Controller::Action::iterate:
      return wire::Status::ITERATE;
    case Controller::Action::window_done:
      return wire::Status::WINDOW_DONE;
    case Controller::Action::cutback:
      return wire::Status::CUTBACK;
    case Controller::Action::abort:
      return wire::Status::ABORT;
  }
  return wire::Status::ABORT;
}
}  // namespace

std::string run_id_from_environment() {
  const std::string& id = RunContext::get().run_id;
  if (id.empty())
    throw CouplingError(
        "no run id: set ASPERITY_RUN_ID to the same value for every participant "
        "of a run (the orchestrator does this)");
  return id;
}

Participant::Impl::Impl(std::string name, CouplingConfig config, ParticipantOptions options)
    : name_(std::move(name)), config_(std::move(config)), options_(std::move(options)), log_("coupling:" + name_) {
  config_.validate();
  if (std::find(config_.participants.begin(), config_.participants.end(), name_) == config_.participants.end())
    throw CouplingError("'" + name_ + "' is not a participant of this coupling" +
                        did_you_mean(name_, config_.participants) + " (participants: " + join(config_.participants) +
                        ")");
  if (options_.run_id.empty()) options_.run_id = run_id_from_environment();
}

Participant::Impl::~Impl() {
  if (channel_ && !finalized_)
    channel_->close(true, "participant '" + name_ + "' stopped before finalize() (it failed)");
}

void Participant::Impl::set_mesh(const std::string& mesh, std::span<const double> coords,
                                 std::span<const std::array<int, 2>> segments) {
  const MeshConfig& mc = config_.mesh_config(mesh);
  if (mc.owner != name_)
    throw CouplingError("mesh '" + mesh + "' is owned by '" + mc.owner + "'; '" + name_ +
                        "' receives it at initialize() and cannot define it");
  if (initialized_) throw CouplingError("set_mesh('" + mesh + "') after initialize()");
  if (coords.size() % size_t(mc.dim) != 0)
    throw CouplingError("mesh '" + mesh + "': " + std::to_string(coords.size()) +
                        " coordinates are not a multiple of its dimension " + std::to_string(mc.dim));
  MeshView m;
  m.dim = mc.dim;
  m.coords.assign(coords.begin(), coords.end());
  for (const auto& s : segments) {
    for (int k : s)
      if (k < 0 || k >= m.n_nodes())
        throw CouplingError("mesh '" + mesh + "': segment refers to node " + std::to_string(k) + " of " +
                            std::to_string(m.n_nodes()));
    m.segments.push_back(s);
  }
  meshes_[mesh] = std::move(m);
}

const MeshView& Participant::Impl::mesh(const std::string& name) const {
  auto it = meshes_.find(name);
  if (it == meshes_.end())
    throw CouplingError("mesh '" + name + "' is not known to '" + name_ + "' (meshes arrive at initialize())");
  return it->second;
}

std::vector<std::string> Participant::Impl::peers() const {
  if (!is_controller()) return {config_.controller_name()};
  std::vector<std::string> out;
  for (const auto& p : config_.participants)
    if (p != name_) out.push_back(p);
  return out;
}

const DataConfig& Participant::Impl::checked_data(const std::string& mesh, const std::string& data) const {
  const DataConfig& d = config_.data_config(data);
  if (d.mesh != mesh) throw CouplingError("data '" + data + "' lives on mesh '" + d.mesh + "', not on '" + mesh + "'");
  return d;
}

void Participant::Impl::write_data(const std::string& mesh, const std::string& data, std::span<const double> values) {
  const DataConfig& d = checked_data(mesh, data);
  if (d.writer != name_)
    throw CouplingError("'" + name_ + "' cannot write data '" + data + "': its writer is '" + d.writer + "'");
  auto m = meshes_.find(mesh);
  if (m == meshes_.end())
    throw CouplingError("write_data('" + data + "') before mesh '" + mesh +
                        "' is known (initial data only on meshes this participant owns)");
  const size_t n = size_t(d.values(m->second.n_nodes()));
  if (values.size() != n)
    throw CouplingError("write_data('" + data + "'): " + std::to_string(values.size()) + " values given, mesh '" +
                        mesh + "' needs " + std::to_string(n) + " (" + std::to_string(m->second.n_nodes()) +
                        " nodes x " + std::to_string(d.components) + (d.square() ? ", squared)" : ")"));
  written_[data] = Eigen::Map<const Eigen::VectorXd>(values.data(), Eigen::Index(n));
}

void Participant::Impl::read_data(const std::string& mesh, const std::string& data, std::span<double> values) const {
  const DataConfig& d = checked_data(mesh, data);
  if (std::find(d.readers.begin(), d.readers.end(), name_) == d.readers.end())
    throw CouplingError("'" + name_ + "' does not read data '" + data + "' (readers: " + join(d.readers) + ")");
  auto it = read_.find(data);
  if (it == read_.end()) throw CouplingError("read_data('" + data + "') before initialize()");
  if (values.size() != size_t(it->second.size()))
    throw CouplingError("read_data('" + data + "'): buffer of " + std::to_string(values.size()) +
                        " values, the data has " + std::to_string(it->second.size()));
  std::copy(it->second.data(), it->second.data() + it->second.size(), values.begin());
}

void Participant::Impl::reject_if_converged(const std::string& reason) {
  if (unacceptable_reason_.empty()) unacceptable_reason_ = name_ + ": " + reason;
}

void Participant::Impl::request_window_cutback(double factor, const std::string& reason) {
  if (!(factor > 0 && factor < 1)) throw CouplingError("cut-back factor must be in (0, 1)");
  cutback_factor_ = cutback_factor_ > 0 ? std::min(cutback_factor_, factor) : factor;
  cutback_reason_ = name_ + ": " + reason;
}

void Participant::Impl::initialize() {
  if (initialized_) throw CouplingError("initialize() called twice");
  for (const auto& m : config_.meshes)
    if (m.owner == name_ && !meshes_.count(m.name))
      throw CouplingError("'" + name_ + "' owns mesh '" + m.name + "': call set_mesh() before initialize()");
  ChannelOptions co;
  co.run_id = options_.run_id;
  co.peer_timeout_s = config_.peer_timeout_s;
  co.discovery_timeout_s = options_.discovery_timeout_s;
  RunKeys keys;  // a participant placed on a host of a multi-host run has them
  if (!options_.in_process && !RunContext::get().curve_keys.empty()) keys = RunKeys::load(RunContext::get().curve_keys);
  co.placement = keys.placement;
  std::unique_ptr<Transport> transport;
  if (options_.in_process) {
    transport = make_inproc_transport(name_, options_.run_id);
  } else {
    ZmqTransportOptions to;
    to.name = name_;
    to.loopback = options_.host;
    to.network_address = RunContext::get().bind_address;
    to.keys = keys;
    if (const char* d = std::getenv("ASPERITY_TEST_NETWORK_DELAY_MS")) to.network_delay_s = std::atof(d) / 1000;
    transport = make_zmq_transport(to);
  }
  auto discovery = options_.in_process ? make_inproc_discovery(options_.run_id) : make_dds_discovery(options_.run_id);
  channel_ = std::make_unique<Channel>(name_, co, std::move(transport), std::move(discovery));
  try {
    channel_->announce();
    channel_->connect(peers());
    t_ = window_start_ = config_.start_time;
    window_size_ = std::min(config_.window_size, config_.end_time - config_.start_time);
    if (is_controller()) controller_initialize();
    else member_initialize();
  } catch (const CouplingError& e) {
    channel_->close(true, name_ + ": " + e.what());
    finalized_ = true;
    throw;
  }
  write_checkpoint_ = config_.implicit();
  initialized_ = true;
  last_advance_end_ = now_s();
  std::string peers_text;
  for (const auto& p : peers()) peers_text += (peers_text.empty() ? "" : ", ") + p;
  log_.info(std::string(to_string(config_.scheme)) + (is_controller() ? " controller" : "") + ", connected to " +
            peers_text + " (run " + options_.run_id + ")");
}

void Participant::Impl::member_initialize() {
  wire::Envelope hello;
  wire::Hello* h = hello.mutable_hello();
  h->set_pid(getpid());
  h->set_host(this_host());
  h->set_config_digest(config_.digest());
  for (const auto& [name, m] : meshes_) to_wire(name, m, *h->add_meshes());
  for (const auto& [name, v] : written_) add_field(h->mutable_initial_data(), name, v);
  const std::string& c = config_.controller_name();
  channel_->send(c, hello);
  wire::Envelope w = channel_->receive(c, "the welcome (meshes and initial data)");
  if (!w.has_welcome()) throw ProtocolError("expected a welcome from '" + c + "'");
  for (const auto& m : w.welcome().meshes())
    if (!meshes_.count(m.name())) meshes_[m.name()] = from_wire(m);
  for (const auto& f : w.welcome().read_data()) read_[f.name()] = values_of(f);
}

void Participant::Impl::controller_initialize() {
  std::map<std::string, Eigen::VectorXd> initial = written_;
  for (const auto& p : peers()) {
    wire::Envelope m = channel_->receive(p, "its hello");
    if (!m.has_hello()) throw ProtocolError("expected a hello from '" + p + "'");
    if (m.hello().config_digest() != config_.digest())
      throw CouplingError("participant '" + p + "' uses a different coupling configuration than '" + name_ +
                          "': give every participant the same coupling section");
    for (const auto& mesh : m.hello().meshes()) {
      if (config_.mesh_config(mesh.name()).owner != p)
        throw ProtocolError("'" + p + "' sent mesh '" + mesh.name() + "', which it does not own");
      meshes_[mesh.name()] = from_wire(mesh);
    }
    for (const auto& f : m.hello().initial_data()) {
      if (config_.data_config(f.name()).writer != p)
        throw ProtocolError("'" + p + "' sent initial data '" + f.name() + "', which it does not write");
      initial[f.name()] = values_of(f);
    }
  }
  std::map<std::string, int> sizes;
  for (const auto& d : config_.data) {
    auto m = meshes_.find(d.mesh);
    if (m == meshes_.end()) throw CouplingError("mesh '" + d.mesh + "' was not defined by its owner");
    check_square_size(d, m->second.n_nodes());
    sizes[d.name] = int(d.values(m->second.n_nodes()));
    // A restart: data without initial values from its writer (on a mesh the writer does not own)
    // starts from the restarted window's end, unless the mesh changed (then from zero).
    auto r = restart_values_.find(d.name);
    if (!initial.count(d.name) && r != restart_values_.end() && r->second.size() == sizes[d.name])
      initial[d.name] = r->second;
    auto i = initial.find(d.name);
    if (i != initial.end() && i->second.size() != sizes[d.name])
      throw ProtocolError("initial data '" + d.name + "' has " + std::to_string(i->second.size()) +
                          " values, expected " + std::to_string(sizes[d.name]));
  }
  controller_ = std::make_unique<Controller>(config_, sizes, initial);
  // The first iteration's wall time starts before the peers can start solving: set after the
  // welcome, a peer's first solve could begin before it (wall < the sum of the solves).
  last_decision_ = now_s();
  for (const auto& p : peers()) {
    wire::Envelope w;
    for (const auto& [name, m] : meshes_) to_wire(name, m, *w.mutable_welcome()->add_meshes());
    for (const auto& d : config_.data)
      if (std::count(d.readers.begin(), d.readers.end(), p))
        add_field(w.mutable_welcome()->mutable_read_data(), d.name, controller_->input(d.name));
    channel_->send(p, w);
  }
  for (const auto& d : config_.data)
    if (std::count(d.readers.begin(), d.readers.end(), name_)) read_[d.name] = controller_->input(d.name);
  if (config_.serial()) receive_first_data();
}

wire::DataExchange Participant::Impl::my_exchange() {
  wire::DataExchange ex;
  ex.set_window(uint64_t(window_));
  ex.set_iteration(uint32_t(iteration_));
  for (const auto& d : config_.data) {
    if (d.writer != name_) continue;
    auto it = written_.find(d.name);
    if (it == written_.end())
      throw CouplingError("'" + name_ + "' did not write data '" + d.name + "' before advance()");
    add_field(ex.mutable_fields(), d.name, it->second);
  }
  ex.set_topology_changed(topology_changed_);
  ex.set_cutback_factor(cutback_factor_);
  ex.set_cutback_reason(cutback_reason_);
  ex.set_unacceptable_reason(unacceptable_reason_);
  ex.set_solve_s(iteration_solve_s_);
  return ex;
}

void Participant::Impl::receive_first_data() {
  const std::string& f = config_.first;
  char what[96];
  std::snprintf(what, sizeof what, "its data of window %d, iteration %d", window_ + 1, iteration_ + 1);
  wire::Envelope m = channel_->receive(f, what);
  if (!m.has_data()) throw ProtocolError("expected data from '" + f + "'");
  const wire::DataExchange& ex = m.data();
  if (int(ex.window()) != window_ || int(ex.iteration()) != iteration_)
    throw ProtocolError("'" + f + "' sent data of window " + std::to_string(ex.window() + 1) + " iteration " +
                        std::to_string(ex.iteration() + 1) + ", expected window " + std::to_string(window_ + 1) +
                        " iteration " + std::to_string(iteration_ + 1));
  member_outputs_.clear();
  for (const auto& fld : ex.fields()) {
    const DataConfig& d = config_.data_config(fld.name());
    if (d.writer != f) throw ProtocolError("'" + f + "' sent data '" + fld.name() + "' it does not write");
    check_field_size(fld, size_t(controller_->input(fld.name()).size()), f);
    member_outputs_[fld.name()] = values_of(fld);
    if (std::count(d.readers.begin(), d.readers.end(), name_)) read_[fld.name()] = member_outputs_[fld.name()];
  }
  topology_changed_ = topology_changed_ || ex.topology_changed();
  if (ex.cutback_factor() > 0) cutback_factor_ = ex.cutback_factor(), cutback_reason_ = ex.cutback_reason();
  if (unacceptable_reason_.empty()) unacceptable_reason_ = ex.unacceptable_reason();
  peer_solve_s_[f] = ex.solve_s();
}

void Participant::Impl::advance(double dt) {
  if (!initialized_) throw CouplingError("advance() before initialize()");
  if (!ongoing_) throw CouplingError("advance() after the coupling ended");
  if (!(dt > 0)) throw CouplingError("advance(dt): dt must be positive, got " + std::to_string(dt));
  const double remaining = max_time_step_size();
  if (dt > remaining * (1 + 1e-10) + 1e-14)
    throw CouplingError("advance(" + std::to_string(dt) + ") steps past the end of the time window (" +
                        std::to_string(remaining) + " left): use max_time_step_size()");
  const double t0 = now_s();
  report_.solver_s += t0 - last_advance_end_;
  iteration_solve_s_ += t0 - last_advance_end_;
  t_ += dt;
  read_checkpoint_ = false;
  write_checkpoint_ = false;
  if (window_start_ + window_size_ - t_ > 1e-10 * window_size_) {
    window_complete_ = false;  // a step inside the window: nothing to exchange yet
    last_advance_end_ = now_s();
    return;
  }
  t_ = window_start_ + window_size_;
  window_complete_ = true;
  try {
    if (is_controller()) complete_window_controller();
    else complete_window_member();
  } catch (const CouplingError& e) {
    channel_->close(true, name_ + ": " + e.what());
    finalized_ = true;
    ongoing_ = false;
    throw;
  }
  last_advance_end_ = now_s();
  report_.coupling_s += last_advance_end_ - t0;
  iteration_solve_s_ = 0;
  report_.bytes_sent = channel_->bytes_sent();
}

void Participant::Impl::complete_window_member() {
  wire::Envelope m;
  *m.mutable_data() = my_exchange();
  const std::string& c = config_.controller_name();
  channel_->send(c, m);
  char what[96];
  std::snprintf(what, sizeof what, "the status of window %d, iteration %d", window_ + 1, iteration_ + 1);
  wire::Envelope s = channel_->receive(c, what);
  if (!s.has_status()) throw ProtocolError("expected a status from '" + c + "'");
  for (const auto& f : s.status().fields()) {
    const DataConfig& d = config_.data_config(f.name());
    if (!std::count(d.readers.begin(), d.readers.end(), name_))
      throw ProtocolError("'" + c + "' sent data '" + f.name() + "', which '" + name_ + "' does not read");
    check_field_size(f, size_t(read_[f.name()].size()), c);
    read_[f.name()] = values_of(f);
  }
  apply(s.status());
}

Participant::Impl::IterationOutputs Participant::Impl::gather_outputs() {
  IterationOutputs o;
  for (const auto& d : config_.data)
    if (d.writer == name_) {
      auto it = written_.find(d.name);
      if (it == written_.end())
        throw CouplingError("'" + name_ + "' did not write data '" + d.name + "' before advance()");
      o.values[d.name] = it->second;
    }
  o.topology_changed = topology_changed_;
  o.cutback = cutback_factor_;
  o.cutback_reason = cutback_reason_;
  o.unacceptable = unacceptable_reason_;
  if (config_.serial()) {
    for (const auto& [k, v] : member_outputs_) o.values[k] = v;
    return o;
  }
  for (const auto& p : peers()) {
    char what[96];
    std::snprintf(what, sizeof what, "its data of window %d, iteration %d", window_ + 1, iteration_ + 1);
    wire::Envelope m = channel_->receive(p, what);
    if (!m.has_data()) throw ProtocolError("expected data from '" + p + "'");
    const wire::DataExchange& ex = m.data();
    if (int(ex.window()) != window_ || int(ex.iteration()) != iteration_)
      throw ProtocolError("'" + p + "' is at window " + std::to_string(ex.window() + 1) + " iteration " +
                          std::to_string(ex.iteration() + 1) + ", the controller at window " +
                          std::to_string(window_ + 1) + " iteration " + std::to_string(iteration_ + 1));
    for (const auto& f : ex.fields()) {
      if (config_.data_config(f.name()).writer != p)
        throw ProtocolError("'" + p + "' sent data '" + f.name() + "' it does not write");
      check_field_size(f, size_t(controller_->input(f.name()).size()), p);
      o.values[f.name()] = values_of(f);
    }
    o.topology_changed = o.topology_changed || ex.topology_changed();
    peer_solve_s_[p] = ex.solve_s();
    if (ex.cutback_factor() > 0 && (o.cutback == 0 || ex.cutback_factor() < o.cutback))
      o.cutback = ex.cutback_factor(), o.cutback_reason = ex.cutback_reason();
    if (o.unacceptable.empty()) o.unacceptable = ex.unacceptable_reason();
  }
  return o;
}

void Participant::Impl::complete_window_controller() {
  const IterationOutputs o = gather_outputs();
  peer_solve_s_[name_] = iteration_solve_s_;
  const double t_decide = now_s();
  const Controller::Decision dec =
      controller_->iterate(o.values, o.topology_changed, o.cutback, o.cutback_reason, o.unacceptable);
  const double accel_s = now_s() - t_decide;
  const wire::Status s = tell_peers(dec);
  // Parallel: the controller reads what the controller decided, like everyone. Serial: only its own
  // data comes back this way; the first participant's data arrive with its next exchange.
  for (const auto& d : config_.data)
    if (std::count(d.readers.begin(), d.readers.end(), name_) && (!config_.serial() || d.writer == name_))
      read_[d.name] = controller_->input(d.name);
  observe(dec, accel_s);
  apply(s);
  if (config_.serial() && ongoing_) receive_first_data();
}

wire::Status Participant::Impl::tell_peers(const Controller::Decision& dec) {
  wire::Status s;
  s.set_window(uint64_t(window_));
  s.set_iteration(uint32_t(iteration_));
  s.set_action(to_wire(dec.action));
  s.set_reason(dec.reason);
  s.set_coupling_done(controller_->done());
  s.set_next_window_size(controller_->window_size());
  for (const auto& p : peers()) {
    wire::Envelope m;
    *m.mutable_status() = s;
    for (const auto& d : config_.data)
      if (std::count(d.readers.begin(), d.readers.end(), p))
        add_field(m.mutable_status()->mutable_fields(), d.name, controller_->input(d.name));
    channel_->send(p, m);
  }
  return s;
}

void Participant::Impl::observe(const Controller::Decision& dec, double accel_s) {
  const double now = now_s();
  const double wall = now - last_decision_;
  last_decision_ = now;
  if (!observer_) return;
  const std::vector<WindowRecord>& records = controller_->records();
  const WindowRecord* rec = &records.back();
  for (auto r = records.rbegin(); r != records.rend(); ++r)
    if (r->window == window_) {
      rec = &*r;  // the window just decided, not the one it opened
      break;
    }
  IterationEvent e;
  e.window_done = dec.action == Controller::Action::window_done;
  e.converged = e.window_done && dec.reason.empty();
  e.window = window_ + 1;
  e.iteration = iteration_ + 1;
  e.t = e.window_done ? window_start_ + window_size_ : window_start_;
  e.end = config_.end_time;
  for (const auto& m : rec->measures) e.residuals.emplace_back(m.data, m.norm > 0 ? m.change / m.norm : m.change);
  // Times of this iteration: every participant's solve, the acceleration, and the wall time
  // since the previous decision (serial: the solves run one after the other within it).
  e.solve_s = peer_solve_s_;
  e.acceleration_s = accel_s;
  e.wall_s = wall;
  observer_(e);
}

void Participant::Impl::apply(const wire::Status& s) {
  topology_changed_ = false;
  cutback_factor_ = 0;
  cutback_reason_.clear();
  unacceptable_reason_.clear();
  switch (s.action()) {
    case wire::Status::ITERATE:
      if (!s.reason().empty()) log_.warn(s.reason());
      read_checkpoint_ = true;
      t_ = window_start_;
      ++iteration_;
      break;
    case wire::Status::CUTBACK:
      log_.warn("window " + std::to_string(window_ + 1) + " restarts with size " +
                std::to_string(s.next_window_size()) + ": " + s.reason());
      read_checkpoint_ = true;
      t_ = window_start_;
      window_size_ = s.next_window_size();
      iteration_ = 0;
      break;
    case wire::Status::WINDOW_DONE: {
      if (!s.reason().empty()) log_.warn(s.reason() + " (continuing: allow_unconverged)");
      int its = int(s.iteration()) + 1;
      report_.iterations.push_back(its);
      report_.windows += 1;
      report_.iterations_total += its;
      report_.iterations_max = std::max(report_.iterations_max, its);
      window_start_ = t_;
      ++window_;
      iteration_ = 0;
      if (s.coupling_done()) {
        ongoing_ = false;
      } else {
        window_size_ = s.next_window_size();
        write_checkpoint_ = config_.implicit();
      }
      break;
    }
    case wire::Status::ABORT:
      ongoing_ = false;
      throw ConvergenceError("coupling stopped: " + s.reason());
    default:
      throw ProtocolError("unknown coupling action " + std::to_string(int(s.action())));
  }
}

void Participant::Impl::finalize() {
  if (finalized_) return;
  finalized_ = true;
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "finished: %d windows, %d coupling iterations (mean %.2f, max %d); %.3f s in the "
                "solver, %.3f s in coupling",
                report_.windows, report_.iterations_total,
                report_.windows ? double(report_.iterations_total) / report_.windows : 0.0, report_.iterations_max,
                report_.solver_s, report_.coupling_s);
  log_.info(buf);
  if (channel_) channel_->close(false, "finished");
}

void Participant::Impl::abort(const std::string& reason) {
  if (finalized_) return;
  finalized_ = true;
  if (channel_) channel_->close(true, name_ + ": " + reason);
}

// The public API forwards to the implementation.
Participant::Participant(std::string name, CouplingConfig config, ParticipantOptions options)
    : impl_(std::make_unique<Impl>(std::move(name), std::move(config), std::move(options))) {}
Participant::~Participant() = default;
void Participant::set_mesh(const std::string& mesh, std::span<const double> coords,
                           std::span<const std::array<int, 2>> segments) {
  impl_->set_mesh(mesh, coords, segments);
}
void Participant::initialize() { impl_->initialize(); }
void Participant::set_restart_values(std::map<std::string, std::vector<double>> values) {
  if (impl_->initialized_) throw CouplingError("set_restart_values() after initialize()");
  for (auto& [name, v] : values) {
    impl_->config_.data_config(name);  // throws for data the configuration does not know
    impl_->restart_values_[name] = Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
  }
}
std::map<std::string, std::vector<double>> Participant::window_values() const {
  std::map<std::string, std::vector<double>> out;
  if (!impl_->controller_) return out;
  for (const auto& [name, v] : impl_->controller_->window_values()) out[name].assign(v.data(), v.data() + v.size());
  return out;
}
const MeshView& Participant::mesh(const std::string& name) const { return impl_->mesh(name); }
bool Participant::knows_mesh(const std::string& name) const { return impl_->meshes_.count(name) > 0; }
bool Participant::is_coupling_ongoing() const { return impl_->ongoing_; }
double Participant::max_time_step_size() const { return impl_->max_time_step_size(); }
bool Participant::is_time_window_complete() const { return impl_->window_complete_; }
bool Participant::requires_writing_checkpoint() const { return impl_->write_checkpoint_; }
bool Participant::requires_reading_checkpoint() const { return impl_->read_checkpoint_; }
void Participant::write_data(const std::string& mesh, const std::string& data, std::span<const double> values) {
  impl_->write_data(mesh, data, values);
}
void Participant::read_data(const std::string& mesh, const std::string& data, std::span<double> values) const {
  impl_->read_data(mesh, data, values);
}
void Participant::advance(double dt) { impl_->advance(dt); }
void Participant::finalize() { impl_->finalize(); }
void Participant::abort(const std::string& reason) { impl_->abort(reason); }
void Participant::mark_topology_changed() { impl_->topology_changed_ = true; }
void Participant::request_window_cutback(double factor, const std::string& reason) {
  impl_->request_window_cutback(factor, reason);
}
void Participant::reject_if_converged(const std::string& reason) { impl_->reject_if_converged(reason); }
double Participant::time() const { return impl_->t_; }
int Participant::window() const { return impl_->window_; }
int Participant::iteration() const { return impl_->iteration_; }
const ParticipantReport& Participant::report() const {
  if (impl_->controller_) impl_->report_.records = impl_->controller_->records();
  return impl_->report_;
}
bool Participant::is_controller() const { return impl_->is_controller(); }
const std::string& Participant::name() const { return impl_->name_; }
const CouplingConfig& Participant::config() const { return impl_->config_; }
void Participant::set_iteration_observer(std::function<void(const IterationEvent&)> observer) {
  impl_->observer_ = std::move(observer);
}

}  // namespace asperity::coupling
