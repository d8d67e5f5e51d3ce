// swarmsim.core.agent: agents written in Python, hosted by the C++ agent host
// (algorithms/common/include/swarmsim/agent/). The host splits the swarm state and
// the receptions by UAV, steps the agents in id order and batches what they do, as
// for every C++ module; a Python agent is any object with step(tick, act), `done`
// (an attribute or a method) and optionally metrics().
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bind_helpers.h"
#include "bindings.h"
#include "python_calls.h"
#include "swarmsim/agent/agent_host.h"
#include "swarmsim/agent/commands.h"
#include "swarmsim/cli/catalogue.h"
#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::python {

using namespace pybind11::literals;

namespace {

py::tuple Tuple(const Vec3& v) { return py::make_tuple(v.x(), v.y(), v.z()); }

// A reception as Python sees it: the payload copied, so that it outlives the tick.
struct ReceivedCopy {
  std::int32_t src;
  TimeNs t_tx_ns;
  TimeNs t_rx_ns;
  py::bytes data;
};

// A tick as Python sees it: copies of the agent's inputs.
struct TickCopy {
  TimeNs t_begin_ns;
  TimeNs t_end_ns;
  agent::OwnState own;
  std::vector<ReceivedCopy> received;
  std::vector<agent::BusCommand> commands;
  std::vector<agent::HandOver> handed_over;
};

// One Python agent, owned by the host.
class HeldAgent : public agent::Agent {
 public:
  explicit HeldAgent(py::object agent) : agent_(std::move(agent)) {}

  void Step(const agent::Tick& tick, agent::Actions& act) override {
    WithPython([&] {
      TickCopy copy{tick.t_begin_ns, tick.t_end_ns, tick.own, {}, tick.commands, tick.handed_over};
      copy.received.reserve(tick.received.size());
      for (const agent::Received& r : tick.received) {
        copy.received.push_back(
            {r.src, r.t_tx_ns, r.t_rx_ns,
             py::bytes(reinterpret_cast<const char*>(r.data.data()), r.data.size())});
      }
      agent_.get().attr("step")(std::move(copy),
                                py::cast(&act, py::return_value_policy::reference));
    });
  }

  bool Done() const override {
    return WithPython([&] {
      py::object done = py::getattr(agent_.get(), "done", py::bool_(false));
      if (PyCallable_Check(done.ptr())) done = done();
      return py::bool_(done).cast<bool>();
    });
  }

  nlohmann::json Metrics() const override {
    return WithPython([&] {
      if (!py::hasattr(agent_.get(), "metrics")) return nlohmann::json::object();
      return ToJson(agent_.get().attr("metrics")());
    });
  }

 private:
  HeldObject agent_;
};

// The summary of a Python module's host: the Python summarise(metrics), which may add
// module-wide metrics to {"agents": [...]}.
agent::AgentHost::Summary PythonSummary(py::object summarise) {
  auto held = std::make_shared<HeldObject>(std::move(summarise));
  return [held](nlohmann::json& metrics) {
    WithPython([&] {
      py::object m = FromJson(metrics);
      held->get()(m);
      metrics = ToJson(m);
    });
  };
}

// Sends the command of `kind` that has no arguments but its id (arm, hold, land).
auto SendSimple(std::int8_t kind) {
  return [kind](agent::Actions& a, TimeNs t_ns, std::int64_t command_id) {
    uav_command_t c = agent::SimpleCommand(kind);
    c.command_id = command_id;
    a.Command(t_ns, c);
  };
}

uav_command_t Command(std::int8_t kind, const py::handle& target_m, double speed_mps,
                      const py::handle& velocity_mps, double altitude_m, std::int64_t command_id) {
  uav_command_t c = agent::SimpleCommand(kind);
  const auto target = target_m.cast<std::vector<double>>();
  const auto velocity = velocity_mps.cast<std::vector<double>>();
  if (target.size() != 3) throw py::value_error("target_m: expected 3 numbers (ENU [m])");
  if (velocity.size() != 3) throw py::value_error("velocity_mps: expected 3 numbers (ENU [m/s])");
  for (int k = 0; k < 3; ++k) {
    c.target_m[k] = target[static_cast<std::size_t>(k)];
    c.velocity_mps[k] = velocity[static_cast<std::size_t>(k)];
  }
  c.speed_mps = speed_mps;
  c.altitude_m = altitude_m;
  c.command_id = command_id;
  return c;
}

void BindInputs(py::module_& m) {
  using agent::OwnState;
  py::class_<OwnState>(m, "OwnState",
                       "The on-board view of the agent's own UAV at the end of the previous "
                       "window (estimates only, never ground truth).")
      .def_readonly("id", &OwnState::id, "UAV id")
      .def_readonly("t_ns", &OwnState::t_ns, "time of this estimate [ns]; -1 = none yet")
      .def_property_readonly("position_m", MemberAs(&OwnState::position_m, Tuple),
                             "GNSS position estimate, ENU [m] (x, y, z)")
      .def_property_readonly("velocity_mps", MemberAs(&OwnState::velocity_mps, Tuple),
                             "velocity estimate, ENU [m/s]")
      .def_property_readonly(
          "attitude_wxyz",
          [](const OwnState& s) {
            return py::make_tuple(s.attitude.w(), s.attitude.x(), s.attitude.y(), s.attitude.z());
          },
          "attitude estimate (IMU), body FLU -> ENU, quaternion (w, x, y, z)")
      .def_readonly("baro_altitude_m", &OwnState::baro_altitude_m, "barometric altitude [m]")
      .def_readonly("battery_soc", &OwnState::battery_soc, "state of charge [0, 1]")
      .def_readonly("mode", &OwnState::mode, "uav_state_t.MODE_*")
      .def_readonly("gnss_valid", &OwnState::gnss_valid, "GNSS fix present")
      .def_readonly("owned", &OwnState::owned, "this module commands the UAV now");

  py::class_<ReceivedCopy>(m, "Received", "A packet the agent's radio received.")
      .def_readonly("src", &ReceivedCopy::src, "sending UAV id")
      .def_readonly("t_tx_ns", &ReceivedCopy::t_tx_ns, "when the sender enqueued it [ns]")
      .def_readonly("t_rx_ns", &ReceivedCopy::t_rx_ns, "when its reception ended [ns]")
      .def_readonly("data", &ReceivedCopy::data, "payload (bytes)");

  py::class_<agent::BusCommand>(m, "BusCommand", "A bus command to the agent's module.")
      .def_readonly("t_ns", &agent::BusCommand::t_ns, "when it was sent [ns]")
      .def_readonly("command", &agent::BusCommand::command, "what to do")
      .def_property_readonly("params", MemberAs(&agent::BusCommand::params, FromJson),
                             "its parameters (dict)");

  py::class_<agent::HandOver>(m, "HandOver", "The agent's UAV handed to this module.")
      .def_readonly("to_module", &agent::HandOver::to_module, "module that commands it now")
      .def_property_readonly("slot_m", MemberAs(&agent::HandOver::slot_m, Tuple),
                             "formation slot, offset from the formation centre, ENU [m]")
      .def_readonly("master_candidates", &agent::HandOver::master_candidates,
                    "UAV ids by distance to the formation centre")
      .def_property_readonly("detail", MemberAs(&agent::HandOver::detail, FromJson),
                             "phase-specific data (dict)");

  py::class_<TickCopy>(m, "Tick", "The window an agent advances through, and its inputs.")
      .def_readonly("t_begin_ns", &TickCopy::t_begin_ns, "window start [ns]")
      .def_readonly("t_end_ns", &TickCopy::t_end_ns, "window end, exclusive [ns]")
      .def_readonly("own", &TickCopy::own, "own UAV, as estimated at t_begin_ns")
      .def_readonly("received", &TickCopy::received,
                    "receptions since the last tick, by (t_rx_ns, src)")
      .def_readonly("commands", &TickCopy::commands,
                    "bus commands to this module since the last tick")
      .def_readonly("handed_over", &TickCopy::handed_over,
                    "hand-overs of this UAV to this module since the last tick");
}

void BindActions(py::module_& m) {
  using agent::Actions;
  const py::tuple zero = py::make_tuple(0.0, 0.0, 0.0);
  py::class_<Actions>(m, "Actions",
                      "What an agent does in one window (valid during its step); times are "
                      "sim time [ns], clamped into the window.")
      .def(
          "send",
          [](Actions& a, TimeNs t_ns, const py::bytes& data, std::int32_t dst) {
            const auto bytes = data.cast<std::string>();
            a.Send(t_ns, std::vector<std::uint8_t>(bytes.begin(), bytes.end()), dst);
          },
          "t_ns"_a, "data"_a, "dst"_a = -1,
          "Broadcasts `data` (bytes) at `t_ns`, or sends it to UAV `dst` if >= 0.")
      .def(
          "command",
          [](Actions& a, TimeNs t_ns, std::int8_t kind, const py::object& target_m,
             double speed_mps, const py::object& velocity_mps, double altitude_m,
             std::int64_t command_id) {
            a.Command(t_ns,
                      Command(kind, target_m, speed_mps, velocity_mps, altitude_m, command_id));
          },
          "t_ns"_a, "kind"_a, py::kw_only(), "target_m"_a = zero, "speed_mps"_a = 0.0,
          "velocity_mps"_a = zero, "altitude_m"_a = 0.0, "command_id"_a = 0,
          "Sends a command of `kind` (uav_command_t.<KIND>) to the agent's own autopilot.")
      .def("arm", SendSimple(uav_command_t::ARM), "t_ns"_a, py::kw_only(), "command_id"_a = 0,
           "Arms the motors.")
      .def(
          "takeoff",
          [](Actions& a, TimeNs t_ns, double altitude_m, std::int64_t command_id) {
            uav_command_t c = agent::SimpleCommand(uav_command_t::TAKEOFF);
            c.altitude_m = altitude_m;
            c.command_id = command_id;
            a.Command(t_ns, c);
          },
          "t_ns"_a, "altitude_m"_a, py::kw_only(), "command_id"_a = 0,
          "Climbs vertically to `altitude_m` above the take-off point [m].")
      .def(
          "goto",
          [](Actions& a, TimeNs t_ns, const py::object& target_m, double speed_mps,
             std::int64_t command_id) {
            a.Command(t_ns, Command(uav_command_t::GOTO, target_m, speed_mps,
                                    py::make_tuple(0.0, 0.0, 0.0), 0.0, command_id));
          },
          "t_ns"_a, "target_m"_a, "speed_mps"_a = 0.0, py::kw_only(), "command_id"_a = 0,
          "Flies to `target_m` (ENU [m]) at `speed_mps` [m/s] (0: the autopilot's default).")
      .def(
          "velocity",
          [](Actions& a, TimeNs t_ns, const py::object& velocity_mps, std::int64_t command_id) {
            a.Command(t_ns, Command(uav_command_t::VELOCITY, py::make_tuple(0.0, 0.0, 0.0), 0.0,
                                    velocity_mps, 0.0, command_id));
          },
          "t_ns"_a, "velocity_mps"_a, py::kw_only(), "command_id"_a = 0,
          "Tracks the ENU velocity `velocity_mps` [m/s] until the next command.")
      .def("hold", SendSimple(uav_command_t::HOLD), "t_ns"_a, py::kw_only(), "command_id"_a = 0,
           "Holds the current position.")
      .def("land", SendSimple(uav_command_t::LAND), "t_ns"_a, py::kw_only(), "command_id"_a = 0,
           "Lands where it is.")
      .def(
          "event",
          [](Actions& a, TimeNs t_ns, const std::string& kind, const py::kwargs& detail) {
            a.Event(t_ns, kind, ToJson(detail));
          },
          "t_ns"_a, "kind"_a, "Logs event `kind` with fields `detail` (JSON-able keywords).")
      .def(
          "module_command",
          [](Actions& a, TimeNs t_ns, const std::string& module, const std::string& command,
             const py::kwargs& params) { a.SendCommand(t_ns, module, command, ToJson(params)); },
          "t_ns"_a, "module"_a, "command"_a,
          "Sends bus command `command` (e.g. \"reconfigure\") with keyword `params` to the module "
          "named `module`: every agent of that module gets it one step later. The host checks it "
          "against the scenario and logs a `command_sent` event.");
}

std::string CommandRefusal(const std::string& scenario_yaml, const std::string& module,
                           const std::string& command) {
  return scenario::CommandRefusal(cli::ScenarioCatalogue(), YAML::Load(scenario_yaml), module,
                                  command);
}

}  // namespace

void BindAgent(py::module_& m) {
  BindInputs(m);
  BindActions(m);
  py::class_<agent::AgentHost, cosim::Model>(
      m, "AgentHost",
      "A module's agents as one participant model: agents[i] drives UAV i. With `scenario` "
      "(the resolved scenario's YAML text) the commands the agents send are checked against "
      "it; `summarise(metrics)` may add module-wide metrics to {\"agents\": [...]}.")
      .def(py::init([](const std::string& module, const py::list& agents,
                       const py::object& summarise, const std::optional<std::string>& scenario) {
             std::vector<std::unique_ptr<agent::Agent>> held;
             for (const py::handle& a : agents) {
               held.push_back(std::make_unique<HeldAgent>(py::reinterpret_borrow<py::object>(a)));
             }
             auto host = std::make_unique<agent::AgentHost>(module, std::move(held));
             if (!summarise.is_none()) host->SummariseWith(PythonSummary(summarise));
             if (scenario) {
               host->CheckCommandsWith(
                   [node = YAML::Load(*scenario)](const std::string& to, const std::string& c) {
                     return scenario::CommandRefusal(cli::ScenarioCatalogue(), node, to, c);
                   });
             }
             return host;
           }),
           "module"_a, "agents"_a, "summarise"_a = py::none(), "scenario"_a = py::none())
      .def(
          "metrics", [](const agent::AgentHost& h) { return FromJson(h.Metrics()); },
          "{\"agents\": [per-agent metrics...]} plus what summarise adds.")
      .def("done", &agent::AgentHost::Done, "True once every agent is done.");

  m.def("command_refusal", &CommandRefusal, "scenario"_a, "module"_a, "command"_a,
        "Why the module named `module` of `scenario` (a resolved scenario's YAML text) cannot "
        "take bus command `command`, from the modules' descriptors; \"\" when it can.");
}

}  // namespace swarmsim::python
