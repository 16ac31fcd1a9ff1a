// `hgmf sweep [CASE] --vary KEY=V1,V2,... [--vary ...]`: the cross product of the varied
// keys, each case an `hgmf run` in its own sub-folder, as many side by side as the cores
// allow; a failing case is recorded and the others go on.  sweep.csv has one row per case:
// the varied values, the status, then the summary.json scalars.  Before the cases start,
// each distinct bed of the sweep that the bed cache lacks is generated once and stored
// (generate_shared_beds), so that the cases all reuse it (docs/bed_cache.md; not with
// --no-bed-cache, which each case then gets).  SIGINT or SIGTERM stops
// the sweep: no new case starts, the running cases get the signal once (they run in
// process groups of their own, so a Ctrl-C reaches them only through the sweep) and stop
// at their checkpoints; sweep.csv marks them interrupted and the sweep exits with 128 + the
// signal.  `--resume` skips the finished cases, resumes those with a checkpoint and starts
// the others afresh in their (the sweep's own) folders.  Under `mpirun -n N` the cases are
// spread over the ranks (sweep_ranks.hpp); rank 0 writes sweep.csv, the same file.
#include <omp.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "app/command.hpp"
#include "app/hgmf_executable.hpp"
#include "app/interrupts.hpp"
#include "app/progress_display.hpp"
#include "app/python_tools.hpp"
#include "app/sweep_plan.hpp"
#include "app/sweep_ranks.hpp"
#include "core/errors.hpp"
#include "coupling/process_model.hpp"
#include "io/bed_cache.hpp"
#include "io/csv.hpp"

extern char** environ;

namespace hgmf::app {
namespace {

struct SweepOptions {
  CommonOptions common;
  std::vector<std::string> vary;
  int jobs = 0;  ///< cases side by side; 0: cores / threads per case
};

struct CaseOutcome {
  std::string status = "pending";  ///< ok, failed, invalid, interrupted, pending
  int exit_status = -1;
  std::map<std::string, io::CsvCell> summary;
};

/// A case's status as one number, for gathering over MPI ranks: the rank that ran a case
/// gives its code, the others 0 ("pending"), so the maximum over the ranks is the status
/// of the rank that ran it (an invalid case is invalid on every rank).
constexpr const char* status_names[] = {"pending",     "invalid", "running",
                                        "interrupted", "failed",  "ok"};

int status_code(const std::string& status) {
  for (int code = 0; code < static_cast<int>(std::size(status_names)); ++code)
    if (status == status_names[code]) return code;
  return 0;
}

/// The scalars of summary.json, nested objects flattened with '_' ("fracture_zone").
void flatten(const nlohmann::json& node, const std::string& prefix,
             std::map<std::string, io::CsvCell>& out) {
  for (auto item = node.begin(); item != node.end(); ++item) {
    const std::string name = prefix.empty() ? item.key() : prefix + "_" + item.key();
    const auto& value = item.value();
    if (value.is_object())
      flatten(value, name, out);
    else if (value.is_boolean())
      out[name] = std::string(value.get<bool>() ? "true" : "false");
    else if (value.is_number_integer())
      out[name] = value.get<std::int64_t>();
    else if (value.is_number())
      out[name] = value.get<double>();
    else if (value.is_string())
      out[name] = value.get<std::string>();
  }
}

std::map<std::string, io::CsvCell> read_summary(const std::filesystem::path& file) {
  std::ifstream stream(file);
  std::map<std::string, io::CsvCell> out;
  if (!stream) return out;
  try {
    flatten(nlohmann::json::parse(stream), "", out);
  } catch (const nlohmann::json::exception&) {
    out.clear();
  }
  return out;
}

/// Column order of sweep.csv after the varied keys: docs/outputs.md's summary scalars first.
std::vector<std::string> summary_columns(const std::vector<CaseOutcome>& outcomes) {
  std::vector<std::string> columns{"forming_height_mm",
                                   "stroke_mm",
                                   "punch_force_max_kN",
                                   "min_thickness_mm",
                                   "min_thickness_initial_radius_mm",
                                   "thickness_difference_mm",
                                   "flange_diameter_ratio",
                                   "max_flc_ratio",
                                   "fracture_predicted",
                                   "fracture_forming_height_mm",
                                   "fracture_initial_radius_mm",
                                   "fracture_zone",
                                   "limit_forming_height_mm",
                                   "limited_by",
                                   "coupling",
                                   "wall_time_s",
                                   "particles",
                                   "elements"};
  std::set<std::string> extra;
  for (const auto& outcome : outcomes)
    for (const auto& [name, value] : outcome.summary)
      if (std::find(columns.begin(), columns.end(), name) == columns.end()) extra.insert(name);
  columns.insert(columns.end(), extra.begin(), extra.end());
  return columns;
}

void write_sweep_csv(const std::filesystem::path& file, const std::vector<VariedKey>& varied,
                     const std::vector<SweepCase>& cases,
                     const std::vector<CaseOutcome>& outcomes) {
  std::vector<std::string> header{"case"};
  for (const auto& key : varied) header.push_back(key.key);
  header.push_back("status");
  const auto scalars = summary_columns(outcomes);
  header.insert(header.end(), scalars.begin(), scalars.end());
  io::CsvTable table(header);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::vector<io::CsvCell> row{cases[i].folder_name};
    for (const auto& value : cases[i].values) row.emplace_back(value);
    row.emplace_back(outcomes[i].status);
    for (const auto& name : scalars) {
      const auto found = outcomes[i].summary.find(name);
      row.push_back(found == outcomes[i].summary.end() ? io::CsvCell{std::string{}}
                                                       : found->second);
    }
    table.add_row(std::move(row));
  }
  table.write(file);
}

/// How a case's `hgmf run` treats its folder.
enum class CaseStart { fresh, replace, resume };

/// Starts `hgmf run` for one case, in a process group of its own, its output going to
/// console.log in its folder; returns the pid.
pid_t start_case(const SweepOptions& options, const SweepCase& sweep_case,
                 const std::filesystem::path& folder, const int threads_per_case,
                 const CaseStart how) {
  std::vector<std::string> arguments{"hgmf", "run"};
  if (!options.common.case_file.empty()) arguments.push_back(options.common.case_file);
  for (const auto& assignment : options.common.overrides) {
    arguments.push_back("--set");
    arguments.push_back(assignment);
  }
  for (const auto& assignment : sweep_case.assignments) {
    arguments.push_back("--set");
    arguments.push_back(assignment);
  }
  arguments.insert(arguments.end(),
                   {"--out", folder.string(), "--quiet", "--threads",
                    std::to_string(threads_per_case), "--console-log", "console.log"});
  if (options.common.to_fracture) arguments.push_back("--to-fracture");
  if (options.common.no_bed_cache) arguments.push_back("--no-bed-cache");
  if (how == CaseStart::resume) arguments.push_back("--resume");
  if (how == CaseStart::replace) arguments.push_back("--force");
  std::vector<char*> argv;
  for (auto& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);

  // The case writes its console output itself (--console-log), once its folder is
  // prepared: a case that refuses its folder says so on the sweep's standard error.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = 0;
  const std::string executable = hgmf_executable().string();
  const int error =
      posix_spawn(&pid, executable.c_str(), nullptr, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  if (error != 0)
    throw RunError(
        fmt::format("cannot start the case {}: {}", sweep_case.folder_name, std::strerror(error)));
  return pid;
}

/// The sweep's beds, before any case starts: each case's bed key, and each distinct bed
/// that the cache lacks generated once (with every core; a bed does not depend on the
/// thread count) and stored, so that the cases, side by side or not, all find their bed in
/// the cache.  Says on standard output which beds were generated and which found (unless
/// quiet).  Returns false when interrupted (nothing stored for the bed being generated).
bool generate_shared_beds(const SweepOptions& options, const std::vector<SweepCase>& cases,
                          const std::vector<CaseOutcome>& outcomes, const io::BedCache& cache) {
  struct SharedBed {
    coupling::CoupledSpec spec;
    std::vector<std::string> case_names;
  };
  std::map<std::string, SharedBed> beds;
  std::vector<std::string> order;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (outcomes[i].status == "invalid") continue;
    CommonOptions combined = options.common;
    combined.overrides.insert(combined.overrides.end(), cases[i].assignments.begin(),
                              cases[i].assignments.end());
    const coupling::CoupledSpec spec = load_case(combined).resolved.coupled;
    const std::string key = coupling::bed_cache_key(spec);
    auto [found, added] = beds.try_emplace(key, SharedBed{spec, {}});
    if (added) order.push_back(key);
    found->second.case_names.push_back(cases[i].folder_name);
  }
  for (const std::string& key : order) {
    SharedBed& shared = beds.at(key);
    const std::string names = fmt::format("{}", fmt::join(shared.case_names, ", "));
    std::string note;
    if (cache.find(shared.spec, note)) {
      if (!options.common.quiet)
        fmt::print("sweep: bed {} found in the bed cache, for {}\n", key, names);
      continue;
    }
    if (!options.common.quiet) {
      if (!note.empty()) fmt::print("sweep: {}\n", note);
      fmt::print("sweep: generating bed {} for {}\n", key, names);
      std::fflush(stdout);
    }
    shared.spec.n_threads = omp_get_num_procs();
    try {
      const coupling::BedState bed =
          coupling::generate_bed_state(shared.spec, {}, []() { return interrupt_requested(); });
      note = cache.store(shared.spec, bed);
    } catch (const Interrupted&) {
      return false;
    }
    if (!options.common.quiet) fmt::print("sweep: bed {} generated; {}\n", key, note);
    std::fflush(stdout);
  }
  return true;
}

int run_sweep(const SweepOptions& options) {
  std::vector<VariedKey> varied;
  for (const auto& argument : options.vary) varied.push_back(parse_vary(argument));
  if (varied.empty()) throw InputError("--vary", 0, {}, "give at least one --vary KEY=V1,V2,...");
  const std::vector<SweepCase> cases = plan_sweep(varied);

  // Check every value and every combination before running anything: a value that the
  // schema rejects is bad input for the whole sweep; a combination that fails the
  // cross-key checks only marks its case invalid.
  for (const auto& key : varied)
    for (const auto& value : key.values) {
      io::LoadedCase probe = load_case(options.common);
      io::apply_override(probe, fmt::format("{}={}", key.key, value), "--vary");
    }
  std::vector<CaseOutcome> outcomes(cases.size());
  std::vector<std::string> invalid_messages(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    CommonOptions combined = options.common;
    combined.overrides.insert(combined.overrides.end(), cases[i].assignments.begin(),
                              cases[i].assignments.end());
    try {
      require_runnable_sector_bed(load_case(combined));
    } catch (const InputError& error) {
      outcomes[i].status = "invalid";
      invalid_messages[i] = error.what();
      // The case's values travel as --set inside hgmf; a message about a varied key names
      // the option the user gave, --vary.
      const bool varied_key = std::any_of(
          cases[i].assignments.begin(), cases[i].assignments.end(), [&](const std::string& a) {
            return !error.key().empty() && a.starts_with(error.key() + "=");
          });
      if (error.file() == "--set" && varied_key) {
        invalid_messages[i] =
            InputError("--vary", error.line(), error.key(), error.detail()).what();
      }
    }
  }

  // Rank 0 takes the output folder; the others go on only when it could.
  const SweepRanks ranks;
  std::optional<io::OutputFolder> folder;
  if (ranks.is_root()) {
    try {
      folder.emplace(prepare_output_folder(options.common, "sweep"));
    } catch (...) {
      (void)ranks.root_says(false);
      throw;
    }
  }
  if (!ranks.root_says(true)) return 2;  // rank 0 said why
  const std::filesystem::path out = options.common.out_dir;
  const int threads_per_case = std::max(1, options.common.threads > 0 ? options.common.threads : 1);
  const int jobs =
      options.jobs > 0 ? options.jobs : std::max(1, omp_get_num_procs() / threads_per_case);
  const auto sweep_csv = folder ? folder->track("sweep.csv") : out / "sweep.csv";
  // The case folders of other ranks are recorded by rank 0, before any of them starts.
  if (ranks.distributed() && folder)
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (outcomes[i].status != "invalid") (void)folder->track_folder(cases[i].folder_name);
  // SIGINT and SIGTERM stop the cases while they run; afterwards (the plots) they end the
  // program.
  std::optional<InterruptGuard> interrupts(std::in_place);
  bool forwarded = false;
  const io::BedCache bed_cache(options.common.no_bed_cache ? std::filesystem::path()
                                                           : io::default_bed_cache_folder());
  // Under MPI rank 0 alone generates the beds; the others wait for it and then find them in
  // the shared cache (otherwise every rank would generate each bed at once, for the cache to
  // keep the first).
  bool beds_ready = true;
  if (!bed_cache.folder().empty() && ranks.is_root())
    beds_ready = generate_shared_beds(options, cases, outcomes, bed_cache);
  if (ranks.distributed()) beds_ready = ranks.root_says(beds_ready);
  if (!beds_ready) {
    interrupts.reset();
    if (ranks.is_root()) write_sweep_csv(sweep_csv, varied, cases, outcomes);
    fmt::print(stderr,
               "hgmf sweep: interrupted while generating the beds; no case started; resume "
               "with:\n  {}\n",
               resume_command_line());
    return interrupted_exit_status();
  }

  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  std::size_t finished = 0;
  const std::size_t n_cases = cases.size();
  const std::string rank_prefix =
      ranks.distributed() ? fmt::format("rank {}/{}: ", ranks.rank(), ranks.size()) : "";
  const auto report = [&](const std::size_t i) {
    notify_progress("sweep", static_cast<double>(finished) / static_cast<double>(n_cases),
                    fmt::format("{}: {}", cases[i].folder_name, outcomes[i].status));
    if (!options.common.quiet)
      fmt::print("{}[{}/{}] {}: {}\n", rank_prefix, finished, n_cases, cases[i].folder_name,
                 outcomes[i].status);
    std::fflush(stdout);
  };
  for (std::size_t i = 0; i < n_cases; ++i)
    if (outcomes[i].status == "invalid") {
      ++finished;
      if (!options.common.quiet && ranks.is_root())
        fmt::print(stderr, "{}: invalid: {}\n", cases[i].folder_name, invalid_messages[i]);
    }
  for (;;) {
    while (!interrupt_requested() && next < n_cases && static_cast<int>(running.size()) < jobs) {
      const std::size_t i = next++;
      if (outcomes[i].status == "invalid") continue;
      if (!ranks.runs_case(i)) continue;
      const auto case_folder = ranks.distributed() ? out / cases[i].folder_name
                                                   : folder->track_folder(cases[i].folder_name);
      CaseStart how = CaseStart::fresh;
      if (options.common.resume) {
        auto summary = read_summary(case_folder / "summary.json");
        if (!summary.empty()) {
          outcomes[i] = CaseOutcome{"ok", 0, std::move(summary)};
          ++finished;
          report(i);
          continue;
        }
        std::error_code error;
        if (std::filesystem::exists(case_folder / "checkpoint.bin", error))
          how = CaseStart::resume;
        else if (!std::filesystem::is_empty(case_folder, error) && !error)
          how = CaseStart::replace;  // a case stopped before its first checkpoint
      }
      std::filesystem::create_directories(case_folder);
      running[start_case(options, cases[i], case_folder, threads_per_case, how)] = i;
      outcomes[i].status = "running";
    }
    if (running.empty()) break;
    // A signal that came before the wait (or woke it: EINTR) is passed on here, once to
    // each running case: a second one would end it before its checkpoint.
    if (interrupt_requested() && !forwarded) {
      for (const auto& [pid, index] : running) kill(pid, interrupt_signal());
      forwarded = true;
    }
    // Polled rather than blocking, so that a signal between the check above and the wait
    // is not left waiting for a case to end.
    int wait_status = 0;
    const pid_t pid = waitpid(-1, &wait_status, WNOHANG);
    if (pid == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto found = running.find(pid);
    if (found == running.end()) continue;
    const std::size_t i = found->second;
    running.erase(found);
    CaseOutcome& outcome = outcomes[i];
    outcome.exit_status =
        WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : 128 + WTERMSIG(wait_status);
    outcome.summary = read_summary(out / cases[i].folder_name / "summary.json");
    const bool stopped =
        outcome.exit_status == 128 + SIGINT || outcome.exit_status == 128 + SIGTERM;
    outcome.status = outcome.exit_status == 0 && !outcome.summary.empty() ? "ok"
                     : stopped                                            ? "interrupted"
                                                                          : "failed";
    ++finished;
    report(i);
    if (ranks.is_root()) write_sweep_csv(sweep_csv, varied, cases, outcomes);
  }
  interrupts.reset();
  bool interrupted = interrupt_requested();
  if (ranks.distributed()) {
    // Every rank's cases, and whether any rank was stopped; rank 0 reads the summaries of
    // the others' cases from the shared folder.
    std::vector<int> codes(n_cases + 1, 0);
    for (std::size_t i = 0; i < n_cases; ++i)
      if (ranks.runs_case(i) || outcomes[i].status == "invalid")
        codes[i] = status_code(outcomes[i].status);
    codes[n_cases] = interrupted ? 1 : 0;
    const std::vector<int> combined = ranks.combine_max(codes);
    for (std::size_t i = 0; i < n_cases; ++i) {
      if (ranks.runs_case(i)) continue;
      outcomes[i].status = status_names[combined[i]];
      if (outcomes[i].status == "ok")
        outcomes[i].summary = read_summary(out / cases[i].folder_name / "summary.json");
    }
    interrupted = combined[n_cases] != 0;
    if (!ranks.is_root()) {
      if (interrupted) return interrupted_exit_status();
      const bool all_ok = std::all_of(outcomes.begin(), outcomes.end(),
                                      [](const auto& o) { return o.status == "ok"; });
      return all_ok ? 0 : 1;
    }
  }
  write_sweep_csv(sweep_csv, varied, cases, outcomes);
  if (interrupted) {
    const auto n_stopped = std::count_if(outcomes.begin(), outcomes.end(), [](const auto& o) {
      return o.status == "interrupted" || o.status == "pending";
    });
    fmt::print(stderr,
               "hgmf sweep: interrupted; {} of {} cases not finished (sweep.csv marks them "
               "interrupted or pending); resume with:\n  {}\n",
               n_stopped, n_cases, resume_command_line());
    return interrupted_exit_status();
  }
  const auto n_ok = static_cast<std::size_t>(std::count_if(
      outcomes.begin(), outcomes.end(), [](const auto& o) { return o.status == "ok"; }));
  if (!options.common.quiet)
    fmt::print("sweep: {} of {} cases ran to the end; {}\n", n_ok, n_cases, sweep_csv.string());
  run_python_tool_into(*folder, "plots/plot_sweep.py", {sweep_csv.string(), "--out", out.string()});
  folder->track("report.html");
  run_python_tool_into(*folder, "report/make_report.py", {out.string()});
  return n_ok == n_cases ? 0 : 1;
}

}  // namespace

Command register_sweep(CLI::App& parent) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* command = parent.add_subcommand(
      "sweep", "run the cross product of varied case keys (a process-window study)");
  add_common_options(*command, options->common, true);
  add_to_fracture_option(*command, options->common);
  add_bed_cache_option(*command, options->common);
  command
      ->add_option("--vary", options->vary,
                   "KEY=V1,V2,... a key and its values, e.g. "
                   "--vary process.temperature=\"200 degC,250 degC,300 degC\" (repeatable)")
      ->required();
  command
      ->add_option("--jobs", options->jobs,
                   "cases run side by side (default: cores / threads per case)")
      ->check(CLI::Range(1, 256));
  command->footer(
      "--threads gives the threads of each case (default 1); each case is `hgmf run` in its own "
      "sub-folder of --out, its console output in console.log there.");
  return {command, [options]() { return run_sweep(*options); }};
}

}  // namespace hgmf::app
