#include <cctype>
#include "brdf/OutputFile.h"
#include "brdf/Limits.h"
#include <cerrno>
#include <sys/file.h>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

namespace brdf {
namespace {

std::string errnoText() { return std::strerror(errno); }

// Writes all of `contents` to `fd`; returns "" or the reason it could not.
std::string writeAll(int fd, std::string_view contents) {
  size_t written = 0;
  while (written < contents.size()) {
    ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR)
        continue;
      return errnoText();
    }
    written += size_t(n);
  }
  return "";
}

// Follows `path` through symbolic links to the file they finally name
// (which may not exist yet: a dangling link creates its target). A loop
// is an error.
Status resolveLinks(const std::string &path, std::string &resolved) {
  resolved = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st;
    if (::lstat(resolved.c_str(), &st) != 0 || !S_ISLNK(st.st_mode))
      return {};
    std::string target(PATH_MAX, '\0');
    ssize_t n = ::readlink(resolved.c_str(), target.data(), target.size());
    if (n < 0)
      return failure("cannot write '" + path + "': " + errnoText());
    target.resize(size_t(n));
    std::filesystem::path next(target);
    resolved = next.is_absolute() ? target : (std::filesystem::path(resolved).parent_path() / next).string();
  }
  return failure("cannot write '" + path + "': " + std::strerror(ELOOP));
}

// In place, for what cannot be renamed over: devices, FIFOs, terminals.
Status writeInPlace(const std::string &path, std::string_view contents) {
  int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0)
    return failure("cannot open '" + path + "': " + errnoText());
  std::string why = writeAll(fd, contents);
  if (::close(fd) != 0 && why.empty())
    why = errnoText();
  if (!why.empty())
    return failure("cannot write '" + path + "': " + why);
  return {};
}

Status writeThroughTemporary(const std::string &shown, const std::string &path, std::string_view contents,
                                  const struct stat *existing) {
  std::string temp = path + ".tmp.XXXXXX";
  int fd = mkstemp(temp.data());
  if (fd < 0)
    return failure("cannot create '" + temp + "': " + errnoText());
  std::string why = writeAll(fd, contents);
  // mkstemp creates 0600: keep the replaced file's mode, or use the usual one.
  mode_t mode;
  if (existing) {
    mode = existing->st_mode & 07777;
  } else {
    mode_t mask = umask(0);
    umask(mask);
    mode = 0666 & ~mask;
  }
  if (why.empty() && fchmod(fd, mode) != 0)
    why = errnoText();
  if (::close(fd) != 0 && why.empty())
    why = errnoText();
  if (why.empty() && std::rename(temp.c_str(), path.c_str()) != 0)
    why = errnoText();
  if (!why.empty()) {
    ::unlink(temp.c_str());
    return failure("cannot write '" + shown + "': " + why);
  }
  return {};
}

} // namespace

// The descriptor a path names when it names one of this process's own:
// /dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N; -1 otherwise.
// Writing through the descriptor keeps the caller's file description, its
// offset and append mode: reopening /dev/stdout would start at offset 0 of
// the shell's file (`{ echo a; tool -o /dev/stdout; } > log` lost "a"),
// and renaming over its target replaced the file (issue #34, G05).
static int ownDescriptor(const std::string &path) {
  if (path == "/dev/stdout")
    return STDOUT_FILENO;
  if (path == "/dev/stderr")
    return STDERR_FILENO;
  for (const char *prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    std::string_view p(prefix);
    if (path.rfind(p, 0) != 0 || path.size() == p.size() || path.size() > p.size() + 9)
      continue;
    int fd = 0;
    for (size_t i = p.size(); i < path.size(); ++i) {
      if (path[i] < '0' || path[i] > '9')
        return -1;
      fd = fd * 10 + (path[i] - '0');
    }
    return fd;
  }
  return -1;
}

Status writeFileAtomically(const std::string &path, std::string_view contents) {
  int own = path == "-" ? STDOUT_FILENO : ownDescriptor(path);
  if (own >= 0) {
    std::fflush(stdout);
    std::fflush(stderr);
    std::string why = writeAll(own, contents);
    if (!why.empty())
      return failure("cannot write to " + (path == "-" ? std::string("standard output") : "'" + path + "'") + ": " +
                     why);
    return {};
  }
  std::string target;
  if (Status resolved = resolveLinks(path, target); !resolved)
    return resolved;
  struct stat st;
  if (::stat(target.c_str(), &st) != 0) {
    if (errno != ENOENT)
      return failure("cannot write '" + path + "': " + errnoText());
    // /dev holds devices: a missing one is a typo, never a file to create
    // there (as root, a rename would put a regular file in /dev).
    if (target.rfind("/dev/", 0) == 0)
      return failure("cannot write '" + path + "': there is no such device (a file is never created in /dev)");
    return writeThroughTemporary(path, target, contents, nullptr);
  }
  if (S_ISDIR(st.st_mode))
    return failure("cannot write '" + path + "': " + std::strerror(EISDIR));
  if (!S_ISREG(st.st_mode))
    return writeInPlace(path, contents);
  return writeThroughTemporary(path, target, contents, &st);
}

Expected<std::string> readWholeFile(const std::string &path) {
  int fd = path == "-" ? STDIN_FILENO : ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  std::string shown = path == "-" ? "standard input" : "'" + path + "'";
  if (fd < 0)
    return failure("cannot open " + shown + ": " + errnoText());
  struct stat st;
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    if (fd != STDIN_FILENO)
      ::close(fd);
    return failure("cannot read " + shown + ": " + std::strerror(EISDIR));
  }
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && size_t(st.st_size) > kMaxSourceBytes) {
    if (fd != STDIN_FILENO)
      ::close(fd);
    char size[32];
    std::snprintf(size, sizeof size, "%.1f", double(st.st_size) / double(1 << 20));
    return failure(shown + " is " + size + " MiB; the limit for an input is " +
                   std::to_string(kMaxSourceBytes >> 20) + " MiB (docs/reliability.md)");
  }
  std::string contents;
  char buffer[65536];
  for (;;) {
    ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR)
      continue;
    if (n < 0) {
      std::string why = errnoText();
      if (fd != STDIN_FILENO)
        ::close(fd);
      return failure("cannot read " + shown + ": " + why);
    }
    if (n == 0)
      break;
    contents.append(buffer, size_t(n));
    // The limit holds while reading: `yes | brdf-opt -` or /dev/zero would
    // otherwise read until memory runs out (issue #34, G08).
    if (contents.size() > kMaxSourceBytes) {
      if (fd != STDIN_FILENO)
        ::close(fd);
      return failure("cannot read " + shown + ": it is over " + std::to_string(kMaxSourceBytes >> 20) +
                     " MiB, the limit for an input (docs/reliability.md)");
    }
  }
  if (fd != STDIN_FILENO)
    ::close(fd);
  return contents;
}

bool isSameRegularFile(const std::string &a, const std::string &b) {
  if (a == "-" || b == "-")
    return false;
  struct stat sa, sb;
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && S_ISREG(sa.st_mode) &&
         sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

Status writeFilesAtomically(const std::string &directory,
                                 const std::vector<std::pair<std::string, std::string>> &files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  bool created = !fs::exists(directory, ec);
  fs::create_directories(directory, ec);
  if (ec)
    return failure("cannot create '" + directory + "': " + ec.message());
  std::string temp = (fs::path(directory) / ".tmp.XXXXXX").string();
  auto undo = [&] {
    fs::remove_all(temp, ec);
    if (created)
      fs::remove(directory, ec);
  };
  if (!mkdtemp(temp.data())) {
    std::string why = errnoText();
    undo();
    return failure("cannot create a folder in '" + directory + "': " + why);
  }
  mode_t mask = umask(0);
  umask(mask);
  for (const auto &[name, text] : files) {
    std::string path = (fs::path(temp) / name).string();
    int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666 & ~mask);
    std::string why = fd < 0 ? errnoText() : writeAll(fd, text);
    if (fd >= 0 && ::close(fd) != 0 && why.empty())
      why = errnoText();
    if (!why.empty()) {
      undo();
      return failure("cannot write '" + (fs::path(directory) / name).string() + "': " + why);
    }
  }
  // Renames within one folder need no space: once every file is written,
  // they all land. The folder is locked while they do (flock on the
  // folder itself: no lock file is left behind), so two runs into one
  // folder land one after the other, never interleaved: the folder ends
  // with one run's files and its manifest (issue #34, G20).
  int folder = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder >= 0)
    while (::flock(folder, LOCK_EX) != 0 && errno == EINTR) {
    }
  auto unlock = [&] {
    if (folder >= 0)
      ::close(folder); // releases the lock
  };
  for (const auto &[name, text] : files) {
    (void)text;
    std::string from = (fs::path(temp) / name).string(), to = (fs::path(directory) / name).string();
    if (std::rename(from.c_str(), to.c_str()) != 0) {
      std::string why = errnoText();
      unlock();
      undo();
      return failure("cannot write '" + to + "': " + why);
    }
  }
  unlock();
  fs::remove(temp, ec);
  return {};
}

std::string outputFileStem(std::string_view sourceFile, std::string_view fallback) {
  std::string_view name = sourceFile.substr(sourceFile.find_last_of('/') == std::string_view::npos
                                                ? 0
                                                : sourceFile.find_last_of('/') + 1);
  if (size_t dot = name.find_last_of('.'); dot != std::string_view::npos && dot > 0)
    name = name.substr(0, dot);
  if (name.empty() || name.front() == '<') // "<memory>", "<stdin>": no file
    name = fallback;
  std::string stem;
  for (unsigned char c : name)
    stem += std::isalnum(c) || c == '-' || c == '_' || c == '.' ? char(c) : '_';
  if (stem.empty())
    stem = "brdf";
  if (stem.front() == '.')
    stem.front() = '_';
  return stem;
}

} // namespace brdf
