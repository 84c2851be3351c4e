#include "core/output_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "core/input_error.hpp"

namespace rescue::core {
namespace fs = std::filesystem;

namespace {

// What a signal handler removes: temporaries (unlink) and directories a run created
// (rmdir, so only if empty). Fixed storage, no allocation: the handler only reads flags
// and calls async-signal-safe functions.
constexpr int kSlots = 64;
constexpr std::size_t kMaxPath = 4096;
std::array<std::array<char, kMaxPath>, kSlots> slot_paths;
// 0 free, 1 being written, 2 a temporary file, 3 a directory to remove if empty.
std::array<std::atomic<int>, kSlots> slot_state;
std::atomic<unsigned> temp_counter{0};

int register_slot(const std::string& path, int kind) {
  if (path.size() >= kMaxPath) return -1;
  for (int k = 0; k < kSlots; ++k) {
    int expected = 0;
    if (!slot_state[k].compare_exchange_strong(expected, 1)) continue;
    std::memcpy(slot_paths[k].data(), path.c_str(), path.size() + 1);
    slot_state[k].store(kind);
    return k;
  }
  return -1;
}

void unregister_slot(int slot) {
  if (slot >= 0) slot_state[slot].store(0);
}

extern "C" void remove_temporaries_and_die(int signal) {
  for (int k = 0; k < kSlots; ++k)
    if (slot_state[k].load() == 2) ::unlink(slot_paths[k].data());
  for (int k = 0; k < kSlots; ++k)  // directories in registration order: innermost first
    if (slot_state[k].load() == 3) ::rmdir(slot_paths[k].data());
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

std::string why(int error) {
  return std::strerror(error);
}

// Where a symbolic link leads, to write there rather than replace the link; nullopt for a
// link through /proc (/dev/stdout -> /proc/self/fd/1): such a target is written in place,
// since renaming onto the file behind a descriptor would cut the descriptor off.
std::optional<fs::path> link_target(const fs::path& link) {
  fs::path p = link;
  for (int hop = 0; hop < 40; ++hop) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) return p;
    fs::path next = fs::read_symlink(p, ec);
    if (ec) return p;
    if (next.is_relative()) next = p.parent_path() / next;
    if (next.lexically_normal().string().rfind("/proc/", 0) == 0) return std::nullopt;
    p = next;
  }
  return p;  // a loop: stat fails on it below
}

}  // namespace

OutputFile::OutputFile(std::string path, std::string option)
    : path_(std::move(path)), option_(std::move(option)) {
  if (path_.empty() || path_.back() == '/')
    throw InputError(kCommandLine, option_, "expected a file name, got \"" + path_ + "\"");
  struct stat st {};
  std::optional<fs::path> resolved = link_target(path_);
  const bool exists = ::stat(path_.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode))
    throw InputError(path_, option_, "is a directory (expected a file name)");
  if (exists && (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode) || !resolved)) {
    // O_NONBLOCK: a FIFO without a reader fails with ENXIO instead of blocking forever.
    const int probe = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (probe < 0)
      throw InputError(path_, option_,
                       errno == ENXIO ? std::string("FIFO has no reader (it would block)")
                                      : "cannot open for writing: " + why(errno));
    out_.open(path_, std::ios::binary | std::ios::out);  // in place; the reader keeps it open
    ::close(probe);
    if (!out_) throw InputError(path_, option_, "cannot open for writing");
    return;
  }
  if (!resolved) throw InputError(path_, option_, "a link through /proc to nothing that exists");
  if (exists && !S_ISREG(st.st_mode))
    throw InputError(path_, option_, "is neither a regular file, a FIFO nor a character device");
  target_ = resolved->string();  // the link's target, never the link itself
  const fs::path target(target_);
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  struct stat dst {};
  if (::stat(dir.c_str(), &dst) != 0 || !S_ISDIR(dst.st_mode))
    throw InputError(path_, option_, "directory " + dir.string() + " does not exist");
  // In a sticky directory (/tmp) only the owner of the file or of the directory may
  // replace the file: the rename at the end would fail after all the work.
  const uid_t me = ::geteuid();
  if (exists && (dst.st_mode & S_ISVTX) && me != 0 && st.st_uid != me && dst.st_uid != me)
    throw InputError(path_, option_,
                     "cannot be replaced: it belongs to another user in a sticky directory");
  // A short name of its own: a temporary named after the file could pass NAME_MAX.
  const std::string hidden = ".rescue-" + std::to_string(::getpid()) + "-" +
                             std::to_string(temp_counter.fetch_add(1)) + ".tmp";
  temp_ = (dir / hidden).string();
  slot_ = register_slot(temp_, 2);
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    const int error = errno;
    unregister_slot(slot_);
    throw InputError(path_, option_, "cannot create a file in " + dir.string() + ": " + why(error));
  }
}

OutputFile::~OutputFile() {
  if (committed_ || temp_.empty()) return;
  out_.close();
  ::unlink(temp_.c_str());
  unregister_slot(slot_);
}

void OutputFile::commit() {
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  if (temp_.empty()) {
    if (!written) throw std::runtime_error("cannot write " + path_ + ": write failed");
    committed_ = true;
    return;
  }
  std::error_code ec;
  if (written) fs::rename(temp_, target_, ec);
  if (!written || ec) {
    ::unlink(temp_.c_str());
    unregister_slot(slot_);
    committed_ = true;
    throw std::runtime_error("cannot write " + path_ + ": " +
                             (written ? ec.message() : std::string("write failed")));
  }
  unregister_slot(slot_);
  committed_ = true;
}

void write_output_file(const std::string& path, const std::string& option,
                       const std::string& text) {
  OutputFile f(path, option);
  f.stream() << text;
  f.commit();
}

std::vector<std::string> make_output_directory(const std::string& dir, const std::string& option) {
  if (dir.empty()) throw InputError(kCommandLine, option, "expected a directory name, got \"\"");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(dir, option, "exists and is not a directory");
  std::vector<std::string> created;
  for (fs::path p = fs::absolute(dir, ec); !p.empty() && !fs::exists(p, ec); p = p.parent_path())
    created.push_back(p.string());
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, option, "cannot create the directory: " + ec.message());
  return created;
}

int remove_on_signal_if_empty(const std::string& dir) {
  return register_slot(fs::absolute(dir).string(), 3);
}

void forget_on_signal(int slot) {
  unregister_slot(slot);
}

void refuse_same_file(const std::vector<std::pair<std::string, std::string>>& files) {
  const auto device = [](const std::string& path) {  // /dev/null may take any number
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
  };
  for (std::size_t a = 0; a < files.size(); ++a)
    for (std::size_t b = a + 1; b < files.size(); ++b) {
      if (device(files[a].first)) break;
      std::error_code ec1, ec2;
      // Absolute first: weakly_canonical leaves a relative path whose first part does not
      // exist yet relative, so "x.csv" and "./x.csv" would not compare equal.
      const auto pa = fs::weakly_canonical(fs::absolute(files[a].first, ec1), ec1);
      const auto pb = fs::weakly_canonical(fs::absolute(files[b].first, ec2), ec2);
      std::error_code ec3;
      const bool same =
          (!ec1 && !ec2 && pa == pb) || fs::equivalent(files[a].first, files[b].first, ec3);
      if (same)
        throw InputError(files[b].first, files[b].second,
                         "names the same file as " + files[a].second + " (" + files[a].first + ")");
    }
}

std::string utf8_path(const std::string& path) {
  std::string out;
  std::size_t i = 0;
  while (i < path.size()) {
    const auto c = static_cast<unsigned char>(path[i]);
    const int more = c < 0x80         ? 0
                     : (c >> 5) == 6  ? 1
                     : (c >> 4) == 14 ? 2
                     : (c >> 3) == 30 ? 3
                                      : -1;
    bool ok = more >= 0 && i + more < path.size() && c != 0xc0 && c != 0xc1 && c <= 0xf4;
    for (int k = 1; ok && k <= more; ++k) ok = (static_cast<unsigned char>(path[i + k]) >> 6) == 2;
    if (ok && more >= 2) {  // overlong forms, UTF-16 surrogates, beyond U+10FFFF (RFC 3629)
      const auto d = static_cast<unsigned char>(path[i + 1]);
      ok = !(c == 0xe0 && d < 0xa0) && !(c == 0xed && d >= 0xa0) && !(c == 0xf0 && d < 0x90) &&
           !(c == 0xf4 && d >= 0x90);
    }
    if (ok) {
      out.append(path, i, more + 1);
      i += more + 1;
    } else {
      char esc[5];
      std::snprintf(esc, sizeof esc, "\\x%02x", c);
      out += esc;
      ++i;
    }
  }
  return out;
}

void remove_temporaries_on_signal() {
  struct sigaction action {};
  action.sa_handler = remove_temporaries_and_die;
  sigemptyset(&action.sa_mask);
  for (const int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGALRM, SIGXFSZ, SIGUSR1, SIGUSR2,
                      SIGVTALRM, SIGPROF})
    ::sigaction(s, &action, nullptr);
}

}  // namespace rescue::core
