// Output files written whole or not at all, and removed when a signal stops the run.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "cli.hpp"

namespace footing::cli {
namespace {

// The temporary files being written, for the signal handler: each slot holds a path owned by its
// OutputFile, or null. A lock-free atomic is all a handler may read.
std::array<std::atomic<const char*>, 4> g_temporary_files{};
static_assert(std::atomic<const char*>::is_always_lock_free);

constexpr std::array kStopSignals = {SIGINT, SIGTERM, SIGHUP};

extern "C" void remove_temporary_files_and_die(int signal) {
  for (const auto& slot : g_temporary_files)
    if (const char* path = slot.load()) ::unlink(path);
  // SA_RESETHAND has put the default action back: the signal ends the process as it would have.
  ::raise(signal);
}

// The signals that would remove a temporary file, held back while one is created and registered
// (so that none is created unseen).
class StopSignalsHeld {
 public:
  StopSignalsHeld() {
    sigset_t stop;
    sigemptyset(&stop);
    for (int s : kStopSignals) sigaddset(&stop, s);
    pthread_sigmask(SIG_BLOCK, &stop, &before_);
  }
  ~StopSignalsHeld() { pthread_sigmask(SIG_SETMASK, &before_, nullptr); }
  StopSignalsHeld(const StopSignalsHeld&) = delete;
  StopSignalsHeld& operator=(const StopSignalsHeld&) = delete;

 private:
  sigset_t before_;
};

// The permissions a file created now gets (0666 less the umask), which mkstemp's 0600 is not.
// The umask can only be read by setting it: read once, on the first output file, which the
// commands open before any worker thread starts.
mode_t new_file_mode() {
  static const mode_t mode = [] {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return static_cast<mode_t>(0666 & ~mask);
  }();
  return mode;
}

}  // namespace

void remove_output_files_on_signals() {
  for (int s : kStopSignals) {
    struct sigaction now {};
    if (sigaction(s, nullptr, &now) != 0 || now.sa_handler == SIG_IGN) continue;
    struct sigaction act {};
    act.sa_handler = remove_temporary_files_and_die;
    act.sa_flags = SA_RESETHAND;
    sigemptyset(&act.sa_mask);
    for (int other : kStopSignals) sigaddset(&act.sa_mask, other);
    sigaction(s, &act, nullptr);
  }
}

OutputFile::OutputFile(const std::string& path) : path_(path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw UsageError("--out", path, "is a directory");
  const fs::path target(path);
  temp_ = (target.parent_path() / ("." + target.filename().string() + ".XXXXXX")).string();
  const mode_t new_mode = new_file_mode();
  int fd = -1;
  {
    const StopSignalsHeld held;
    fd = ::mkstemp(temp_.data());
    if (fd < 0)
      throw UsageError("--out", path, std::string("cannot write there: ") + std::strerror(errno));
    for (std::size_t k = 0; k < g_temporary_files.size() && slot_ < 0; ++k) {
      const char* none = nullptr;
      if (g_temporary_files[k].compare_exchange_strong(none, temp_.c_str()))
        slot_ = static_cast<int>(k);
    }
  }
  if (slot_ < 0) {
    ::close(fd);
    ::unlink(temp_.c_str());
    throw std::logic_error("more output files open at once than the signal handler tracks");
  }
  if (::fchmod(fd, new_mode) != 0 || !(file_ = ::fdopen(fd, "wb"))) {
    const int error = errno;
    ::close(fd);
    fail(error);
  }
}

OutputFile::~OutputFile() { discard(); }

void OutputFile::write(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail(errno);
}

void OutputFile::commit() {
  // A buffered write fails at the latest when flushed or closed.
  const bool flushed = std::fflush(file_) == 0 && !std::ferror(file_);
  const int flush_error = errno;
  const bool closed = std::fclose(file_) == 0;
  const int close_error = errno;
  file_ = nullptr;
  if (!flushed) fail(flush_error);
  if (!closed) fail(close_error);
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) fail(errno);
  g_temporary_files[static_cast<std::size_t>(slot_)].store(nullptr);
  slot_ = -1;
}

void OutputFile::fail(int error) {
  discard();
  throw OutputError("cannot write " + path_ + ": " +
                    (error != 0 ? std::strerror(error) : "the write failed"));
}

void OutputFile::discard() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  if (slot_ < 0) return;
  ::unlink(temp_.c_str());
  g_temporary_files[static_cast<std::size_t>(slot_)].store(nullptr);
  slot_ = -1;
}

}  // namespace footing::cli
