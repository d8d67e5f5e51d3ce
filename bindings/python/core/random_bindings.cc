// swarmsim.core.random: the one random-stream family of swarmsim (core/random.h),
// so that Python modules draw from streams keyed like every C++ component's.
#include "bindings.h"
#include "swarmsim/core/random.h"

namespace swarmsim::python {

using namespace pybind11::literals;

void BindRandom(py::module_& m) {
  py::enum_<StreamComponent>(m, "StreamComponent", "Which component draws; part of every key.")
      .value("ENGINE", StreamComponent::kEngine, "sensors, wind")
      .value("NETSIM", StreamComponent::kNetsim, "MAC, propagation, packet errors, traffic")
      .value("VISION", StreamComponent::kVision, "camera noise and exposure, ground texture")
      .value("WORLD", StreamComponent::kWorld, "synthetic terrain")
      .value("PLANNING", StreamComponent::kPlanning, "random formations and assignments")
      .value("MODULE", StreamComponent::kModule,
             "algorithm modules' own streams (entity = module index << 32 | UAV)")
      .value("BUS", StreamComponent::kBus, "injected bus loss (testing)");

  py::class_<RandomStream>(m, "RandomStream",
                           "A deterministic random stream with bit-stable distributions "
                           "(xoshiro256++); copy.copy continues the same sequence independently.")
      .def(py::init<std::uint64_t>(), "key"_a, "The stream of an already derived `key`.")
      .def_static(
          "key",
          [](std::uint64_t seed, StreamComponent component, std::uint32_t purpose,
             std::uint64_t entity, std::uint64_t counter) {
            return RandomStream::Key(seed, component, purpose, entity, counter);
          },
          "seed"_a, "component"_a, "purpose"_a, "entity"_a = 0, "counter"_a = 0,
          "The key of stream (seed, component, purpose, entity, counter) (core/random.h).")
      .def("__copy__", [](const RandomStream& s) { return RandomStream(s); })
      .def("next_u64", &RandomStream::NextU64, "Next raw 64-bit output.")
      .def(
          "uniform", [](RandomStream& s, double lo, double hi) { return s.Uniform(lo, hi); },
          "lo"_a = 0.0, "hi"_a = 1.0, "Uniform in [lo, hi) (53 random bits).")
      .def("uniform_int", &RandomStream::UniformInt, "n"_a,
           "Uniform integer in [0, n), without modulo bias; n >= 1.")
      .def(
          "normal",
          [](RandomStream& s, double mean, double sigma) { return mean + sigma * s.Normal(); },
          "mean"_a = 0.0, "sigma"_a = 1.0, "Normal N(mean, sigma^2) (Marsaglia's polar method).")
      .def("exponential", &RandomStream::Exponential, "mean"_a, "Exponential with mean `mean`.")
      .def("gamma", &RandomStream::Gamma, "shape"_a, "Gamma(shape, scale 1); shape > 0.");
}

}  // namespace swarmsim::python
