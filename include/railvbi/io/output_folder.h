#ifndef RAILVBI_IO_OUTPUT_FOLDER_H_
#define RAILVBI_IO_OUTPUT_FOLDER_H_

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace railvbi {

// A command's output folder, written all or nothing: every file goes to a temporary name in the
// folder first, and only Commit() renames them into place, so a failure half-way leaves the
// old outputs (or none) and no partial file. Refuses to replace existing outputs unless `force`.
// Its temporary files and the folders made for them are recorded for RemoveRecordedOnSignal, so
// that a run stopped by a signal leaves the folder as it was; the commit holds stop signals
// (StopSignalHold), so a stop lands before every rename or after them all.
class OutputFolder {
 public:
  // Checks `dir` (created at the first Write, so a failure before any output leaves no
  // folder). Throws InputError if `dir` is a file, or if one of `files` exists there and
  // `force` is false.
  OutputFolder(std::string dir, const std::vector<std::string>& files, bool force);
  ~OutputFolder();  // removes the temporary files of an uncommitted folder
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Writes one file (by its final name) through `write`. Throws InputError on an I/O failure.
  void Write(const std::string& name, const std::function<void(std::ostream&)>& write);
  // The same for a writer that wants a path (it must create that file); `name` may hold a
  // subfolder ("plots/profile.svg").
  void WriteFile(const std::string& name,
                 const std::function<void(const std::string& path)>& write);
  // Moves every written file into place and removes the files of the constructor's list that
  // were not written (an earlier run's: a forced run leaves no stale output beside new ones),
  // and the folder if that empties it. Throws InputError if a rename fails.
  void Commit();

  const std::string& dir() const { return dir_; }

 private:
  friend void CommitAll(const std::vector<OutputFolder*>& folders);
  void MoveIntoPlace();  // Commit() without the signal hold
  std::string TemporaryPath(const std::string& name) const;
  std::string PrepareTemporary(const std::string& name);  // makes folders, records the name

  std::string dir_;
  std::vector<std::string> files_;
  std::vector<std::string> written_;
  bool committed_ = false;
};

// Commits several folders as one: a command's outputs, under one hold of the stop signals, so
// that a stop never leaves some of them new and the others as before.
void CommitAll(const std::vector<OutputFolder*>& folders);

}  // namespace railvbi

#endif  // RAILVBI_IO_OUTPUT_FOLDER_H_
