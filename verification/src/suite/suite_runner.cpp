#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include <fcntl.h>
#include <unistd.h>

#include <shockbench/solver/io/atomic_write.hpp>
#include <shockbench/verification/config/number_text.hpp>
#include <shockbench/verification/run/run_cache.hpp>
#include <shockbench/verification/suite/process.hpp>
#include <shockbench/verification/suite/suite_runner.hpp>

namespace shockbench::verification {
namespace {

namespace fs = std::filesystem;

// Work of a run, for the time estimate: the plan's estimate, else resolution^(dim + 1).
double run_cost(const PlannedRun& r) {
  return r.cost > 0 ? r.cost : std::pow(r.request.resolution, r.request.dim + 1);
}

// The run.json of a run that ended without writing its own, with the reason.
void write_failure_record(const fs::path& folder, const PlannedRun& r, const std::string& why) {
  fs::create_directories(folder);
  nlohmann::json run = {{"case", r.request.case_name},
                        {"dim", r.request.dim},
                        {"variant", r.request.variant},
                        {"resolution", r.request.resolution},
                        {"status", "failed"},
                        {"error", why},
                        {"wall_s", 0.0},
                        {"particles", 0},
                        {"steps", 0}};
  solver::write_file_atomically(folder / "run.json", run.dump(1) + "\n");
}

// A finished run's outcome as its folder holds it; a failure without a reason says "failed".
RunOutcome read_finished_run(const fs::path& folder) {
  RunOutcome outcome = read_run_folder(folder);
  if (!outcome.ok && outcome.error.empty()) outcome.error = "failed";
  return outcome;
}

// Moves a run made into .partial to its place under runs/ when it wrote its run.json and
// `finished`, else records `why` there; then reads it back.
RunOutcome settle(const PlannedRun& r, const SuiteRunOptions& o, bool finished,
                  const std::string& summary, const std::string& why) {
  const fs::path runs = o.out / "runs";
  const fs::path partial = runs / ".partial" / r.folder;
  const fs::path final_folder = runs / r.folder;
  const fs::path written = partial
                           / run_folder_name(r.request.case_name, r.request.dim, r.request.variant,
                                             r.request.resolution);
  std::error_code ec;
  fs::remove_all(final_folder, ec);
  if (finished && fs::exists(written / "run.json")) {
    solver::write_file_atomically(written / "summary.txt", summary);
    fs::rename(written, final_folder);
  } else {
    write_failure_record(final_folder, r, why);
  }
  fs::remove_all(partial, ec);
  return read_finished_run(final_folder);
}

// Under MPI the ranks take the runs in one order, costliest first, each the next one no rank has
// claimed: a claim is a file made with O_EXCL in a folder of this suite's launch, atomic on a
// local or shared file system, so the ranks balance themselves without a message.
bool claim(const fs::path& claims, std::size_t index) {
  const std::string file = (claims / std::to_string(index)).string();
  const int fd = ::open(file.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0644);
  if (fd < 0) return false;
  ::close(fd);
  return true;
}

RunOutcome execute(const PlannedRun& r, const SuiteRunOptions& o, int threads) {
  const fs::path partial = o.out / "runs" / ".partial" / r.folder;
  std::error_code ec;
  fs::remove_all(partial, ec);
  fs::create_directories(partial);
  std::vector<std::string> argv = {o.program.string(),
                                   "run",
                                   r.request.case_name,
                                   "--dim",
                                   std::to_string(r.request.dim),
                                   "--resolution",
                                   exact_text(r.request.resolution),
                                   "--variant",
                                   r.request.variant,
                                   "--threads",
                                   std::to_string(threads),
                                   "--quiet",
                                   "--out",
                                   partial.string()};
  for (const auto& s : r.request.overrides) argv.insert(argv.end(), {"--set", s});
  if (o.case_dir) argv.insert(argv.end(), {"--cases", o.case_dir->string()});
  if (!o.snapshots) argv.push_back("--no-snapshots");
  ProcessOptions po;
  po.environment = {{"OMP_NUM_THREADS", std::to_string(threads)}};
  po.without_launcher_environment = o.comm != nullptr && o.comm->parallel();
  po.capture_stdout = true;  // the run's one-screen summary, kept beside its results
  const ProcessResult result = run_process(argv, po);

  // A process killed after writing its run.json (while printing its summary) still died, so its
  // run is failed, as documented, and --resume makes it again.
  const bool killed = result.status >= 128;
  const std::string why =
      killed ? "the run process was killed by signal " + std::to_string(result.status - 128)
             : "the run process ended with status " + std::to_string(result.status)
                   + " without writing its results";
  return settle(r, o, !killed, result.out, why);
}

// A run made by a group of ranks together in this process: the group's rank 0 writes it into
// .partial and renames it, as execute() does for a child's. A run that cannot be decomposed is
// made by the group's rank 0 alone, as a child process, while the others wait.
RunOutcome execute_together(const CaseLibrary& library, const PlannedRun& r,
                            const SuiteRunOptions& o, int threads,
                            const solver::Communicator& group) {
  const fs::path partial = o.out / "runs" / ".partial" / r.folder;
  std::error_code ec;
  if (group.root()) {
    fs::remove_all(partial, ec);
    fs::create_directories(partial);
  }
  RunOptions ro;
  ro.out_root = partial;
  ro.quiet = true;
  ro.threads = threads;
  ro.snapshots = o.snapshots;
  ro.comm = &group;
  RunOutcome outcome;
  bool alone = false;
  std::string error;
  try {
    outcome = run_case(library, r.request, ro);
  } catch (const NotDecomposedError&) {
    alone = true;
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (alone) {
    RunOutcome mine;
    if (group.root()) mine = execute(r, o, threads);
    group.wait_for_all();
    return mine;
  }
  group.wait_for_all();  // every rank has left the run before its folder moves
  if (!group.root()) return outcome;
  return settle(r, o, error.empty(), outcome.summary,
                error.empty() ? "the run wrote no results" : error);
}

}  // namespace

std::vector<RunOutcome> run_suite(const CaseLibrary& library, const SuitePlan& plan,
                                  const SuiteRunOptions& options,
                                  const std::function<void(const RunEvent&)>& on_event) {
  const std::size_t n = plan.runs.size();
  std::vector<RunOutcome> outcomes(n);
  const bool shared = options.comm != nullptr && options.comm->parallel();
  const int rank = shared ? options.comm->rank() : 0;
  fs::create_directories(options.out / "runs");
  fs::path claims;
  if (shared) {
    // A folder of this launch's own: a killed suite's claims must not hold runs back.
    std::string name;
    if (options.comm->root()) {
      name = "claims-" + std::to_string(::getpid()) + "-"
             + std::to_string(std::chrono::system_clock::now().time_since_epoch().count());
      fs::create_directories(options.out / "runs" / ".partial" / name);
    }
    claims = options.out / "runs" / ".partial" / options.comm->broadcast(name, 0);
  }
  std::vector<char> ran_here(n, 0);  // char, not bool: the job threads write their own entries
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  const int jobs = std::max(1, std::min<int>(options.jobs, int(std::max<std::size_t>(n, 1))));
  const int threads = std::max(1, (options.threads > 0 ? options.threads : cores) / jobs);

  double total_cost = 0.0;
  for (const auto& r : plan.runs) total_cost += run_cost(r);
  const auto start = std::chrono::steady_clock::now();
  std::mutex mutex;
  std::size_t done = 0;
  double done_cost = 0.0, executed_cost = 0.0;
  auto finish = [&](std::size_t i, bool reused) {
    std::lock_guard lock(mutex);
    ++done;
    done_cost += run_cost(plan.runs[i]);
    if (!reused) executed_cost += run_cost(plan.runs[i]);
    RunEvent e;
    e.index = i;
    e.done = done;
    e.total = shared ? 0 : n;  // a rank does not know how many runs the others take
    e.rank = shared ? rank : -1;
    e.run = &plan.runs[i];
    e.outcome = &outcomes[i];
    e.reused = reused;
    e.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!shared && executed_cost > 0 && done < n)
      e.eta_s = e.elapsed_s / executed_cost * (total_cost - done_cost);
    if (!shared && done == n) e.eta_s = 0.0;
    if (on_event) on_event(e);
  };

  // The longest runs first (by estimated cost): with several jobs the suite then ends soon after
  // its longest run instead of waiting for one started last.
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return run_cost(plan.runs[a]) > run_cost(plan.runs[b]);
  });
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k = next++; k < order.size(); k = next++) {
      const std::size_t i = order[k];
      if (shared && !claim(claims, i)) continue;
      ran_here[i] = 1;
      const PlannedRun& r = plan.runs[i];
      const fs::path folder = options.out / "runs" / r.folder;
      bool reused = false;
      try {
        if (options.resume
            && finished_run_matches(folder, configuration_hash(library, r.request))) {
          outcomes[i] = read_run_folder(folder);
          reused = true;
        } else {
          outcomes[i] = execute(r, options, threads);
        }
      } catch (const std::exception& e) {  // an unreadable result: that run fails, not the suite
        outcomes[i].ok = false;
        outcomes[i].folder = folder;
        outcomes[i].error = e.what();
      }
      finish(i, reused);
    }
  };
  // Groups of ranks_per_run ranks: the group's rank 0 claims, and the group makes the run.
  auto group_worker = [&](const solver::Communicator& group) {
    std::size_t k = 0;
    for (;;) {
      std::string pick;
      if (group.root()) {
        while (pick.empty() && k < order.size()) {
          const std::size_t i = order[k++];
          if (!claim(claims, i)) continue;
          const bool reuse =
              options.resume
              && finished_run_matches(options.out / "runs" / plan.runs[i].folder,
                                      configuration_hash(library, plan.runs[i].request));
          pick = std::to_string(i) + (reuse ? " kept" : " run");
        }
      }
      pick = group.broadcast(pick, 0);
      if (pick.empty()) return;
      const std::size_t i = std::stoul(pick);
      const bool reused = pick.ends_with(" kept");
      const fs::path folder = options.out / "runs" / plan.runs[i].folder;
      try {
        outcomes[i] = reused ? read_run_folder(folder)
                             : execute_together(library, plan.runs[i], options, threads, group);
      } catch (const std::exception& e) {
        outcomes[i].ok = false;
        outcomes[i].folder = folder;
        outcomes[i].error = e.what();
      }
      if (group.root()) {
        ran_here[i] = 1;
        finish(i, reused);
      }
    }
  };
  if (shared && options.ranks_per_run > 1) {
    const solver::Communicator group =
        options.comm->split(options.comm->rank() / options.ranks_per_run);
    group_worker(group);
  } else {
    std::vector<std::thread> pool;
    for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  }
  if (shared) {
    options.comm->wait_for_all();
    if (!options.comm->root()) return outcomes;
    // The other ranks' runs, as they left them in their folders.
    for (std::size_t i = 0; i < n; ++i) {
      if (ran_here[i]) continue;
      const fs::path folder = options.out / "runs" / plan.runs[i].folder;
      try {
        outcomes[i] = read_finished_run(folder);
      } catch (const std::exception& e) {
        outcomes[i].ok = false;
        outcomes[i].folder = folder;
        outcomes[i].error = e.what();
      }
    }
  }
  // Every run of this suite has ended, so what is left in .partial is a killed suite's.
  std::error_code ec;
  fs::remove_all(options.out / "runs" / ".partial", ec);
  return outcomes;
}

}  // namespace shockbench::verification
