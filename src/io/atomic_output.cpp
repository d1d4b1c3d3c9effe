#include "terramob/io/atomic_output.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "io/input_file.hpp"
#include "io/output_target.hpp"

namespace terramob {
namespace {

// The temporaries being written, for a signal handler to remove: each slot
// holds the c_str() of a live AtomicOutput's temp_path_ or nullptr. Lock-free
// atomics, so reading them in a handler is async-signal-safe.
constexpr std::size_t kMaxTemporaries = 64;
std::array<std::atomic<const char*>, kMaxTemporaries> g_temporaries{};

int RegisterTemporary(const char* path) {
  for (std::size_t k = 0; k < kMaxTemporaries; ++k) {
    const char* expected = nullptr;
    if (g_temporaries[k].compare_exchange_strong(expected, path)) return static_cast<int>(k);
  }
  return -1;  // more outputs at once than slots: that one is not removed on a signal
}

void ReleaseTemporary(int slot) {
  if (slot >= 0) g_temporaries[static_cast<std::size_t>(slot)].store(nullptr);
}

void OnTerminatingSignal(int signal_number) {
  RemoveTemporaryOutputs();
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

}  // namespace

void RemoveTemporaryOutputs() noexcept {
  for (const std::atomic<const char*>& slot : g_temporaries) {
    if (const char* path = slot.load()) ::unlink(path);
  }
}

void RemoveTemporaryOutputsOnSignals() {
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction current {};
    if (::sigaction(signal_number, nullptr, &current) != 0) continue;
    if (current.sa_handler != SIG_DFL) continue;  // ignored (nohup, background) or handled
    struct sigaction action {};
    action.sa_handler = OnTerminatingSignal;
    sigemptyset(&action.sa_mask);
    ::sigaction(signal_number, &action, nullptr);
  }
}

AtomicOutput::AtomicOutput(const std::string& path) : path_(path) {
  const OutputTarget target = ResolveOutputTarget(path);
  if (target.kind == OutputKind::kStdout) {
    to_stdout_ = true;
    return;
  }
  RefuseOutputOverInput(path);
  if (target.kind == OutputKind::kStream) {  // a device or FIFO: written into, never replaced
    streaming_ = true;
    file_.open(path, std::ios::out | std::ios::binary);
    if (!file_) throw OutputError("cannot open '" + path + "' for writing");
    return;
  }
  target_path_ = target.path;  // a symbolic link's file: the link stays
  temp_path_ = target_path_ + ".tmp." + std::to_string(::getpid());
  // Listed before it exists: a signal between the open and the listing would
  // leave the temporary behind. Removing a path not yet created is harmless.
  temporary_slot_ = RegisterTemporary(temp_path_.c_str());
  file_.open(temp_path_, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!file_) {
    ReleaseTemporary(temporary_slot_);
    temporary_slot_ = -1;
    throw OutputError("cannot open '" + temp_path_ + "' for writing (output '" + path + "')");
  }
}

AtomicOutput::~AtomicOutput() {
  if (!to_stdout_ && !streaming_ && !committed_) {
    file_.close();
    std::remove(temp_path_.c_str());
  }
  ReleaseTemporary(temporary_slot_);  // after the remove or rename: a signal between removes it
}

std::ostream& AtomicOutput::stream() { return to_stdout_ ? std::cout : file_; }

void AtomicOutput::Commit() {
  if (to_stdout_) {
    std::cout.flush();
    errno = 0;
    const bool flushed = std::fflush(stdout) == 0;
    const int error = errno;
    if (!flushed || !std::cout || std::ferror(stdout)) {
      throw OutputError(std::string("cannot write standard output") +
                        (error != 0 ? std::string(": ") + std::strerror(error) : std::string()));
    }
    committed_ = true;
    return;
  }
  file_.flush();
  if (!file_) throw OutputError("error while writing '" + (streaming_ ? path_ : temp_path_) + "'");
  file_.close();
  if (streaming_) {
    if (!file_) throw OutputError("error while closing '" + path_ + "'");
    committed_ = true;
    return;
  }
  RefuseOutputOverInput(path_);
  if (std::rename(temp_path_.c_str(), target_path_.c_str()) != 0) {
    throw OutputError("cannot rename '" + temp_path_ + "' to '" + target_path_ + "'");
  }
  committed_ = true;
}

}  // namespace terramob
