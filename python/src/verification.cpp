// Passivity campaigns from Python: tandem-verify's runs (verification/tandem/verification/campaign.hpp), one
// JSON record each, as its --out writes them.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "tandem/codegen/lasa.hpp"
#include "tandem/verification/campaign.hpp"
#include "tandem/verification/cvode_run.hpp"
#include "tandem/verification/simbody_run.hpp"

namespace tandem::python {

void bindVerification(py::module_& m) {
  using namespace pybind11::literals;
  m.def(
      "_campaign",
      [](const verification::CampaignSpec& spec, long first, long count,
         const std::function<void(long, long, long)>& progress) {
        verification::checkSpec(spec);
        if (spec.fp_traps)
          throw std::invalid_argument("fp_traps: not from Python (use tandem-verify --fp-traps)");
        const long last = count < 0 ? spec.runs : std::min(spec.runs, first + count);
        if (first < 0 || first >= spec.runs) {
          throw std::invalid_argument("first: found " + std::to_string(first) +
                                      ", allowed: 0 <= first < runs");
        }
        std::vector<std::string> records;
        verification::Tally tally;
        {
          py::gil_scoped_release release;
          const verification::RunOptions options = verification::runOptions(spec);
          verification::DemonstrationLibrary library(
              sourceDir() + "/model/tasks", codegen::lasaFolder(sourceDir() + "/../shared/data/lasa"));
          const verification::Sweep sweep = verification::sweepOf(spec.sweep);
          for (long i = first; i < last; ++i) {
            const verification::RunConfig config = verification::drawRun(
                verification::runSeed(spec.seed, static_cast<std::uint64_t>(i)), library.lasaShapes(), sweep);
            const verification::RunResult r = spec.plant == "cvode"
                                                  ? verification::runOnCvode(config, options, library)
                                                  : verification::runOnSimbody(config, options, library);
            records.push_back(verification::runRecord(spec, i, config, options, r).dump());
            tally.add(r, "all");
            if (progress) {
              py::gil_scoped_acquire gil;
              progress(i - first + 1, last - first, tally.violating);
            }
          }
        }
        py::dict summary;  // tandem-verify's sums (verification::Tally), every check counted
        verification::Tally::visit(tally,
                                   [&summary](const char* name, auto value) { summary[name] = value; });
        return py::make_tuple(records, summary);
      },
      "spec"_a, "first"_a = 0, "count"_a = -1, "progress"_a = nullptr,
      "tandem-verify's runs first .. first + count of the campaign (tandem.verification.campaign wraps it): "
      "their records as JSON and the campaign's sums.");
  py::class_<verification::CampaignSpec>(m, "CampaignSpec", "What a passivity campaign is (campaign.hpp).")
      .def(py::init<>())
      .def_readwrite("plant", &verification::CampaignSpec::plant)
      .def_readwrite("integrator", &verification::CampaignSpec::integrator)
      .def_readwrite("tank", &verification::CampaignSpec::tank)
      .def_readwrite("booking", &verification::CampaignSpec::booking)
      .def_readwrite("port", &verification::CampaignSpec::port)
      .def_readwrite("check_port", &verification::CampaignSpec::check_port)
      .def_readwrite("sweep", &verification::CampaignSpec::sweep)
      .def_readwrite("seed", &verification::CampaignSpec::seed)
      .def_readwrite("runs", &verification::CampaignSpec::runs)
      .def_readwrite("relative", &verification::CampaignSpec::relative)
      .def_readwrite("leaf_budget", &verification::CampaignSpec::leaf_budget)
      .def_readwrite("no_limits", &verification::CampaignSpec::no_limits)
      .def_readwrite("fp_traps", &verification::CampaignSpec::fp_traps);
}

}  // namespace tandem::python
