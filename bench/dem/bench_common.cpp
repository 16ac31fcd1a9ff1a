#include "bench_common.hpp"

#include <fmt/core.h>
#include <sys/resource.h>

#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace hgmf::bench {

std::optional<BenchOptions> parse_bench_options(const int argc, char** argv,
                                                const std::string_view program) {
  BenchOptions options;
  bool ok = true;
  for (int k = 1; k < argc && ok; ++k) {
    const std::string argument = argv[k];
    const bool has_value = k + 1 < argc;
    if (argument == "--threads" && has_value) {
      options.threads = std::atoi(argv[++k]);
      ok = options.threads >= 1;
    } else if (argument == "--steps" && has_value) {
      const long steps = std::atol(argv[++k]);
      ok = steps >= 1;
      options.steps = static_cast<std::size_t>(steps);
    } else if (argument == "--lammps-data" && has_value) {
      options.lammps_data = argv[++k];
    } else if (argument == "--final-state" && has_value) {
      options.final_state = argv[++k];
    } else {
      ok = false;
    }
  }
  if (!ok) {
    fmt::print(stderr,
               "usage: {} [--threads N] [--steps K] [--lammps-data FILE] [--final-state FILE]\n",
               program);
    return std::nullopt;
  }
  return options;
}

void print_openmp_wait_policy() {
  const char* const wait_policy = std::getenv("OMP_WAIT_POLICY");
  const char* const spin_count = std::getenv("GOMP_SPINCOUNT");
  fmt::print("OpenMP wait policy: OMP_WAIT_POLICY={} GOMP_SPINCOUNT={}\n",
             wait_policy ? wait_policy : "(unset)", spin_count ? spin_count : "(unset)");
}

double peak_rss_kB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss);
}

namespace {

double process_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

double time_steps(const SteppedSystem& system, const int n_threads, const std::size_t n_steps) {
  system.set_n_threads(n_threads);
  system.step(1);  // untimed: thread start-up
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  system.step(n_steps);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  const double cpu = process_cpu_seconds() - cpu_start;
  const double particle_steps =
      static_cast<double>(system.n_particles) * static_cast<double>(n_steps);
  // CPU time shows how much of the wall time the machine's load took away.
  fmt::print("threads {}: wall {:.3f} s, cpu {:.3f} s ({:.4g} particle-steps per cpu-second)\n",
             n_threads, elapsed.count(), cpu, particle_steps / cpu);
  return particle_steps / elapsed.count();
}

}  // namespace

double time_thread_counts(const SteppedSystem& system, const BenchOptions& options) {
  std::vector<int> thread_counts;
  if (options.threads > 0) {
    thread_counts.push_back(options.threads);
  } else {
    thread_counts = {1, 2};
  }
  double last = 0.0;
  double one_thread = 0.0;
  for (const int count : thread_counts) {
    last = time_steps(system, count, options.steps);
    if (count == 1) one_thread = last;
    fmt::print("threads {}: {:.4g} particle-steps/s{}\n", count, last,
               count > 1 && one_thread > 0.0
                   ? fmt::format(" ({:.2f} x one thread)", last / one_thread)
                   : "");
  }
  return last;
}

void print_peak_memory(const double rss_at_start_kB, const std::size_t n_particles) {
  const double peak = peak_rss_kB();
  const auto n = static_cast<double>(n_particles);
  fmt::print(
      "peak memory {:.0f} kB = {:.0f} bytes per particle ({:.0f} bytes above the "
      "start-up footprint)\n",
      peak, 1024.0 * peak / n, 1024.0 * (peak - rss_at_start_kB) / n);
}

bool read_cached_rows(const std::string& path, const std::string& tag,
                      std::vector<double>& values) {
  std::FILE* file = std::fopen(path.c_str(), "r");
  if (file == nullptr) return false;
  char line[256] = {};
  bool ok = std::fgets(line, sizeof line, file) != nullptr && std::string(line) == tag + "\n";
  for (std::size_t k = 0; ok && k < values.size(); ++k) {
    ok = std::fscanf(file, "%lf", &values[k]) == 1;
  }
  std::fclose(file);
  return ok;
}

void write_cached_rows(const std::string& path, const std::string& tag, const std::size_t n_columns,
                       const std::vector<double>& values) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) return;
  fmt::print(file, "{}\n", tag);
  for (std::size_t k = 0; k < values.size(); ++k) {
    fmt::print(file, "{:.17g}{}", values[k], (k + 1) % n_columns == 0 ? "\n" : " ");
  }
  std::fclose(file);
}

std::string beside_executable(const char* const argv0, const std::string_view name) {
  const std::string executable = argv0;
  return executable.substr(0, executable.find_last_of('/') + 1) + std::string(name);
}

}  // namespace hgmf::bench
