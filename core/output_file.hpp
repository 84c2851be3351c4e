#pragma once
// Output files: every path checked before the work starts, written whole or not
// at all, never left half-written.
//
// A regular file (new, or to be replaced) is written under a temporary name beside
// it, ".rescue-PID-K.tmp", and renamed into place by commit(). A symbolic link is
// followed: its target is written, the link is never replaced. A FIFO or a character
// device (/dev/null, a pipe into another program), or a link through /proc
// (/dev/stdout), is written in place: a rename would replace the node with a regular
// file. Everything else is refused.
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace rescue::core {

class OutputFile {
 public:
  // Decides now whether `path` can be written: throws InputError(path, option, ...)
  // for an empty path, a directory, a socket or block device, a missing or
  // unwritable directory, or a FIFO that nobody reads (opening it would hang).
  // For a regular file the temporary is created here, so a read-only directory is
  // found before the work, not after it.
  OutputFile(std::string path, std::string option);
  ~OutputFile();  // removes an uncommitted temporary
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  // Flushes and moves the file into place; throws std::runtime_error on failure
  // (the temporary is removed).
  void commit();

 private:
  std::string path_, option_, target_, temp_;  // temp_ empty when written in place
  std::ofstream out_;
  int slot_ = -1;  // in the signal-time registry of temporaries
  bool committed_ = false;
};

// Writes `text` to `path` through an OutputFile.
void write_output_file(const std::string& path, const std::string& option, const std::string& text);

// Creates directory `dir` (with missing parents) for the outputs `option` names.
// Throws InputError if it exists and is not a directory, or cannot be created.
// Returns the directories it created, innermost first.
std::vector<std::string> make_output_directory(const std::string& dir, const std::string& option);

// Refuses (InputError) two entries that name the same file: the same path once
// symbolic links and "." / ".." are resolved, or the same existing file (hard
// links). Each entry is {path, what names it} (an option, "the scenario"). A
// character device (/dev/null) may be named any number of times.
void refuse_same_file(const std::vector<std::pair<std::string, std::string>>& files);

// `path` as valid UTF-8, for JSON outputs: file names are bytes, JSON text is
// UTF-8, so each byte that does not belong to a valid UTF-8 sequence is written
// as the four characters \xNN.
std::string utf8_path(const std::string& path);

// Installs handlers for the terminating signals (SIGINT, SIGTERM, SIGHUP, SIGQUIT,
// SIGPIPE, SIGALRM, SIGXFSZ, SIGUSR1, SIGUSR2, SIGVTALRM, SIGPROF) that remove every
// uncommitted temporary output file and the directories registered below, then end the
// process by the same signal.
void remove_temporaries_on_signal();

// A directory the work created, removed (if empty) should a signal end the process;
// returns a slot for forget_on_signal (-1 when the registry is full).
int remove_on_signal_if_empty(const std::string& dir);
void forget_on_signal(int slot);

}  // namespace rescue::core
