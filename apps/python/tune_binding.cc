// uavsim.tune(): `uavsim tune` from Python, with the command's arguments (docs/tune.md).
#include "apps/python/tune_binding.h"

#include <pybind11/stl.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/scenario/load_error.h"
#include "sim/tune/tuner.h"

namespace py = pybind11;

namespace uavsim::python {

void addTune(py::module_& m) {
  m.def(
      "tune",
      [](const std::string& scenario, const std::vector<std::string>& params,
         const std::string& objective, long long runs, int budget, const std::string& out,
         const std::vector<std::string>& constraints, int jobs, std::optional<std::uint64_t> seed,
         const std::string& algorithm, long long check_runs, const std::vector<std::string>& set) {
        sim::TuneOptions o;
        o.scenario_path = scenario;
        o.params = params;
        o.objective = objective;
        o.constraints = constraints;
        o.runs = runs;
        o.budget = budget;
        o.jobs = jobs;
        o.seed = seed;
        o.algorithm = algorithm;
        o.check_runs = check_runs;
        o.out_dir = out;
        if (out.empty())
          throw sim::LoadError("out", 0, 0, "expected a folder, got an empty string");
        for (const std::string& s : set) o.sets.push_back(sim::parseOverride(s));
        {
          py::gil_scoped_release release;
          sim::runTune(o);
        }
        std::ifstream in(o.out_dir / "tune.json");
        return py::module_::import("json").attr("loads")(
            std::string(std::istreambuf_iterator<char>(in), {}));
      },
      py::arg("scenario"), py::arg("params"), py::arg("objective"), py::arg("runs"),
      py::arg("budget"), py::arg("out"), py::arg("constraints") = std::vector<std::string>{},
      py::arg("jobs") = 0, py::arg("seed") = py::none(), py::arg("algorithm") = "",
      py::arg("check_runs") = 200, py::arg("set") = std::vector<std::string>{},
      "Tunes parameters (['KEY=LO:HI[:log]', ...]) against the objective as `uavsim tune` does "
      "into `out`, resuming what it holds; returns tune.json. LoadError for bad input.");
}

}  // namespace uavsim::python
