#include "railvbi/io/output_folder.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "railvbi/core/input_error.h"
#include "railvbi/core/signal_cleanup.h"

namespace railvbi {

namespace fs = std::filesystem;

OutputFolder::OutputFolder(std::string dir, const std::vector<std::string>& files, bool force)
    : dir_(std::move(dir)), files_(files) {
  if (fs::exists(dir_) && !fs::is_directory(dir_)) {
    throw InputError(dir_ + ": cannot use it as the output folder (it is a file)");
  }
  if (force) return;
  for (const std::string& name : files) {
    if (fs::exists(fs::path(dir_) / name)) {
      throw InputError((fs::path(dir_) / name).string() +
                       ": exists; expected a fresh output folder (pass --force to replace it)");
    }
  }
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ignored;
  for (const std::string& name : written_) fs::remove(TemporaryPath(name), ignored);
}

std::string OutputFolder::TemporaryPath(const std::string& name) const {
  const fs::path final_path = fs::path(dir_) / name;
  return (final_path.parent_path() /
          ("." + final_path.filename().string() + ".tmp-" + std::to_string(::getpid())))
      .string();
}

std::string OutputFolder::PrepareTemporary(const std::string& name) {
  std::error_code error;
  const fs::path parent = (fs::path(dir_) / name).parent_path();
  std::vector<fs::path> made;  // the folders this write makes, the outermost last
  for (fs::path p = parent; !p.empty() && !fs::exists(p, error); p = p.parent_path()) {
    made.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = made.rbegin(); it != made.rend(); ++it) RemoveOnSignal(it->string(), true);
  fs::create_directories(parent, error);
  if (error) {
    throw InputError(parent.string() + ": cannot create the output folder (" + error.message() +
                     ")");
  }
  written_.push_back(name);
  RemoveOnSignal(TemporaryPath(name), false);
  return TemporaryPath(name);
}

void OutputFolder::WriteFile(const std::string& name,
                             const std::function<void(const std::string& path)>& write) {
  write(PrepareTemporary(name));
}

void OutputFolder::Write(const std::string& name, const std::function<void(std::ostream&)>& write) {
  const std::string path = PrepareTemporary(name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path + ": cannot create the file");
  write(out);
  out.flush();
  if (!out) throw InputError(path + ": writing failed (disk full?)");
}

void OutputFolder::MoveIntoPlace() {
  for (const std::string& name : written_) {
    std::error_code error;
    fs::rename(TemporaryPath(name), fs::path(dir_) / name, error);
    if (error) throw InputError((fs::path(dir_) / name).string() + ": " + error.message());
  }
  committed_ = true;
  std::error_code ignored;
  for (const std::string& name : files_) {
    if (std::find(written_.begin(), written_.end(), name) != written_.end()) continue;
    if (!fs::remove(fs::path(dir_) / name, ignored)) continue;
    // The folders that removal emptied, up to this one ("plots/", then the folder itself).
    for (fs::path p = (fs::path(dir_) / name).parent_path(); fs::is_directory(p, ignored) &&
                                                             fs::is_empty(p, ignored);
         p = p.parent_path()) {
      fs::remove(p, ignored);
      if (p == fs::path(dir_)) break;
    }
  }
}

void OutputFolder::Commit() { CommitAll({this}); }

void CommitAll(const std::vector<OutputFolder*>& folders) {
  const StopSignalHold hold;
  for (OutputFolder* folder : folders) folder->MoveIntoPlace();
}

}  // namespace railvbi
