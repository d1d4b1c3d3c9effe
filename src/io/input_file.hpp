#pragma once
/// What every reader does with an input file before and while reading it
/// (FORMATS.md E1, "Input files"): a path that is a directory or missing is
/// named as such; a UTF-8 byte order mark at the start is skipped; a NUL
/// byte is an error naming file and line (never a line cut short); and the
/// file's identity is remembered so that no output replaces it
/// (RefuseOutputOverInput).

#include <sys/types.h>

#include <optional>
#include <string>
#include <utility>

namespace terramob {

/// Checks that `path` names a readable regular file and remembers its
/// identity as an input of this process. Throws InputError "PATH: is a
/// directory: expected WHAT", "PATH: no such file: expected WHAT" or
/// "PATH: cannot be read (REASON): expected WHAT".
void OpenInputFile(const std::string& path, const std::string& what);

/// Throws InputError "FILE:LINE: field 'text' = 'a NUL byte (\0)': ..."
/// for the first NUL byte in [begin, end), `first_line` being the line
/// number of `begin`.
void RejectNulBytes(const char* begin, const char* end, const std::string& file,
                    long first_line = 1);
inline void RejectNulBytes(const std::string& text, const std::string& file, long line) {
  RejectNulBytes(text.data(), text.data() + text.size(), file, line);
}
/// RejectNulBytes over a whole file (for readers that take their lines as
/// C strings, where a NUL would end the line).
void RejectNulBytesInFile(const std::string& path);

/// The whole of standard input (a points file given as "-"), for readers
/// that read their file more than once. Throws InputError on a read error.
std::string ReadStandardInput();

/// Removes a UTF-8 byte order mark from the start of `text` (the first line
/// or the whole content of a file); true when there was one.
bool StripByteOrderMark(std::string* text);

/// Which file a path names: device and inode, and the file's birth time
/// where the file system records one (statx, STATX_BTIME). The birth time
/// tells a file apart from a later one given the same inode after the first
/// was deleted (ext4 reuses freed inodes at once).
struct FileIdentity {
  dev_t device = 0;
  ino_t inode = 0;
  std::optional<std::pair<long long, long>> birth;  ///< [s, ns] since the epoch
};

/// True when `a` and `b` are one file: the same device and inode, and the
/// same birth time where both carry one (without one, device and inode
/// alone decide: a reused inode is then taken for the old file).
bool SameFile(const FileIdentity& a, const FileIdentity& b);

/// Throws InputError when the file `out_path` would replace is one of the
/// inputs opened by OpenInputFile (SameFile, so another name, a hard link
/// or a symbolic link to an input is refused too, and a new file that took
/// the inode of an input deleted since is not):
/// "OUT: is the input file 'IN': expected an output path that is not an
/// input". Nothing happens when `out_path` does not exist yet.
void RefuseOutputOverInput(const std::string& out_path);

}  // namespace terramob
