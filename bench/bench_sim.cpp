// SPDX-License-Identifier: MIT
// Whole 60 s runs of data/scenarios/nominal.toml through sim::run (as aug_sim flies them, online
// metrics included), per mode (sampled, continuous), integrator (rk4, cvode) and cascade
// controller (stw, vgstw), without I/O: the recorder stores into a pre-reserved vector or only
// counts. Plus what aug_sim does around a run: parsing the scenario file, the CSV text of a trace.
#include <benchmark/benchmark.h>
#include <sstream>

#include <string>
#include <vector>

#include "aug/scenario/run.hpp"
#include "csv_writer.hpp"
#include "scenario_file.hpp"

namespace {

using aug::sim::Integrator;
using aug::sim::Mode;
using aug::sim::TraceRow;

const std::string kNominal = std::string(AUG_SOURCE_SCENARIO_DIR) + "/nominal.toml";

const aug::sim::Scenario& nominal() {
  static const aug::sim::Scenario sc = aug::apps::read_scenario_file(kNominal);
  return sc;
}

enum class Recorder { store, count };

struct Setup {
  aug::sim::Scenario sc;

  Setup(Mode mode, Integrator integrator) : sc(nominal()) {
    sc.loop.mode = mode;
    sc.integrator = integrator;
  }
};

template <class Record>
aug::sim::RunResult run(const Setup& s, std::size_t controller, Record&& record) {
  return aug::value_or_throw(aug::sim::run(s.sc, s.sc.cascades[controller].name, record)).result;
}

void scenario(benchmark::State& st, Mode mode, Integrator integrator, std::size_t controller,
              Recorder recorder) {
  const Setup s(mode, integrator);
  std::vector<TraceRow> rows;
  rows.reserve(std::size_t(s.sc.loop.duration / s.sc.loop.sample_time) + 2);
  long samples = 0, count = 0;
  bool ok = true;
  for (auto _ : st) {
    rows.clear();
    count = 0;
    aug::sim::RunResult r;
    if (recorder == Recorder::store)
      r = run(s, controller, [&](const TraceRow& row) { rows.push_back(row); });
    else
      r = run(s, controller, [&](const TraceRow&) { ++count; });
    benchmark::DoNotOptimize(rows.data());
    benchmark::DoNotOptimize(count);
    samples += r.samples;
    ok = ok && r.status == aug::sim::RunStatus::ok;
  }
  if (!ok) st.SkipWithError("run did not complete with status ok");
  st.counters["samples"] = double(samples) / double(st.iterations());
  st.counters["per_sample"] = benchmark::Counter(
      double(samples), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

std::vector<TraceRow> nominal_trace() {
  const Setup s(Mode::sampled, Integrator::rk4);
  std::vector<TraceRow> rows;
  run(s, 0, [&](const TraceRow& row) { rows.push_back(row); });
  return rows;
}

void read_scenario(benchmark::State& st) {
  for (auto _ : st) {
    auto sc = aug::apps::read_scenario_file(kNominal);
    benchmark::DoNotOptimize(sc.cascades.data());
  }
}

void metrics(benchmark::State& st) {
  const auto rows = nominal_trace();
  for (auto _ : st) {
    auto m = aug::sim::compute_metrics(rows);
    benchmark::DoNotOptimize(m);
  }
  st.SetItemsProcessed(st.iterations() * long(rows.size()));
}

void trace_csv(benchmark::State& st) {
  const auto rows = nominal_trace();
  std::size_t bytes = 0;
  for (auto _ : st) {
    std::ostringstream out;
    aug::apps::CsvTraceWriter<TraceRow> writer(out, 1);
    for (const auto& r : rows)
      writer.add(r);
    writer.finish();
    bytes = std::size_t(out.tellp());
    benchmark::DoNotOptimize(bytes);
  }
  st.SetItemsProcessed(st.iterations() * long(rows.size()));
  st.SetBytesProcessed(st.iterations() * long(bytes));
}

}  // namespace

int main(int argc, char** argv) {
  struct Combo {
    const char* name;
    Mode mode;
    Integrator integrator;
  };
  // continuous mode integrates sign() inside the ODE: aug_sim refuses it with CVODE
  const Combo combos[] = {{"sampled/rk4", Mode::sampled, Integrator::rk4},
                          {"sampled/cvode", Mode::sampled, Integrator::cvode},
                          {"continuous/rk4", Mode::continuous, Integrator::rk4}};
  const auto& sc = nominal();
  for (const Combo& c : combos) {
    for (std::size_t k = 0; k < sc.cascades.size(); ++k) {
      const std::string name =
          std::string("scenario/nominal/") + c.name + "/" + sc.cascades[k].name;
      benchmark::RegisterBenchmark(name.c_str(), scenario, c.mode, c.integrator, k, Recorder::store)
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::RegisterBenchmark("scenario/nominal/sampled/rk4/stw/count_only", scenario,
                               Mode::sampled, Integrator::rk4, std::size_t(0), Recorder::count)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("aug_sim_parts/read_scenario_file", read_scenario)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("aug_sim_parts/compute_metrics", metrics)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("aug_sim_parts/trace_csv", trace_csv)->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
