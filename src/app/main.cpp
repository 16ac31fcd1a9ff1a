// hgmf: hot granule-medium pressure forming simulator, one executable with subcommands.
// Exit status: 0 success, 2 bad input, 1 a run that failed, 128 + the signal for a run
// stopped by SIGINT or SIGTERM.
#include "app/command_line.hpp"
#include "core/openmp_wait_policy.hpp"

int main(int argc, char** argv) {
  hgmf::restart_with_passive_openmp_wait(argv);  // first: before any OpenMP thread exists
  return hgmf::app::run_command_line(argc, argv);
}
