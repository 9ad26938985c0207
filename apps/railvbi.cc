// railvbi: identify the track irregularities of railway bridges from car-body accelerations.
// One program with git-style subcommands; this file holds the flags, the dispatch and the exit
// codes, and nothing else.

#include <gflags/gflags.h>
#include <glog/logging.h>
#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "command.h"
#include "flags.h"
#include "huge_pages.h"
#include "railvbi/core/input_error.h"
#include "railvbi/core/nearest_name.h"
#include "railvbi/core/signal_cleanup.h"
#include "version.h"

DEFINE_string(config, "", "YAML config file");
DEFINE_string(out, "", "output folder");
DEFINE_string(truth, "", "the --out of a simulate, for compare");
DEFINE_bool(force, false, "replace existing outputs");
DEFINE_int32(modes_per_span, 0, "modes per span (0: the config's estimator.modes_per_span)");

namespace railvbi::app {
namespace {

const std::vector<const Command*>& Commands() {
  static const std::vector<const Command*> commands = {
      &ModesCommand(),     &SimulateCommand(), &FilterCommand(), &SmoothCommand(),
      &CalibrateCommand(), &CompareCommand(),  &RunCommand(),    &ExperimentCommand()};
  return commands;
}

// Flags every command accepts (glog's verbosity and logging switches).
const std::vector<std::string> kCommonFlags = {"v", "logtostderr", "alsologtostderr"};

void PrintUsage() {
  std::printf(
      "railvbi: track irregularities of railway bridges from car-body accelerations\n\n"
      "usage: railvbi <command> [flags]\n\ncommands:\n");
  for (const Command* c : Commands()) std::printf("  %-10s %s\n", c->name, c->summary);
  std::printf("  %-10s %s\n", "help", "this text, or `railvbi help <command>`");
  std::printf(
      "\nExit codes: 0 success, 1 the computation failed, 2 bad input.\n"
      "Common flags: --v=1 for per-iteration detail; --help (-h) after a command prints its "
      "help.\n"
      "railvbi --version prints the version.\n");
}

void PrintCommandHelp(const Command& c) {
  std::printf("railvbi %s: %s\n\nusage: %s\n", c.name, c.summary, c.usage);
}

// Whether the arguments after the command ask for its help (--help or -h anywhere among them).
bool AsksForHelp(int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") return true;
  }
  return false;
}

const Command* FindCommand(const std::string& name) {
  for (const Command* c : Commands()) {
    if (name == c->name) return c;
  }
  return nullptr;
}

// Parses `--name=value`, `--name value` and `--name` (booleans) for `command`, setting gflags
// through SetCommandLineOption so that a bad value is reported here (gflags itself would exit
// with code 1). Throws InputError for an unknown flag or a bad value.
RepeatedFlags ParseFlags(const Command& command, int argc, char** argv) {
  std::vector<std::string> allowed = command.flags;
  // "config_optional", "out_optional": the command takes the flag but does not require it.
  std::replace(allowed.begin(), allowed.end(), std::string("config_optional"),
               std::string("config"));
  std::replace(allowed.begin(), allowed.end(), std::string("out_optional"), std::string("out"));
  allowed.insert(allowed.end(), kCommonFlags.begin(), kCommonFlags.end());
  if (command.takes_set) allowed.push_back("set");
  if (command.takes_measurements) allowed.push_back("measurements");
  if (command.takes_estimates) allowed.push_back("estimates");
  if (command.takes_merge) allowed.push_back("merge");
  RepeatedFlags repeated;
  bool after_merge = false;  // `--merge A B C` (as a shell glob gives them) takes A, B and C
  for (int i = 2; i < argc; ++i) {
    std::string arg = argv[i];
    if (after_merge && arg.rfind("--", 0) != 0) {
      repeated.merge.push_back(arg);
      continue;
    }
    after_merge = false;
    if (arg.rfind("--", 0) != 0) {
      throw InputError(std::string("argument '") + arg + "': expected a flag --name=value");
    }
    arg = arg.substr(2);
    const size_t eq = arg.find('=');
    std::string name = arg.substr(0, eq);
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      throw InputError("flag --" + name + ": unknown for `railvbi " + command.name +
                       "`; did you mean --" + NearestName(name, allowed) + "? (railvbi help " +
                       command.name + ")");
    }
    gflags::CommandLineFlagInfo info;
    const bool is_bool =
        name != "set" && gflags::GetCommandLineFlagInfo(name.c_str(), &info) && info.type == "bool";
    std::string value;
    if (eq != std::string::npos) {
      value = arg.substr(eq + 1);
    } else if (is_bool) {
      value = "true";
    } else if (i + 1 < argc) {
      value = argv[++i];
    } else {
      throw InputError("flag --" + name + ": expected a value, found the end of the line");
    }
    if (name == "set") {
      repeated.set.push_back(value);
    } else if (name == "measurements") {
      repeated.measurements.push_back(value);
    } else if (name == "init") {
      repeated.init.push_back(value);
    } else if (name == "estimates") {
      repeated.estimates.push_back(value);
    } else if (name == "merge") {
      repeated.merge.push_back(value);
      after_merge = true;
    } else if (gflags::SetCommandLineOption(name.c_str(), value.c_str()).empty()) {
      throw InputError("flag --" + name + ": expected a " + info.type + ", found '" + value + "'");
    }
  }
  return repeated;
}

void RequireFlag(const Command& command, const char* name, const std::string& value) {
  const auto& flags = command.flags;
  if (std::find(flags.begin(), flags.end(), name) != flags.end() && value.empty()) {
    throw InputError(std::string("flag --") + name + ": required by `railvbi " + command.name +
                     "`, found nothing (usage: " + command.usage + ")");
  }
}

// SIGINT and SIGTERM: the uncommitted outputs removed, then the signal's own end (so the
// caller sees the process killed by it); during the outputs' commit, after it.
extern "C" void OnStopSignal(int signal_number) {
  if (DeferStopSignal(signal_number)) return;
  RemoveRecordedOnSignal();
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigaction(signal_number, &fallback, nullptr);
  raise(signal_number);
}

void InstallStopHandlers() {
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  for (const int signal_number : {SIGINT, SIGTERM}) sigaction(signal_number, &action, nullptr);
}

int Main(int argc, char** argv) {
  google::InitGoogleLogging(argv[0]);
  InstallStopHandlers();
  FLAGS_logtostderr = true;
  if (argc < 2) {
    PrintUsage();
    return kExitBadInput;
  }
  const std::string name = argv[1];
  if (name == "help" || name == "--help" || name == "-h") {
    if (argc > 2) {
      const Command* c = FindCommand(argv[2]);
      if (c == nullptr) {
        std::fprintf(stderr, "railvbi help: unknown command '%s'\n", argv[2]);
        return kExitBadInput;
      }
      PrintCommandHelp(*c);
      return kExitOk;
    }
    PrintUsage();
    return kExitOk;
  }
  if (name == "--version") {
    std::printf("%s\n", VersionText());
    return kExitOk;
  }
  const Command* command = FindCommand(name);
  if (command == nullptr) {
    std::vector<std::string> names;
    for (const Command* c : Commands()) names.push_back(c->name);
    std::fprintf(stderr, "railvbi: unknown command '%s'; did you mean '%s'? (railvbi help)\n",
                 name.c_str(), NearestName(name, names).c_str());
    return kExitBadInput;
  }
  if (AsksForHelp(argc, argv)) {
    PrintCommandHelp(*command);
    return kExitOk;
  }
  try {
    const RepeatedFlags repeated = ParseFlags(*command, argc, argv);
    RequireFlag(*command, "config", FLAGS_config);
    RequireFlag(*command, "out", FLAGS_out);
    if (command->takes_measurements && repeated.measurements.empty()) {
      throw InputError(std::string("flag --measurements: required by `railvbi ") + command->name +
                       "`, found nothing (usage: " + command->usage + ")");
    }
    return command->run(repeated);
  } catch (const InputError& e) {
    std::fprintf(stderr, "railvbi %s: error: %s\n", command->name, e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "railvbi %s: failed: %s\n", command->name, e.what());
    return kExitFailed;
  }
}

}  // namespace
}  // namespace railvbi::app

int main(int argc, char** argv) {
  railvbi::app::RestartWithTransparentHugePages(argv);
  railvbi::app::KeepFreedMemoryForReuse();
  return railvbi::app::Main(argc, argv);
}
