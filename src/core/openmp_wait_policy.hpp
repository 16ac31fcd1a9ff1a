#pragma once
// How the OpenMP threads of this process wait for each other.  A DEM step synchronises its
// threads a few times (the start and end of its parallel region, one barrier inside), and
// the coupled run does so at every DEM and FE step.  GNU libgomp's default makes a waiting
// thread spin for about 3 ms (GOMP_SPINCOUNT 300,000) before it sleeps: on a machine where
// anything else runs (a build, a second job of a sweep, a browser), the spinning thread
// holds the core that the thread it waits for needs.  Measured on the 2-core development
// machine with a compiler running beside it (docs/dem.md, "Threads on a busy machine"): the
// DEM bench's two threads took 5 to 16 times as long as one; with passive waiting (a
// waiting thread sleeps at once) 0.6 to 1 times, and the same on an idle machine within the
// scatter.  The runtime reads its wait policy once, when the library is loaded, before
// main(), so the process sets it in its environment and starts again (exec: the same
// process id, arguments and environment otherwise).
namespace hgmf {

/// The environment variable and value this process runs under unless the user set one.
inline constexpr const char* openmp_wait_policy_variable = "OMP_WAIT_POLICY";
inline constexpr const char* openmp_wait_policy_default = "passive";

/// If neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT is set, sets OMP_WAIT_POLICY=passive and
/// executes this program again (/proc/self/exe) with the same arguments; returns only when
/// one was set already, or when the exec failed (the run then goes on with the runtime's
/// default policy).  Call it first in main(), before any OpenMP call or thread.
void restart_with_passive_openmp_wait(char** argv) noexcept;

}  // namespace hgmf
