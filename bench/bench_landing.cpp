// Flights to landing. One 6DOF flight of the built-in example from the rail to the ground
// under a drogue and a main, in a wind profile (tests/data/atmosphere/shear_profile.csv, read
// once); target (issue 17: real rockets): a median under 2 ms. And the Monte Carlo throughput
// of the "everything" group flown to landing with moderate Dryden turbulence drawn per sample,
// on 1 and 2 threads, at the study's default tolerance 1e-7 and at 1e-5 (the field is
// piecewise linear in height; its kinks hold the adaptive steps short).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numeric>
#include <string>

#include "lib/io/config.hpp"
#include "sim/flight6d.hpp"
#include "sim/monte_carlo.hpp"

#ifndef CALIBER_SOURCE_DIR
#define CALIBER_SOURCE_DIR "."
#endif

namespace {

using namespace caliber;

std::vector<Override> to_landing() {
  return {
      {"rail.azimuth", "0"},
      {"wind.file", std::string(CALIBER_SOURCE_DIR) + "/tests/data/atmosphere/shear_profile.csv"},
      {"wind.model", "profile"},
      {"simulation.to_landing", "true"},
      {"recovery.parachutes",
       "[{name: drogue, cd_area: 0.6 m^2}, {name: main, cd_area: 8 m^2, deploy: altitude, "
       "altitude: 300 m}]"}};
}

void BM_flight6d_to_landing_profile(benchmark::State& state) {
  const Config c = load_example_config(to_landing());
  const RigidBodyVehicle v = RigidBodyVehicle::from_config(c);
  Flight6DOptions o = Flight6DOptions::from_config(c.simulation);
  o.integrator.method = Integrator::dopri;
  o.integrator.tolerance = 1e-7;
  Flight6DResult r;
  for (auto _ : state) {
    r = fly_6dof(v, o).result;
    benchmark::DoNotOptimize(r);
  }
  state.counters["landing_time_s"] = r.descent ? r.descent->landing_time : 0.0;
  state.counters["ascent_steps"] = r.flight.steps;
  state.counters["descent_steps"] = r.descent ? r.descent->steps : 0;
}

void BM_mc_turbulence_to_landing(benchmark::State& state) {
  std::vector<Override> o = to_landing();
  o.push_back({"wind.turbulence", "{intensity: moderate, top: 4000 m}"});
  MonteCarloConfig mc =
      load_study_file(std::string(CALIBER_SOURCE_DIR) + "/studies/mc_everything.yaml");
  mc.tolerance = std::pow(10.0, -static_cast<double>(state.range(1)));
  const MonteCarloRunner runner(load_example_config(o), mc);
  std::vector<std::size_t> idx(200);
  std::iota(idx.begin(), idx.end(), 0);
  for (auto _ : state) {
    auto r = runner.run(idx, static_cast<int>(state.range(0)), nullptr);
    benchmark::DoNotOptimize(r);
  }
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(idx.size()) * state.iterations(), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_flight6d_to_landing_profile)->Unit(benchmark::kMillisecond)->Repetitions(5);
BENCHMARK(BM_mc_turbulence_to_landing)
    ->Args({1, 7})
    ->Args({1, 5})
    ->Args({2, 5})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
