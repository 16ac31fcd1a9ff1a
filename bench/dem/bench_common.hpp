#pragma once
// What the DEM reference benches (dem_bench for disks, dem_bench3d for spheres) share: their
// command line, the OpenMP wait report, the timing of K steps on 1 or 2 threads (wall clock
// and CPU time of the process), the peak-memory report and the cache of the relaxed bed.
// bench/lammps/run.sh and run3d.sh read the lines these functions print; keep their form.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hgmf::bench {

struct BenchOptions {
  int threads = 0;  ///< 0: time 1 and then 2 threads
  std::size_t steps = 2000;
  std::string lammps_data;  ///< write the initial state as a LAMMPS data file here
  std::string final_state;  ///< write every particle's final state here (exact floats)
};

/// Reads --threads N, --steps K, --lammps-data FILE and --final-state FILE.  On anything
/// else, or a count below 1, prints the usage line to stderr and returns nothing.
[[nodiscard]] std::optional<BenchOptions> parse_bench_options(int argc, char** argv,
                                                              std::string_view program);

/// Prints "OpenMP wait policy: OMP_WAIT_POLICY=... GOMP_SPINCOUNT=...".
void print_openmp_wait_policy();

/// The process's peak resident set so far [kB].
[[nodiscard]] double peak_rss_kB();

/// A simulation as the timing sees it: set the thread count, advance K steps.
struct SteppedSystem {
  std::function<void(int)> set_n_threads;
  std::function<void(std::size_t)> step;
  std::size_t n_particles = 0;
};

/// Times `steps` steps on each thread count (1 and 2 when options.threads is 0, else
/// options.threads), after one untimed step each (thread start-up).  Prints, per count,
///   threads N: wall W s, cpu C s (X particle-steps per cpu-second)
///   threads N: Y particle-steps/s [(Z x one thread)]
/// and returns the last count's particle-steps per second (wall clock).
double time_thread_counts(const SteppedSystem& system, const BenchOptions& options);

/// Prints "peak memory K kB = B bytes per particle (A bytes above the start-up footprint)".
void print_peak_memory(double rss_at_start_kB, std::size_t n_particles);

/// The relaxed beds take a while to make; each bench keeps its bed in a text file beside the
/// executable: a tag line naming what the bed was made from, then one row of
/// `n_columns` numbers (exact to the last bit, %.17g) per particle.  The beds are
/// deterministic, so a cache only saves time.  `values` holds the rows one after the other.
/// Reads `values.size()` numbers; false when the file is missing, its tag differs or it is
/// short (values then partly overwritten: the caller rebuilds them).
[[nodiscard]] bool read_cached_rows(const std::string& path, const std::string& tag,
                                    std::vector<double>& values);
/// Writes the cache (silently nothing when the file cannot be written: it is only a cache).
void write_cached_rows(const std::string& path, const std::string& tag, std::size_t n_columns,
                       const std::vector<double>& values);

/// `name` in the directory of the executable argv[0].
[[nodiscard]] std::string beside_executable(const char* argv0, std::string_view name);

}  // namespace hgmf::bench
