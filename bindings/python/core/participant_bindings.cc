// swarmsim.core.cosim: a Python program as a co-simulation participant, through the
// C++ participant (interface/include/swarmsim/cosim/): the lockstep, the transports
// (shared memory, LCM), resends and bus loss are the C++ ones. Python supplies the
// model: a swarmsim.core.agent.AgentHost, or any object with subscriptions(),
// step(window, inputs, out), done() and metrics() (a raw participant).
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "bindings.h"
#include "python_calls.h"
#include "swarmsim/agent/agent_host.h"
#include "swarmsim/cosim/participant.h"
#include "swarmsim/cosim/participant_main.h"
#include "swarmsim/interface/channels.h"

namespace swarmsim::python {

using namespace pybind11::literals;

namespace {

py::bytes Bytes(const std::vector<std::uint8_t>& data) {
  return {reinterpret_cast<const char*>(data.data()), data.size()};
}

// The participant's model: a bound C++ model (an AgentHost built in Python) is stepped
// directly, without the GIL; any other Python object through its methods, with it.
class HeldModel : public cosim::Model {
 public:
  explicit HeldModel(py::object model) : model_(std::move(model)) {
    if (py::isinstance<cosim::Model>(model_.get())) native_ = model_.get().cast<cosim::Model*>();
  }

  std::vector<std::string> Subscriptions() const override {
    if (native_ != nullptr) return native_->Subscriptions();
    return WithPython(
        [&] { return model_.get().attr("subscriptions")().cast<std::vector<std::string>>(); });
  }

  void Step(const cosim::Window& window, const cosim::Inputs& inputs, cosim::Outbox& out) override {
    if (native_ != nullptr) return native_->Step(window, inputs, out);
    WithPython([&] {
      model_.get().attr("step")(window, py::cast(&inputs, py::return_value_policy::reference),
                                py::cast(&out, py::return_value_policy::reference));
    });
  }

  bool Done() const override {
    if (native_ != nullptr) return native_->Done();
    return WithPython([&] { return py::bool_(model_.get().attr("done")()).cast<bool>(); });
  }

  nlohmann::json Metrics() const override {
    if (native_ != nullptr) return native_->Metrics();
    return WithPython([&] { return ToJson(model_.get().attr("metrics")()); });
  }

 private:
  HeldObject model_;
  cosim::Model* native_ = nullptr;  // model_ as a C++ model, if it is one (owned by model_)
};

// A getter of ParticipantContext: field `member` of its participant options.
template <class M>
auto OptionsField(M cosim::ParticipantOptions::*member) {
  return [member](const cosim::ParticipantContext& c) { return c.options.*member; };
}

}  // namespace

void BindCosim(py::module_& m) {
  py::dict channels;
  for (std::string_view c :
       {channels::kSwarmState, channels::kCommands, channels::kRadioTx, channels::kRadioRx,
        channels::kEvents, channels::kFaults, channels::kPhase, channels::kCamera,
        channels::kCameraControl, channels::kSwarmCommand, channels::kMetrics}) {
    channels[py::str(std::string(c))] = std::string(c);
    m.attr(py::str(std::string(c))) = std::string(c);
  }
  m.attr("DATA_CHANNELS") = channels;

  const py::class_<cosim::Model> model_class(
      m, "Model", "A participant's model implemented in C++ (AgentHost).");

  py::class_<cosim::Window>(m, "Window", "The window a step covers.")
      .def(py::init(
               [](std::int64_t step, std::int64_t t_begin_ns, std::int64_t t_end_ns, bool final) {
                 return cosim::Window{step, t_begin_ns, t_end_ns, final};
               }),
           "step"_a, "t_begin_ns"_a, "t_end_ns"_a, "final"_a = false)
      .def_readonly("step", &cosim::Window::step, "step index k, from 0")
      .def_readonly("t_begin_ns", &cosim::Window::t_begin_ns, "window start [ns]")
      .def_readonly("t_end_ns", &cosim::Window::t_end_ns, "window end, exclusive [ns]")
      .def_readonly("final", &cosim::Window::final, "the last window of the run");

  py::class_<cosim_header_t>(m, "Header", "The envelope every data message carries first.")
      .def_readonly("t_ns", &cosim_header_t::t_ns, "simulation time the message refers to [ns]")
      .def_readonly("sender", &cosim_header_t::sender, "participant id of the publisher")
      .def_readonly("step", &cosim_header_t::step, "lockstep step in which it was published")
      .def_readonly("seq", &cosim_header_t::seq,
                    "0-based sequence number per (sender, channel, step)")
      .def("__repr__", [](const cosim_header_t& h) {
        return "Header(t_ns=" + std::to_string(h.t_ns) + ", sender=" + std::to_string(h.sender) +
               ", step=" + std::to_string(h.step) + ", seq=" + std::to_string(h.seq) + ")";
      });

  py::class_<cosim::Message>(m, "Message", "One received data message.")
      .def_readonly("channel", &cosim::Message::channel, "short channel name")
      .def_readonly("header", &cosim::Message::header, "its envelope")
      .def_property_readonly(
          "data", [](const cosim::Message& msg) { return Bytes(msg.bytes); },
          "the whole LCM encoding (bytes)")
      .def(
          "decode",
          [](const cosim::Message& msg, const py::object& lcm_type) {
            return lcm_type.attr("decode")(Bytes(msg.bytes));
          },
          "lcm_type"_a, "The message as `lcm_type` (a class of swarmsim.lcmtypes).");

  py::class_<cosim::Inputs>(m, "Inputs",
                            "The messages of one step, per channel, in input order (valid "
                            "during the step).")
      .def("on", &cosim::Inputs::On, "channel"_a,
           "Messages on `channel`, sorted by (t_ns, sender, seq); empty if none.")
      .def("all", &cosim::Inputs::All, "Every channel that has messages, in name order.");

  py::class_<cosim::Outbox>(m, "Outbox", "What the participant publishes (valid during the step).")
      .def(
          "publish",
          [](cosim::Outbox& out, const std::string& channel, std::int64_t t_ns,
             const py::object& message) {
            const cosim_header_t h = out.NextHeader(channel, t_ns);
            py::object header = message.attr("header");
            header.attr("t_ns") = h.t_ns;
            header.attr("sender") = h.sender;
            header.attr("step") = h.step;
            header.attr("seq") = h.seq;
            const auto encoded = message.attr("encode")().cast<std::string>();
            out.PublishEncoded(channel, h,
                               std::vector<std::uint8_t>(encoded.begin(), encoded.end()));
          },
          "channel"_a, "t_ns"_a, "message"_a,
          "Publishes LCM data message `message` (a swarmsim.lcmtypes object whose first field is "
          "`header`, filled in here) on short channel `channel` at sim time `t_ns` [ns].")
      .def("counts", &cosim::Outbox::counts,
           "Messages published on each channel during the current step, by channel name.");

  py::class_<cosim::ParticipantContext>(
      m, "ParticipantContext", "What a participant program knows when it builds its model.")
      .def_property_readonly("name", OptionsField(&cosim::ParticipantOptions::name),
                             "participant name (the command owner)")
      .def_property_readonly("id", OptionsField(&cosim::ParticipantOptions::id),
                             "participant id (>= 1)")
      .def_property_readonly("run_id", OptionsField(&cosim::ParticipantOptions::run_id),
                             "run id of the bus")
      .def_property_readonly(
          "scenario_path", [](const cosim::ParticipantContext& c) { return c.scenario.path; },
          "the resolved scenario file (scenario.resolved.yaml)")
      .def_readonly("out_dir", &cosim::ParticipantContext::out_dir, "the run's output folder")
      .def_readonly("module_index", &cosim::ParticipantContext::module_index,
                    "index in `modules:` (-1 for a participant that is not a module)");

  m.def(
      "participant_main",
      [](const std::vector<std::string>& args, const std::string& program,
         const std::function<py::object(const cosim::ParticipantContext&)>& make_model) {
        std::vector<std::string> argv_text{program};
        argv_text.insert(argv_text.end(), args.begin(), args.end());
        std::vector<char*> argv;
        argv.reserve(argv_text.size() + 1);
        for (std::string& a : argv_text) argv.push_back(a.data());
        argv.push_back(nullptr);
        py::gil_scoped_release release;
        return cosim::ParticipantMain(static_cast<int>(argv_text.size()), argv.data(), program,
                                      [&make_model](const cosim::ParticipantContext& context) {
                                        return WithPython([&]() -> std::unique_ptr<cosim::Model> {
                                          return std::make_unique<HeldModel>(make_model(context));
                                        });
                                      });
      },
      "args"_a, "program"_a, "make_model"_a,
      "Runs a participant program: parses `args` (the participant flags of docs/cosim.md, "
      "without the program name), builds the model with make_model(context) and runs it in "
      "lockstep on the run's bus (shared memory or LCM) until STOP. The GIL is released while "
      "the participant waits on the bus. Returns the exit code; errors go to stderr as "
      "\"<program>: error: <what>\".");
}

}  // namespace swarmsim::python
