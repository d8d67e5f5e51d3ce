// swarmsim.core.netsim: 802.11a/p frame timing, the NIST OFDM error model and the
// deterministic propagation loss. Scalar arguments named sinr, psdu_bytes, distance_m
// and payload_bytes also take arrays; the result then has their shape.
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "arrays.h"
#include "bind_helpers.h"
#include "bindings.h"
#include "swarmsim/netsim/config.h"
#include "swarmsim/netsim/error_model.h"
#include "swarmsim/netsim/phy.h"
#include "swarmsim/netsim/propagation.h"

namespace swarmsim::python {

using namespace pybind11::literals;

namespace {

using netsim::PhyStandard;

// The standard named by the Python argument `standard`.
PhyStandard ParseStandard(const std::string& name) {
  return netsim::PhyStandardNames().Parse(name, "standard");
}

netsim::Modulation ParseModulation(const std::string& name) {
  using netsim::Modulation;
  if (name == "bpsk") return Modulation::kBpsk;
  if (name == "qpsk") return Modulation::kQpsk;
  if (name == "qam16") return Modulation::kQam16;
  if (name == "qam64") return Modulation::kQam64;
  throw py::value_error("modulation: '" + name + "' is not one of bpsk, qpsk, qam16, qam64");
}

std::string ModulationName(netsim::Modulation m) {
  switch (m) {
    case netsim::Modulation::kBpsk:
      return "bpsk";
    case netsim::Modulation::kQpsk:
      return "qpsk";
    case netsim::Modulation::kQam16:
      return "qam16";
    case netsim::Modulation::kQam64:
      return "qam64";
  }
  return "";
}

std::string CodeRateName(netsim::CodeRate r) {
  switch (r) {
    case netsim::CodeRate::kHalf:
      return "1/2";
    case netsim::CodeRate::kTwoThirds:
      return "2/3";
    case netsim::CodeRate::kThreeQuarters:
      return "3/4";
  }
  return "";
}

py::dict ModeDict(const netsim::OfdmMode& mode) {
  return py::dict("rate_bps"_a = mode.rate_bps,
                  "data_bits_per_symbol"_a = mode.data_bits_per_symbol,
                  "modulation"_a = ModulationName(mode.modulation),
                  "code_rate"_a = CodeRateName(mode.code_rate));
}

// f applied to every element of `x` (real numbers): a float for a scalar, else an
// array of x's shape.
template <typename F>
py::object MapReal(const py::handle& x, std::string_view name, F f) {
  const py::array_t<double> in = ToRealArray(x, name);
  py::array_t<double> out(std::vector<py::ssize_t>(in.shape(), in.shape() + in.ndim()));
  const double* src = in.data();
  double* dst = out.mutable_data();
  for (py::ssize_t i = 0; i < in.size(); ++i) dst[i] = f(src[i]);
  if (in.ndim() == 0) return py::float_(dst[0]);
  return out;
}

// f applied to every element of `x` (integers): an int for a scalar, else an int64
// array of x's shape.
template <typename F>
py::object MapInt(const py::handle& x, std::string_view name, F f) {
  const py::array_t<std::int64_t> in = ToIntArray(x, name);
  py::array_t<std::int64_t> out(std::vector<py::ssize_t>(in.shape(), in.shape() + in.ndim()));
  const std::int64_t* src = in.data();
  std::int64_t* dst = out.mutable_data();
  for (py::ssize_t i = 0; i < in.size(); ++i) dst[i] = f(src[i]);
  if (in.ndim() == 0) return py::int_(dst[0]);
  return out;
}

std::int64_t RequireBytes(std::int64_t bytes, std::string_view name) {
  if (bytes < 0) {
    throw py::value_error(std::string(name) + ": " + std::to_string(bytes) + " bytes, need >= 0");
  }
  return bytes;
}

double RequireSinr(double sinr) {
  if (!(sinr >= 0.0)) {
    throw py::value_error("sinr: " + std::to_string(sinr) + " is not a linear SINR >= 0");
  }
  return sinr;
}

// Throws ValueError("radio.propagation.<key>: ...") for an invalid parameter.
void Validate(const netsim::PropagationParams& p) {
  netsim::ChannelConfig c;
  c.propagation = p;
  netsim::Validate(c);
}

}  // namespace

void BindNetsim(py::module_& m) {
  m.attr("STANDARDS") = NamesOf(netsim::PhyStandardNames());

  m.def(
      "timing",
      [](const std::string& standard) {
        const netsim::PhyTiming t = netsim::TimingOf(ParseStandard(standard));
        return py::dict("slot_ns"_a = t.slot_ns, "sifs_ns"_a = t.sifs_ns,
                        "preamble_ns"_a = t.preamble_ns, "signal_ns"_a = t.signal_ns,
                        "symbol_ns"_a = t.symbol_ns, "bandwidth_hz"_a = t.bandwidth_hz,
                        "cw_min"_a = t.cw_min, "cw_max"_a = t.cw_max);
      },
      "standard"_a,
      "Timing constants of '80211a' (20 MHz) or '80211p' (10 MHz), IEEE 802.11-2016 Table "
      "17-21: a dict of slot_ns, sifs_ns, preamble_ns, signal_ns, symbol_ns, bandwidth_hz, "
      "cw_min, cw_max.");

  m.def(
      "mode",
      [](const std::string& standard, std::int64_t rate_bps) {
        return ModeDict(netsim::ModeOf(ParseStandard(standard), rate_bps));
      },
      "standard"_a, "rate_bps"_a,
      "The OFDM mode of a data rate [bit/s] (802.11a 6–54 Mb/s, 802.11p 3–27 Mb/s): a dict "
      "of rate_bps, data_bits_per_symbol, modulation, code_rate.");

  m.def(
      "basic_mode",
      [](const std::string& standard) {
        return ModeDict(netsim::BasicModeOf(ParseStandard(standard)));
      },
      "standard"_a, "The lowest OFDM mode (6 Mb/s for 802.11a, 3 Mb/s for 802.11p), as mode().");

  m.def(
      "frame_duration_ns",
      [](const std::string& standard, std::int64_t rate_bps, const py::object& psdu_bytes) {
        const PhyStandard s = ParseStandard(standard);
        const netsim::OfdmMode mode = netsim::ModeOf(s, rate_bps);
        return MapInt(psdu_bytes, "psdu_bytes", [&](std::int64_t b) {
          return netsim::FrameDurationNs(s, mode, RequireBytes(b, "psdu_bytes"));
        });
      },
      "standard"_a, "rate_bps"_a, "psdu_bytes"_a,
      "Duration of a PPDU [ns]: T_preamble + T_signal + T_sym·ceil((16 + 8·PSDU + 6) / N_DBPS). "
      "PSDU = payload + 36 B MAC overhead in netsim. psdu_bytes: an int or an integer array.");

  m.def(
      "aifs_ns",
      [](const std::string& standard, int aifsn) {
        if (aifsn < 1) throw py::value_error("aifsn: " + std::to_string(aifsn) + ", need >= 1");
        return netsim::AifsNs(ParseStandard(standard), aifsn);
      },
      "standard"_a, "aifsn"_a = 2, "AIFS = SIFS + aifsn · slot [ns]; aifsn = 2 is DIFS.");

  m.def(
      "eifs_ns",
      [](const std::string& standard) { return netsim::EifsNs(ParseStandard(standard)); },
      "standard"_a, "EIFS = SIFS + DIFS + a 14 B ACK at the basic rate [ns] (94 µs for 802.11a).");

  m.def(
      "ardusim_airtime_ns",
      [](const py::object& payload_bytes) {
        return MapInt(payload_bytes, "payload_bytes", [](std::int64_t b) {
          return netsim::ArdusimAirtimeNs(RequireBytes(b, "payload_bytes"));
        });
      },
      "payload_bytes"_a,
      "ArduSim's 802.11a airtime: 20 µs + 4 µs · ceil((payload + 61) / 3) [ns].");

  m.def(
      "uncoded_ber",
      [](const std::string& modulation, const py::object& sinr) {
        const netsim::Modulation mod = ParseModulation(modulation);
        return MapReal(sinr, "sinr",
                       [&](double x) { return netsim::UncodedBer(mod, RequireSinr(x)); });
      },
      "modulation"_a, "sinr"_a,
      "Uncoded bit error rate of 'bpsk', 'qpsk', 'qam16' or 'qam64' at linear SINR sinr.");

  m.def(
      "chunk_success_rate",
      [](const std::string& standard, std::int64_t rate_bps, const py::object& sinr, double bits) {
        const netsim::OfdmMode mode = netsim::ModeOf(ParseStandard(standard), rate_bps);
        return MapReal(sinr, "sinr", [&](double x) {
          return netsim::ChunkSuccessRate(mode, RequireSinr(x), bits);
        });
      },
      "standard"_a, "rate_bps"_a, "sinr"_a, "bits"_a,
      "Probability that `bits` coded bits at the rate's mode and linear SINR are all decoded "
      "(NIST model: union bound of the convolutional code); 1 for bits <= 0.");

  m.def(
      "packet_error_rate",
      [](const std::string& standard, std::int64_t rate_bps, std::int64_t psdu_bytes,
         const py::object& sinr) {
        const PhyStandard s = ParseStandard(standard);
        const netsim::OfdmMode mode = netsim::ModeOf(s, rate_bps);
        RequireBytes(psdu_bytes, "psdu_bytes");
        return MapReal(sinr, "sinr", [&](double x) {
          return netsim::FramePacketErrorRate(s, mode, psdu_bytes, RequireSinr(x));
        });
      },
      "standard"_a, "rate_bps"_a, "psdu_bytes"_a, "sinr"_a,
      "Packet error rate of a whole frame at constant linear SINR (sinr = 10**(snr_db / 10)), "
      "as netsim's receiver computes it: the SIGNAL field at the basic mode, then the data part.");

  py::class_<netsim::PropagationParams>(
      m, "PropagationParams",
      "Deterministic propagation of dcf_80211 (netsim config.h): PropagationParams(model="
      "'friis', frequency_hz=5.9e9, ...). Fields are the scenario's radio.propagation keys; "
      "the shadowing and Nakagami fields only matter inside the network simulator.")
      .def(py::init([](const py::kwargs& fields) {
             auto p = std::make_unique<netsim::PropagationParams>();
             const py::object self = py::cast(p.get(), py::return_value_policy::reference);
             for (const auto& [key, value] : fields) {
               if (!py::hasattr(self, key)) {
                 throw py::type_error("PropagationParams: unknown field '" +
                                      std::string(py::str(key)) + "'");
               }
               py::setattr(self, key, value);
             }
             return p;
           }),
           "Defaults of netsim (log-distance, n = 3, L0 = 46.6777 dB at 1 m), changed by keyword.")
      .def_property(
          "model",
          MemberAs(&netsim::PropagationParams::model, NameIn(netsim::PathLossModelNames())),
          [](netsim::PropagationParams& p, const std::string& name) {
            p.model = netsim::PathLossModelNames().Parse(name, "radio.propagation.model");
          },
          "'friis', 'log_distance', 'two_ray_ground' or 'three_log_distance'.")
      .def_readwrite("frequency_hz", &netsim::PropagationParams::frequency_hz, "Carrier [Hz].")
      .def_readwrite("system_loss_db", &netsim::PropagationParams::system_loss_db,
                     "Extra Friis / two-ray loss L [dB].")
      .def_readwrite("min_distance_m", &netsim::PropagationParams::min_distance_m,
                     "Shorter distances count as this [m].")
      .def_readwrite("reference_distance_m", &netsim::PropagationParams::reference_distance_m,
                     "d0 of the log-distance models [m].")
      .def_readwrite("reference_loss_db", &netsim::PropagationParams::reference_loss_db,
                     "L0 at d0 [dB].")
      .def_readwrite("exponent", &netsim::PropagationParams::exponent, "Log-distance exponent n.")
      .def_readwrite("three_log_d1_m", &netsim::PropagationParams::three_log_d1_m,
                     "Three-log-distance first breakpoint [m].")
      .def_readwrite("three_log_d2_m", &netsim::PropagationParams::three_log_d2_m,
                     "Three-log-distance second breakpoint [m].")
      .def_readwrite("three_log_n0", &netsim::PropagationParams::three_log_n0,
                     "Exponent over [d0, d1).")
      .def_readwrite("three_log_n1", &netsim::PropagationParams::three_log_n1,
                     "Exponent over [d1, d2).")
      .def_readwrite("three_log_n2", &netsim::PropagationParams::three_log_n2,
                     "Exponent beyond d2.")
      .def_readwrite("antenna_height_m", &netsim::PropagationParams::antenna_height_m,
                     "Added to z for two-ray ground [m].")
      .def("__repr__", [](const netsim::PropagationParams& p) {
        return "PropagationParams(model='" + netsim::PathLossModelNames().Name(p.model) +
               "', frequency_hz=" + std::string(py::repr(py::float_(p.frequency_hz))) + ", ...)";
      });

  m.def(
      "path_loss_at_distance_db",
      [](const netsim::PropagationParams& params, const py::object& distance_m, double height_tx_m,
         double height_rx_m) {
        Validate(params);
        return MapReal(distance_m, "distance_m", [&](double d) {
          return netsim::PathLossAtDistanceDb(params, d, height_tx_m, height_rx_m);
        });
      },
      "params"_a, "distance_m"_a, "height_tx_m"_a = 0.0, "height_rx_m"_a = 0.0,
      "Path loss [dB] at 3-D distance distance_m (a number or an array) with the antennas at "
      "the given heights (two-ray ground only) [m]; no shadowing, fading or buildings.");

  m.def(
      "path_loss_db",
      [](const netsim::PropagationParams& params, const py::object& tx, const py::object& rx) {
        Validate(params);
        const auto t = ToPoints(tx, "tx");
        const auto r = ToPoints(rx, "rx");
        if (t.size() != r.size()) {
          throw py::value_error("rx: " + std::to_string(r.size()) + " positions for " +
                                std::to_string(t.size()) + " in tx, need as many");
        }
        py::array_t<double> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(t.size())});
        double* w = out.mutable_data();
        for (std::size_t i = 0; i < t.size(); ++i) {
          w[i] = netsim::PathLossDb(params, t[i], r[i]);
        }
        return out;
      },
      "params"_a, "tx"_a, "rx"_a,
      "Path loss [dB] of each link tx[i] → rx[i], (n, 3) arrays of ENU positions [m] "
      "(z + antenna_height_m is the antenna height for two-ray ground); an (n,) array.");

  m.def(
      "max_range_m",
      [](const netsim::PropagationParams& params, double budget_db) {
        Validate(params);
        return netsim::MaxRangeM(params, budget_db);
      },
      "params"_a, "budget_db"_a,
      "Smallest distance beyond which the path loss exceeds budget_db for any antenna heights "
      "(netsim's culling range, with its small safety factor) [m].");

  m.def("noise_dbm", &netsim::NoiseDbm, "bandwidth_hz"_a, "noise_figure_db"_a,
        "Thermal noise (−174 dBm/Hz) plus noise figure over bandwidth_hz [dBm].");
}

}  // namespace swarmsim::python
