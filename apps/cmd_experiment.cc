#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "case_pool.h"
#include "command.h"
#include "flags.h"
#include "railvbi/core/input_error.h"
#include "railvbi/core/thread_count.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/io/experiment_files.h"
#include "railvbi/io/output_folder.h"
#include "railvbi/io/sweep.h"
#include "railvbi/pipeline/experiment_results.h"
#include "railvbi/pipeline/experiment_summary.h"
#include "railvbi/pipeline/sweep_cases.h"

DEFINE_int32(jobs, 0, "cases run at once (0: the CPUs it may run on)");
DEFINE_string(shard, "", "i/n: run every n-th case from the i-th (1 <= i <= n)");
DEFINE_string(table, "", "print the tables of results.md from DIR's results.csv");

namespace railvbi::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSweepFile = "sweep.yaml";  // the sweep a results folder was made from

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Writes one file all or nothing (through OutputFolder's temporary name).
void WriteAtomically(const fs::path& path, const std::string& text) {
  OutputFolder folder(path.parent_path().string(), {path.filename().string()}, true);
  folder.Write(path.filename().string(), [&text](std::ostream& out) { out << text; });
  folder.Commit();
}

std::pair<int, int> ParseShard(const std::string& text) {
  int shard = 0, count = 0;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &shard, &count, &rest) != 2 || count < 1 || shard < 1 ||
      shard > count) {
    throw InputError("flag --shard: expected i/n with 1 <= i <= n (e.g. 2/8), found '" + text +
                     "'");
  }
  return {shard, count};
}

// The last line of a failed case's log: the reason its run gave.
std::string FailureMessage(const fs::path& log, int exit_code) {
  std::istringstream lines(ReadText(log));
  std::string last;
  for (std::string line; std::getline(lines, line);) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  if (exit_code > 128) return "killed by signal " + std::to_string(exit_code - 128);
  if (last.size() > 400) last = last.substr(0, 400) + "...";
  return "exit " + std::to_string(exit_code) + ": " + last;
}

std::string Duration(double seconds) {
  char text[32];
  if (seconds < 90.0) {
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  } else if (seconds < 5400.0) {
    std::snprintf(text, sizeof text, "%.1f min", seconds / 60.0);
  } else {
    std::snprintf(text, sizeof text, "%.1f h", seconds / 3600.0);
  }
  return text;
}

// Writes results.csv, results.md and the summary plots into `out`; returns the failed count.
int WriteResults(const Sweep& sweep, const std::vector<SweepCase>& cases,
                 const std::function<std::string(const SweepCase&)>& case_dir,
                 const std::string& out) {
  const ResultTable table = CollectResults(sweep, cases, case_dir);
  const auto figures = ExperimentFigures(sweep, table);
  std::vector<std::string> files = {kSweepFile, "results.csv", "results.md"};
  for (const auto& [name, figure] : figures) files.push_back(name);
  OutputFolder folder(out, files, true);
  folder.Write(kSweepFile, [&](std::ostream& o) { o << SweepToYaml(sweep); });
  folder.Write("results.csv", [&](std::ostream& o) { o << ResultTableCsv(table); });
  folder.Write("results.md", [&](std::ostream& o) { o << ResultsMarkdown(sweep, table); });
  for (const auto& [name, figure] : figures) {
    folder.WriteFile(name, [&figure = figure](const std::string& path) {
      WriteFigureSvg(figure, path);
    });
  }
  folder.Commit();
  return CountFailedCases(table);
}

int RunSweep() {
  Progress progress("experiment");
  progress.Stage("read " + FLAGS_config + " and resolve its cases");
  const Sweep sweep = LoadSweep(FLAGS_config);
  const std::vector<SweepCase> all = ExpandSweep(sweep);
  std::map<std::string, std::string> case_yaml;  // every case resolved before any runs
  for (const SweepCase& c : all) case_yaml[c.name] = ConfigToYaml(ResolveCase(sweep, c));
  const auto [shard, num_shards] = FLAGS_shard.empty() ? std::pair{1, 1} : ParseShard(FLAGS_shard);
  const std::vector<SweepCase> mine = ShardCases(all, shard, num_shards);
  const int parallel = ThreadCount(FLAGS_jobs);
  const fs::path out(FLAGS_out);
  if (fs::exists(out) && !fs::is_directory(out))
    throw InputError("--out " + FLAGS_out + ": expected a folder, found a file");

  // Resume: a case whose folder holds a finished run of the same resolved config is kept.
  std::vector<ProcessJob> jobs;
  std::vector<const SweepCase*> queued;
  const fs::path self = fs::read_symlink("/proc/self/exe");
  int reused = 0;
  for (const SweepCase& c : mine) {
    const fs::path dir = out / "cases" / c.name;
    const std::optional<CaseRecord> record = ReadCaseRecord((dir / kCaseRecordFile).string());
    if (!FLAGS_force && record && record->ok && fs::exists(dir / kCaseConfigFile) &&
        ReadText(dir / kCaseConfigFile) == case_yaml[c.name]) {
      ++reused;
      continue;
    }
    fs::create_directories(dir);
    fs::remove(dir / kCaseRecordFile);  // not finished until its run ends
    WriteAtomically(dir / kCaseConfigFile, case_yaml[c.name]);
    jobs.push_back({{self.string(), "run", "--config", (dir / kCaseConfigFile).string(), "--out",
                     dir.string(), "--force"},
                    (dir / kCaseLogFile).string()});
    queued.push_back(&c);
  }
  progress.Stage("run " + std::to_string(jobs.size()) + " of " + std::to_string(mine.size()) +
                 " cases" + (num_shards > 1 ? " (shard " + FLAGS_shard + ")" : "") + ", " +
                 std::to_string(reused) + " kept from an earlier run, " + std::to_string(parallel) +
                 " at a time");
  std::fprintf(stderr, "[experiment] %zu cases to run, %d at a time\n", jobs.size(), parallel);
  int done = 0, failed = 0;
  double busy_s = 0.0;  // the finished cases' wall time
  RunProcesses(jobs, parallel, [&](size_t i, const ProcessOutcome& outcome) {
    const fs::path dir = out / "cases" / queued[i]->name;
    CaseRecord record;
    record.ok = outcome.exit_code == 0;
    record.exit_code = outcome.exit_code;
    record.wall_s = outcome.wall_s;
    if (!record.ok) record.message = FailureMessage(dir / kCaseLogFile, outcome.exit_code);
    WriteAtomically(dir / kCaseRecordFile, CaseRecordJson(record));
    ++done;
    failed += record.ok ? 0 : 1;
    busy_s += outcome.wall_s;
    const double eta = busy_s / done * static_cast<double>(jobs.size() - done) / parallel;
    std::fprintf(stderr, "[experiment] %s %s in %.1f s: %d/%zu done, %d failed, ETA %s\n",
                 queued[i]->name.c_str(), record.ok ? "finished" : "FAILED", outcome.wall_s, done,
                 jobs.size(), failed, Duration(eta).c_str());
  });
  progress.Stage("collect the results into " + FLAGS_out);
  const int failures = WriteResults(
      sweep, mine, [&out](const SweepCase& c) { return (out / "cases" / c.name).string(); },
      FLAGS_out);
  progress.Done();
  std::printf("%zu cases, %d failed: %s/{results.csv, results.md, plots/}\n", mine.size(), failures,
              FLAGS_out.c_str());
  return failures > 0 ? kExitFailed : kExitOk;
}

// Merges the results folders of one sweep's shards into `--out`.
int MergeShards(const std::vector<std::string>& dirs) {
  Progress progress("experiment");
  progress.Stage("merge " + std::to_string(dirs.size()) + " shards");
  std::optional<Sweep> sweep;
  std::string sweep_yaml;
  for (const std::string& dir : dirs) {
    const fs::path path = fs::path(dir) / kSweepFile;
    if (!fs::exists(path))
      throw InputError("--merge " + dir + ": expected a sweep's results folder, found no " +
                       kSweepFile);
    const std::string text = ReadText(path);
    if (!sweep) {
      sweep = ParseSweep(text, path.string(), "");
      sweep_yaml = text;
    } else if (text != sweep_yaml) {
      throw InputError("--merge " + dir + ": " + kSweepFile + " differs from " + dirs.front() +
                       "'s: the shards of one merge must come from one sweep");
    }
  }
  // Each case from the shard that finished it (the first, if several did).
  const std::vector<SweepCase> cases = ExpandSweep(*sweep);
  std::map<std::string, std::string> where;
  for (const SweepCase& c : cases) {
    for (const std::string& dir : dirs) {
      const fs::path case_dir = fs::path(dir) / "cases" / c.name;
      if (ReadCaseRecord((case_dir / kCaseRecordFile).string())) {
        where.emplace(c.name, case_dir.string());
        break;
      }
    }
  }
  const int failures = WriteResults(
      *sweep, cases,
      [&](const SweepCase& c) {
        const auto it = where.find(c.name);
        return it != where.end() ? it->second
                                 : (fs::path(dirs.front()) / "cases" / c.name).string();
      },
      FLAGS_out);
  progress.Done();
  std::printf(
      "%zu cases from %zu shards, %d failed or missing: %s/{results.csv, results.md, "
      "plots/}\n",
      cases.size(), dirs.size(), failures, FLAGS_out.c_str());
  return failures > 0 ? kExitFailed : kExitOk;
}

int RunExperimentCommand(const RepeatedFlags& repeated) {
  if (!FLAGS_table.empty()) {
    const fs::path dir(FLAGS_table);
    const Sweep sweep = ParseSweep(ReadText(dir / kSweepFile), (dir / kSweepFile).string(), "");
    std::printf("%s",
                ResultsMarkdown(sweep, ReadResultTableCsv((dir / "results.csv").string())).c_str());
    return kExitOk;
  }
  if (FLAGS_out.empty())
    throw InputError("flag --out: required by `railvbi experiment`, found nothing");
  if (!repeated.merge.empty()) return MergeShards(repeated.merge);
  if (FLAGS_config.empty())
    throw InputError("flag --config: `railvbi experiment` needs a sweep file, found nothing");
  return RunSweep();
}

}  // namespace

const Command& ExperimentCommand() {
  static const Command command = {
      "experiment",
      "a sweep of runs from one base config: results.csv, results.md, plots; parallel, resumable",
      "railvbi experiment --config SWEEP --out DIR [--jobs N] [--shard i/n] [--force]\n"
      "       railvbi experiment --merge DIR... --out DIR\n"
      "       railvbi experiment --table DIR\n"
      "  Runs every case of the sweep (docs/experiments.md) as its own `railvbi run` in\n"
      "  DIR/cases/case-NNNN/, N at a time (default: the CPUs it may run on), and writes\n"
      "  DIR/{results.csv, results.md, plots/}. A rerun keeps the cases whose folder holds a\n"
      "  finished run of the same resolved config (--force reruns all). --shard runs every n-th\n"
      "  case from the i-th; --merge joins shards' folders; --table prints results.md's tables\n"
      "  from DIR/results.csv. Exit 1 when a case failed (the others finish; results.csv says\n"
      "  why), 2 for a bad sweep (checked before any case runs).",
      {"config_optional", "out_optional", "force", "jobs", "shard", "table"},
      false,
      false,
      RunExperimentCommand,
      false,
      true};
  return command;
}

}  // namespace railvbi::app
