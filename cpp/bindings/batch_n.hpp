// Bindings of the batch runner for N joints (batch.hpp): BatchJobs<N> and BatchResults<N>.
// Compiled once, for N = kRuntimeJoints, in joints_model.cpp or joints_control.cpp.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

template <int N>
struct BatchJobs {
  std::vector<BatchJob<N>> jobs;
};

template <int N>
struct BatchResults {
  std::vector<BatchResult<N>> results;
  bool keep_logs = false;
};

template <int N>
void bind_batch_n(py::module_& module) {
  using Jobs = BatchJobs<N>;
  using Results = BatchResults<N>;
  using Vector = VectorN<N>;
  py::class_<Results>(module, "BatchResults",
                      "Results of BatchJobs.run (compiled): one entry per job, in job order.")
      .def("__len__", [](const Results& self) { return self.results.size(); })
      .def_readonly("keep_logs", &Results::keep_logs)
      .def_property_readonly(
          "status",
          [](const Results& self) {
            py::array_t<std::uint8_t> out(static_cast<py::ssize_t>(self.results.size()));
            auto view = out.template mutable_unchecked<1>();
            for (std::size_t i = 0; i < self.results.size(); ++i) {
              view(static_cast<py::ssize_t>(i)) = static_cast<std::uint8_t>(self.results[i].status);
            }
            return out;
          },
          "(K,) uint8: 0 ok, 1 diverged, 2 failed (see errors).")
      .def_property_readonly(
          "metrics",
          [](const Results& self) {
            const auto rows = static_cast<py::ssize_t>(self.results.size());
            const auto columns = static_cast<py::ssize_t>(metric_names.size());
            py::array_t<double> out({rows, columns});
            double* data = out.mutable_data();
            for (std::size_t i = 0; i < self.results.size(); ++i) {
              double* row = data + i * metric_names.size();
              if (self.results[i].status == BatchStatus::failed) {
                for (std::size_t k = 0; k < metric_names.size(); ++k) row[k] = std::nan("");
              } else {
                const auto values = metric_values(self.results[i].metrics);
                std::copy(values.begin(), values.end(), row);
              }
            }
            return out;
          },
          "(K, 11) float64 in the order of METRIC_NAMES (stable as 0/1); NaN for failed jobs.")
      .def_property_readonly(
          "samples",
          [](const Results& self) {
            py::array_t<std::uint64_t> out(static_cast<py::ssize_t>(self.results.size()));
            auto view = out.template mutable_unchecked<1>();
            for (std::size_t i = 0; i < self.results.size(); ++i) {
              view(static_cast<py::ssize_t>(i)) = self.results[i].samples;
            }
            return out;
          },
          "(K,) uint64: controller samples logged.")
      .def_property_readonly(
          "plant_steps",
          [](const Results& self) {
            py::array_t<std::uint64_t> out(static_cast<py::ssize_t>(self.results.size()));
            auto view = out.template mutable_unchecked<1>();
            for (std::size_t i = 0; i < self.results.size(); ++i) {
              view(static_cast<py::ssize_t>(i)) = self.results[i].plant_steps;
            }
            return out;
          },
          "(K,) uint64: plant steps taken.")
      .def_property_readonly(
          "end_time",
          [](const Results& self) {
            py::array_t<double> out(static_cast<py::ssize_t>(self.results.size()));
            auto view = out.template mutable_unchecked<1>();
            for (std::size_t i = 0; i < self.results.size(); ++i) {
              view(static_cast<py::ssize_t>(i)) = self.results[i].end_time;
            }
            return out;
          },
          "(K,) float64: time of the last logged sample (s).")
      .def_property_readonly(
          "errors",
          [](const Results& self) {
            std::vector<std::string> out;
            out.reserve(self.results.size());
            for (const BatchResult<N>& result : self.results) out.push_back(result.error);
            return out;
          },
          "list of str: the exception message of each failed job ('' otherwise).")
      .def(
          "log",
          [](const Results& self, std::size_t index) -> const SimulationLog<N>& {
            if (!self.keep_logs) throw py::value_error("the batch ran with keep_logs=False");
            if (index >= self.results.size()) throw py::index_error("job index out of range");
            return self.results[index].log;
          },
          py::arg("index"), py::return_value_policy::reference_internal,
          "The log of job `index` (a view kept alive by these results).");

  py::class_<Jobs>(module, "BatchJobs",
                   "A list of closed-loop runs for the thread pool (compiled).")
      .def(py::init<>())
      .def("__len__", [](const Jobs& self) { return self.jobs.size(); })
      .def(
          "add",
          [](Jobs& self, const Controller<N>& controller, const Plant<N>& plant,
             const Trajectory& path, py::handle q0, py::handle dq0,
             const SimulationSettings& settings) {
            checked_decimation(path, settings, plant.dt());  // the errors now, not in the run
            const int n = controller.joint_count();
            self.jobs.push_back(BatchJob<N>{
                controller, plant, path, vector_argument<Vector>(q0, "q0", Finite::allowed, n),
                vector_argument<Vector>(dq0, "dq0", Finite::allowed, n), settings});
          },
          py::arg("controller"), py::arg("plant"), py::arg("path"), py::arg("q0"), py::arg("dq0"),
          py::arg("settings"),
          "Appends a job (copies of everything); raises ValueError for an invalid path or "
          "settings.")
      .def(
          "run",
          [](const Jobs& self, unsigned threads, bool keep_logs) {
            Results out;
            out.keep_logs = keep_logs;
            BatchOptions options;
            options.threads = threads;
            options.keep_logs = keep_logs;
            {
              py::gil_scoped_release release;
              simulate_batch(self.jobs, out.results, options);
            }
            return out;
          },
          py::arg("threads"), py::arg("keep_logs"),
          "Runs every job on `threads` threads (0 = all hardware threads) with the GIL released; "
          "the jobs are not modified, so running again gives the same results.");
}

}  // namespace nsforce::bindings
