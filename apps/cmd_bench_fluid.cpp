// capsflow bench fluid — run time of the fluid solvers on N^3 boxes (unit cube, Couette walls,
// manufactured forcing so each run also reports its error): median time per solve (Stokes) or per
// step (paper's scheme), setup time, solver-owned memory (plans' buffers, factorisations, work
// fields), and the ratio to the FFTs alone (the floor: the 7 batched 2D FFTs of one Stokes solve).
//   stokes        exact uniform-viscosity Stokes solve (FFT + per-mode banded solve)
//   stokes-varmu  variable viscosity (lambda = 5) by preconditioned GMRES; also time / uniform solve
//   paper         one step of the paper's projection/ADI scheme (Re = 0.01, AB2 on, lambda given);
//                 for N <= --steady-max also the time to its steady state (error vs time)
//   poisson       the projection's Poisson solve, DCT in z vs tridiagonal per mode
//
//   capsflow bench fluid --n 32,64 --scheme stokes --threads 1,2
//   capsflow bench fluid --n 32,64,96,128 --json --out verification/results/fluid
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/command.hpp"
#include "apps/option_checks.hpp"
#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "common/timer.hpp"
#include "fluid/manufactured.hpp"
#include "fluid/poisson.hpp"
#include "fluid/projection.hpp"
#include "fluid/stokes_varmu.hpp"
#include "fluid/threads.hpp"

namespace capsflow::app {
namespace {

struct Args {
  std::vector<int> n = {32, 64, 96, 128};
  std::vector<std::string> schemes = {"stokes", "stokes-varmu", "paper", "poisson"};
  std::vector<int> threads = {1, 2};
  int repeats = 5;
  double lambda = 5.0;
  int steady_max = 32;
  bool json = false;
  std::string out;
};

struct Row {
  std::string scheme;
  int n = 0, threads = 1, iterations = 0;
  double setup_s = 0, time_ms = 0, floor_ms = 0, ratio_floor = 0, ratio_uniform = 0, error = 0, memory_mb = 0;
  double steady_s = 0;  // paper: time to steady state (0: not measured)
};

std::vector<Row> bench_one(const Args& a, const std::string& scheme, int n, int threads) {
  fluid::set_threads(threads);
  const fluid::Grid g(n, n, n, 1.0, 1.0, 1.0);
  const fluid::Walls walls = fluid::Walls::shear(1.0, g);
  const double lambda = scheme == "stokes" ? 1.0 : a.lambda;
  fluid::Manufactured m{g, 1.0, lambda, 1.0, 0.0, 0.0, 1.0};
  fluid::MacField f, u;
  fluid::Field p, mu;
  m.sample_force(f);
  m.sample_mu(mu);
  std::vector<Row> rows;
  Row r{scheme, n, threads};
  Timer ts;
  if (scheme == "stokes") {
    fluid::StokesFFT s(g, 0.0, 1.0);
    r.setup_s = ts.seconds();
    r.time_ms = 1e3 * median_seconds(a.repeats, [&] { s.solve(f, u, p, walls); });
    r.floor_ms = 1e3 * s.fft_floor_seconds(a.repeats);
    r.error = m.velocity_error(u);
    r.ratio_uniform = 1;
    r.memory_mb = s.memory_bytes() / 1048576.0;
  } else if (scheme == "stokes-varmu") {
    fluid::StokesVarMu s(g, 0.0, 1.0);
    s.set_viscosity(mu);
    r.setup_s = ts.seconds();
    const int reps = std::max(1, a.repeats / 2);
    r.time_ms = 1e3 * median_seconds(reps, [&] { s.solve(f, u, p, walls); });
    r.iterations = s.last().iterations;
    const double tu = median_seconds(a.repeats, [&] { s.preconditioner().solve(f, u, p, walls); });
    s.solve(f, u, p, walls);
    r.floor_ms = 1e3 * s.preconditioner().fft_floor_seconds(a.repeats);
    r.ratio_uniform = r.time_ms / (1e3 * tu);
    r.error = m.velocity_error(u);
    r.memory_mb = s.memory_bytes() / 1048576.0;
  } else if (scheme == "paper") {
    fluid::ProjectionADI s(g, fluid::FlowParams{0.01, 1.0, 1.0, true});
    if (lambda != 1) s.set_viscosity(&mu);
    r.setup_s = ts.seconds();
    const double dt = 1e-3;
    r.time_ms = 1e3 * median_seconds(a.repeats, [&] { s.step(f, dt); });
    r.memory_mb = s.memory_bytes() / 1048576.0;
    fluid::StokesFFT ref(g, 0.0, 1.0, false);
    r.floor_ms = 1e3 * ref.fft_floor_seconds(a.repeats);
    if (n <= a.steady_max) {  // pseudo-time to the steady state (Re = 1 so the step is not tiny)
      fluid::ProjectionADI q(g, fluid::FlowParams{1.0, 1.0, 1.0, false});
      if (lambda != 1) q.set_viscosity(&mu);
      const double dts = 2.0 * g.hx * g.hx / std::max(1.0, lambda);
      Timer tt;
      int it = 0;
      for (; it < 20000; ++it) {
        q.step(f, dts);
        if (q.last_increment() < 1e-8 * f.max_abs()) break;
      }
      r.steady_s = tt.seconds();
      r.iterations = it + 1;
      r.error = m.velocity_error(q.velocity());
    }
  } else if (scheme == "poisson") {
    fluid::Field rhs, phi;
    fluid::divergence(g, f, rhs);
    fluid::StokesFFT ref(g, 0.0, 1.0, false);
    const double fl = 1e3 * ref.fft_floor_seconds(a.repeats) * 2.0 / 7.0;  // two of the seven transforms
    for (auto meth : {fluid::PoissonFFT::Method::DCT, fluid::PoissonFFT::Method::Tridiagonal}) {
      Row q{meth == fluid::PoissonFFT::Method::DCT ? "poisson-dct" : "poisson-tridiag", n, threads};
      Timer t2;
      fluid::PoissonFFT ps(g, meth);
      q.setup_s = t2.seconds();
      q.time_ms = 1e3 * median_seconds(a.repeats, [&] { ps.solve(rhs, phi); });
      q.floor_ms = fl;
      q.ratio_floor = q.time_ms / fl;
      q.memory_mb = ps.memory_bytes() / 1048576.0;
      rows.push_back(q);
    }
    return rows;
  } else {
    throw Error("bench fluid: unknown scheme '" + scheme + "' (stokes, stokes-varmu, paper, poisson)");
  }
  r.ratio_floor = r.time_ms / r.floor_ms;
  rows.push_back(r);
  return rows;
}

void run(const Args& a) {
  std::vector<Row> all;
  if (!a.json)
    std::cout << "scheme          N  thr  setup[s]  time[ms]  floor[ms]  /floor  /uniform  iters  error      mem[MB]  steady[s]\n";
  for (const auto& s : a.schemes)
    for (int n : a.n)
      for (int t : a.threads)
        for (const Row& r : bench_one(a, s, n, t)) {
          all.push_back(r);
          if (a.json) continue;
          std::cout << std::left << std::setw(15) << r.scheme << std::right << std::setw(4) << r.n << std::setw(5) << r.threads
                    << std::fixed << std::setprecision(3) << std::setw(10) << r.setup_s << std::setprecision(2)
                    << std::setw(10) << r.time_ms << std::setw(11) << r.floor_ms << std::setw(8) << r.ratio_floor
                    << std::setw(10) << r.ratio_uniform << std::setw(7) << r.iterations << std::scientific
                    << std::setprecision(2) << std::setw(11) << r.error << std::fixed << std::setprecision(1)
                    << std::setw(9) << r.memory_mb << std::setprecision(2) << std::setw(11) << r.steady_s
                    << std::defaultfloat << std::endl;
        }
  nlohmann::json j = nlohmann::json::array();
  std::ostringstream csv;
  csv << "scheme,n,threads,setup_s,time_ms,fft_floor_ms,ratio_floor,ratio_uniform,iterations,error,memory_mb,steady_s\n";
  for (const Row& r : all) {
    j.push_back({{"scheme", r.scheme}, {"n", r.n}, {"threads", r.threads}, {"setup_s", r.setup_s}, {"time_ms", r.time_ms},
                 {"fft_floor_ms", r.floor_ms}, {"ratio_floor", r.ratio_floor}, {"ratio_uniform", r.ratio_uniform},
                 {"iterations", r.iterations}, {"error", r.error}, {"memory_mb", r.memory_mb}, {"steady_s", r.steady_s}});
    csv << r.scheme << ',' << r.n << ',' << r.threads << ',' << r.setup_s << ',' << r.time_ms << ',' << r.floor_ms << ','
        << r.ratio_floor << ',' << r.ratio_uniform << ',' << r.iterations << ',' << r.error << ',' << r.memory_mb << ','
        << r.steady_s << '\n';
  }
  if (a.json) std::cout << j.dump(2) << "\n";
  if (!a.out.empty()) {
    write_atomic(a.out + "/bench_fluid.csv", csv.str());
    write_atomic(a.out + "/bench_fluid.json", j.dump(2) + "\n");
    if (!a.json) std::cout << "wrote " << a.out << "/bench_fluid.{csv,json}\n";
  }
}

RegisterCommand reg("bench fluid", "fluid solver run times vs N (Stokes FFT, variable-mu Krylov, paper's scheme)",
                    [](CLI::App& sub) {
                      static Args a;
                      sub.add_option("--n", a.n, "grid sizes N (N^3 cells)")->check(CLI::Range(8, 512))->delimiter(',');
                      sub.add_option("--scheme", a.schemes, "stokes, stokes-varmu, paper, poisson")->delimiter(',');
                      sub.add_option("--threads", a.threads, "thread counts")->check(CLI::Range(1, 256))->delimiter(',');
                      sub.add_option("--repeats", a.repeats, "timed repeats (median)")->check(CLI::Range(1, 100000));
                      sub.add_option("--lambda", a.lambda, "viscosity ratio for stokes-varmu and paper")->check(option_checks::range(0, 1e4, true));
                      sub.add_option("--steady-max", a.steady_max, "largest N for the paper scheme's time to steady state")->check(CLI::NonNegativeNumber);
                      sub.add_flag("--json", a.json, "print JSON");
                      sub.add_option("--out", a.out, "directory for bench_fluid.csv and bench_fluid.json");
                      sub.callback([] { run(a); });
                    });

}  // namespace
}  // namespace capsflow::app
