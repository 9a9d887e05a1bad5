// What a path names, checked before anything opens it: open() on a FIFO blocks until a writer
// comes, a device such as /dev/zero or /dev/urandom never ends, and a directory reads as nothing.
// Every place that opens a path from the user or from a file (models and the buffers and images
// they name, .sinew files, graphs, scripts, clips_from) asks this first, so each such path fails
// at once with what it is ("is a FIFO"), not with a hang or "no such file".
#pragma once

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>

namespace sinew::files {

// Why `path` is not a readable regular file, as a phrase to follow "PATH: " ("is a FIFO (named
// pipe), not a regular file"), or nullopt for a regular file. Symbolic links are followed (a link
// to a regular file is fine) and named when they lead to something else: a link to /dev/zero is
// "is a symbolic link to '/dev/zero', a device, not a regular file".
inline std::optional<std::string> not_regular_file(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int error = errno;
    struct stat link {};
    if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
      std::error_code ec;
      const std::filesystem::path target = std::filesystem::read_symlink(path, ec);
      return "is a symbolic link to '" + (ec ? std::string("?") : target.string()) + "', which cannot be followed (" +
             std::strerror(error) + ")";
    }
    if (error == ENOENT || error == ENOTDIR) return std::string("no such file");
    return std::string("cannot be read: ") + std::strerror(error);
  }
  if (S_ISREG(st.st_mode)) return std::nullopt;
  const char* what = S_ISDIR(st.st_mode)    ? "a directory"
                     : S_ISFIFO(st.st_mode) ? "a FIFO (named pipe)"
                     : S_ISCHR(st.st_mode)  ? "a device (character special file)"
                     : S_ISBLK(st.st_mode)  ? "a device (block special file)"
                     : S_ISSOCK(st.st_mode) ? "a socket"
                                            : "not a file";
  std::string phrase = std::string(what) + ", not a regular file";
  struct stat link {};
  if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
    std::error_code ec;
    const std::filesystem::path target = std::filesystem::read_symlink(path, ec);
    return "is a symbolic link to '" + (ec ? std::string("?") : target.string()) + "', " + phrase;
  }
  return "is " + phrase;
}

}  // namespace sinew::files
