#include "io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <mutex>
#include <vector>

#include "terramob/core/error.hpp"

namespace terramob {
namespace {

struct InputIdentity {
  FileIdentity file;
  std::string path;
};

std::mutex& InputsMutex() {
  static std::mutex mutex;
  return mutex;
}

std::vector<InputIdentity>& Inputs() {
  static std::vector<InputIdentity> inputs;
  return inputs;
}

/// The identity of the file `info` describes, its birth time read by statx
/// from `path` (absent where the file system records none or the call fails).
FileIdentity IdentityOf(const struct stat& info, const std::string& path) {
  FileIdentity id;
  id.device = info.st_dev;
  id.inode = info.st_ino;
  struct statx extended {};
  if (::statx(AT_FDCWD, path.c_str(), 0, STATX_INO | STATX_BTIME, &extended) == 0 &&
      (extended.stx_mask & STATX_BTIME) != 0 && extended.stx_ino == info.st_ino) {
    id.birth = {static_cast<long long>(extended.stx_btime.tv_sec),
                static_cast<long>(extended.stx_btime.tv_nsec)};
  }
  return id;
}

void RememberInput(const FileIdentity& id, const std::string& path) {
  const std::lock_guard<std::mutex> lock(InputsMutex());
  for (InputIdentity& input : Inputs()) {
    if (SameFile(input.file, id)) return;
    if (input.file.device == id.device && input.file.inode == id.inode) {
      input = {id, path};  // a new file in the inode of an input deleted since
      return;
    }
  }
  Inputs().push_back({id, path});
}

[[noreturn]] void ThrowNulByte(const std::string& file, long line) {
  ThrowInputError({file, line}, "text", "a NUL byte (\\0)",
                  "a text line (a NUL byte is no character of a CSV or INI file)");
}

}  // namespace

bool SameFile(const FileIdentity& a, const FileIdentity& b) {
  if (a.device != b.device || a.inode != b.inode) return false;
  return !(a.birth && b.birth) || *a.birth == *b.birth;
}

void OpenInputFile(const std::string& path, const std::string& what) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    const int error = errno;
    if (error == ENOENT || error == ENOTDIR) {
      throw InputError(path + ": no such file: expected " + what);
    }
    throw InputError(path + ": cannot be read (" + std::strerror(error) + "): expected " + what);
  }
  if (S_ISDIR(info.st_mode)) throw InputError(path + ": is a directory: expected " + what);
  std::ifstream probe(path, std::ios::binary);
  if (!probe) {
    throw InputError(path + ": cannot be read (" + std::strerror(errno) + "): expected " + what);
  }
  RememberInput(IdentityOf(info, path), path);
}

void RejectNulBytes(const char* begin, const char* end, const std::string& file, long first_line) {
  const void* nul = std::memchr(begin, '\0', static_cast<std::size_t>(end - begin));
  if (nul == nullptr) return;
  long line = first_line;
  for (const char* c = begin; c != static_cast<const char*>(nul); ++c) line += *c == '\n';
  ThrowNulByte(file, line);
}

void RejectNulBytesInFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> block(1 << 16);
  long line = 1;
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const auto count = static_cast<std::size_t>(in.gcount());
    if (count == 0) break;
    const char* begin = block.data();
    const char* end = begin + count;
    if (std::memchr(begin, '\0', count) != nullptr) RejectNulBytes(begin, end, path, line);
    for (const char* c = begin; c != end; ++c) line += *c == '\n';
  }
}

bool StripByteOrderMark(std::string* text) {
  if (text->compare(0, 3, "\xEF\xBB\xBF") != 0) return false;
  text->erase(0, 3);
  return true;
}

void RefuseOutputOverInput(const std::string& out_path) {
  struct stat info {};
  if (out_path.empty() || out_path == "-" || ::stat(out_path.c_str(), &info) != 0) return;
  const FileIdentity out = IdentityOf(info, out_path);
  const std::lock_guard<std::mutex> lock(InputsMutex());
  for (const InputIdentity& input : Inputs()) {
    if (SameFile(input.file, out)) {
      throw InputError(out_path + ": is the input file '" + input.path +
                       "': expected an output path that is not one of the inputs (writing it "
                       "would destroy the input)");
    }
  }
}

std::string ReadStandardInput() {
  std::string text;
  std::array<char, 1 << 16> block{};
  while (std::cin) {
    std::cin.read(block.data(), static_cast<std::streamsize>(block.size()));
    text.append(block.data(), static_cast<std::size_t>(std::cin.gcount()));
  }
  if (std::cin.bad()) throw InputError("standard input: read error: expected a readable stream");
  return text;
}

}  // namespace terramob
