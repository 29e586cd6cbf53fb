// SPDX-License-Identifier: MIT
#pragma once
// Writing traces and metrics: numbers in the shortest form that reads back to the same double,
// files written under a unique temporary name and renamed when complete (a failure, a signal or a
// concurrent writer never leaves a truncated or mixed file that looks finished). Traces are
// streamed row by row: never held in memory.

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <vector>

#include "aug/record/columns.hpp"
#include "signal_cleanup.hpp"

namespace aug::apps {

inline void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, r.ptr);
}

/// This host's name as it appears in aug's temporary names: gethostname() with every character
/// outside [A-Za-z0-9.-] replaced by '-' (never an '@' nor a '/'), at most 64 characters.
inline std::string temporary_host() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0 || buf[0] == '\0') return "unknown-host";
  std::string h;
  for (const char* c = buf; *c && h.size() < 64; ++c) {
    const bool ok = (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') ||
                    (*c >= '0' && *c <= '9') || *c == '.' || *c == '-';
    h += ok ? *c : '-';
  }
  return h;
}

/// The owner of an aug temporary, read from its file name (no directory):
/// `<target>.<pid>@<host>.XXXXXX.partial` (AtomicFile, XXXXXX from mkstemps) or
/// `.aug_write_test.<pid>@<host>` (check_output_dir's probe). Anything else is not aug's.
struct TemporaryOwner {
  long pid = 0;
  std::string host;
};

inline bool parse_temporary_name(const std::string& name, TemporaryOwner& owner) {
  const auto mkstemp_char = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
  };
  // "<pid>@<host>", the whole of `s`: pid 1..INT_MAX without leading zeros, host as above.
  const auto owner_of = [&](const std::string& s) {
    const std::size_t at = s.find('@');
    if (at == std::string::npos || at == 0 || at > 10 || s[0] == '0') return false;
    long pid = 0;
    for (std::size_t i = 0; i < at; ++i) {
      if (s[i] < '0' || s[i] > '9') return false;
      pid = pid * 10 + (s[i] - '0');
    }
    const std::string host = s.substr(at + 1);
    if (pid > INT_MAX || host.empty() || host.size() > 64) return false;
    for (char c : host)
      if (!(mkstemp_char(c) || c == '.' || c == '-')) return false;
    owner.pid = pid;
    owner.host = host;
    return true;
  };
  const std::string probe = ".aug_write_test.";
  if (name.compare(0, probe.size(), probe) == 0) return owner_of(name.substr(probe.size()));
  const std::string tail = ".partial";  // <target>.<owner>.XXXXXX.partial
  if (name.size() < tail.size() + 7 ||
      name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
    return false;
  const std::size_t rand_at = name.size() - tail.size() - 6;
  for (std::size_t i = rand_at; i < rand_at + 6; ++i)
    if (!mkstemp_char(name[i])) return false;
  if (name[rand_at - 1] != '.') return false;
  const std::string head = name.substr(0, rand_at - 1);  // <target>.<pid>@<host>
  const std::size_t at = head.rfind('@');
  if (at == std::string::npos) return false;
  const std::size_t dot = head.rfind('.', at);
  if (dot == std::string::npos || dot == 0) return false;  // a target name is required
  return owner_of(head.substr(dot + 1));
}

/// Whether process `pid` exists on this host (EPERM: it exists, owned by someone else).
inline bool process_alive(long pid) {
  return ::kill(static_cast<::pid_t>(pid), 0) == 0 || errno != ESRCH;
}

/// Removes, in `dir`, the temporaries that runs killed by SIGKILL (or a crash, a power cut) left
/// behind, and only those: a regular file (not a link) with exactly aug's name pattern
/// (parse_temporary_name), written on this host by a process that no longer exists, and not
/// locked (every AtomicFile holds an flock on its temporary while it writes, which the kernel
/// drops when the writer dies: this keeps the files of live writers in another pid namespace
/// that share the host name). Returns the paths removed. Never throws; a file it cannot check is
/// kept.
inline std::vector<std::filesystem::path> remove_stale_temporaries(
    const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> removed;
  const std::string host = temporary_host();
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    TemporaryOwner owner;
    const fs::path p = it->path();
    if (!parse_temporary_name(p.filename().string(), owner)) continue;
    if (owner.host != host || process_alive(owner.pid)) continue;
    const int fd = ::open(p.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) continue;
    struct stat held {
    }, named{};
    const bool ours = ::fstat(fd, &held) == 0 && S_ISREG(held.st_mode) &&
                      ::flock(fd, LOCK_EX | LOCK_NB) == 0 && ::lstat(p.c_str(), &named) == 0 &&
                      named.st_dev == held.st_dev && named.st_ino == held.st_ino;
    if (ours && ::unlink(p.c_str()) == 0) removed.push_back(p);
    ::close(fd);
  }
  return removed;
}

/// Output to a file descriptor through a 64 kB buffer. A failed write throws (through the
/// ostream, whose badbit exceptions are on) std::runtime_error naming `name` and the system's
/// reason, saved at once (errno is never read after another call).
class FdOutBuf : public std::streambuf {
 public:
  FdOutBuf(int fd, std::string name) : fd_(fd), name_(std::move(name)) {
    setp(buf_, buf_ + sizeof buf_);
  }
  /// Writes out the buffer; throws on failure.
  void flush_or_throw() {
    const char* p = pbase();
    while (p < pptr()) {
      const ::ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0) {
        if (errno == EINTR) continue;
        const int err = errno;
        setp(buf_, buf_ + sizeof buf_);
        throw std::runtime_error("failed writing " + name_ + ": " + std::strerror(err));
      }
      p += n;
    }
    setp(buf_, buf_ + sizeof buf_);
  }

 protected:
  int_type overflow(int_type ch) override {
    flush_or_throw();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  int sync() override {
    flush_or_throw();
    return 0;
  }

 private:
  int fd_;
  std::string name_;
  char buf_[1 << 16];
};

/// A file written under a unique temporary name in its folder
/// (`<name>.<pid>@<host>.XXXXXX.partial`, made by mkstemps: two processes writing the same file
/// never share a temporary; the pid and host let a later run remove it if a SIGKILL left it behind,
/// remove_stale_temporaries()) and renamed to `path` by commit(), atomically: `path` is either the
/// old file or a complete new one, never a mixture (the last commit wins). Destroyed without
/// commit() (an error, an exception) it removes the temporary and leaves `path` untouched; so does
/// a SIGINT/SIGTERM/SIGHUP once remove_temporaries_on_signal() is installed (signal_cleanup.hpp).
/// Every failure message names the file and the system's reason ("No space left on device").
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path) : path_(std::move(path)) {
    std::string tmpl = path_.string() + "." + std::to_string(::getpid()) + "@" + temporary_host() +
                       ".XXXXXX.partial";
    fd_ = ::mkstemps(tmpl.data(), 8);
    if (fd_ < 0) {
      const int err = errno;
      throw std::runtime_error("cannot write " + path_.string() + ": " + std::strerror(err));
    }
    tmp_ = tmpl;
    // Held until close: remove_stale_temporaries() never takes a live writer's file. Where the
    // file system has no locks, the name's pid and host still protect it.
    (void)::flock(fd_, LOCK_EX | LOCK_NB);
    try {
      slot_ = register_temporary(tmp_);
    } catch (...) {
      ::close(fd_);
      ::unlink(tmp_.c_str());
      throw;
    }
    // mkstemps makes the file 0600: give it the mode a plain creation would (0666 & ~umask).
    const ::mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd_, 0666 & ~mask);
    buf_ = std::make_unique<FdOutBuf>(fd_, path_.string() + " (temporary " + tmp_ + ")");
    out_ = std::make_unique<std::ostream>(buf_.get());
    out_->exceptions(std::ios::badbit);
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (committed_) return;
    if (fd_ >= 0) ::close(fd_);
    ::unlink(tmp_.c_str());
    unregister_temporary(slot_);
  }

  std::ostream& stream() noexcept { return *out_; }
  /// The temporary being written (for tests).
  const std::string& temporary() const noexcept { return tmp_; }

  void commit() {
    const auto fail = [&](const std::string& what, int err) {
      if (fd_ >= 0) ::close(fd_);
      fd_ = -1;
      ::unlink(tmp_.c_str());
      unregister_temporary(slot_);
      committed_ = true;
      throw std::runtime_error(what + ": " + std::strerror(err));
    };
    const std::string name = path_.string() + " (temporary " + tmp_ + ")";
    try {
      out_->flush();
      buf_->flush_or_throw();
    } catch (const std::runtime_error&) {
      ::close(fd_);
      fd_ = -1;
      ::unlink(tmp_.c_str());
      unregister_temporary(slot_);
      committed_ = true;
      throw;
    }
    if (::fsync(fd_) != 0) {
      const int err = errno;  // saved before anything else can change it
      if (err != EINVAL) fail("failed writing " + name, err);
    }
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) {
      const int err = errno;
      fail("failed writing " + name, err);
    }
    if (::rename(tmp_.c_str(), path_.c_str()) != 0) {
      const int err = errno;
      fail("cannot rename to " + path_.string(), err);
    }
    unregister_temporary(slot_);
    committed_ = true;
  }

 private:
  std::filesystem::path path_;
  std::string tmp_;
  int fd_ = -1;
  int slot_ = -1;
  std::unique_ptr<FdOutBuf> buf_;
  std::unique_ptr<std::ostream> out_;
  bool committed_ = false;
};

/// Writes a file atomically: `write(std::ostream&)` fills the temporary, renamed when complete.
template <class Write>
void write_file_atomically(const std::filesystem::path& path, Write&& write) {
  AtomicFile f(path);
  write(f.stream());
  f.commit();
}

inline void write_text_atomically(const std::filesystem::path& path, const std::string& content) {
  write_file_atomically(path, [&](std::ostream& f) {
    f.write(content.data(), static_cast<std::streamsize>(content.size()));
  });
}

/// The CSV header of a row type: its column names from sim::Columns<Row>.
template <class Row>
std::string csv_header() {
  std::string h;
  for (const auto& c : sim::Columns<Row>::list) {
    if (!h.empty()) h += ',';
    h += c.name;
  }
  return h;
}

/// Streams rows as CSV into `out` through a reused buffer of about 1 MB: every `thin`-th row
/// (counting from the first), and the last row always (finish() writes it if it was skipped).
template <class Row>
class CsvTraceWriter {
 public:
  CsvTraceWriter(std::ostream& out, int thin) : out_(out), thin_(thin < 1 ? 1 : thin) {
    buf_.reserve(kBuffer);
    buf_ += csv_header<Row>();
    buf_ += '\n';
  }

  void add(const Row& r) {
    if (--to_next_ == 0) {  // a countdown: no division per row
      to_next_ = thin_;
      append(r);
      pending_ = false;
    } else {
      last_ = r;
      pending_ = true;
    }
  }

  /// Writes the last row if thinning skipped it, and everything buffered.
  void finish() {
    if (pending_) append(last_);
    pending_ = false;
    flush();
  }

 private:
  static constexpr std::size_t kBuffer = std::size_t(1) << 20;

  void append(const Row& r) {
    bool first = true;
    for (const auto& c : sim::Columns<Row>::list) {
      if (!first) buf_ += ',';
      first = false;
      append_number(buf_, c.get(r));
    }
    buf_ += '\n';
    if (buf_.size() > kBuffer - 1024) flush();
  }
  void flush() {
    out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }

  std::ostream& out_;
  long thin_;
  long to_next_ = 1;  ///< rows until the next written one (the first is)
  Row last_{};
  bool pending_ = false;
  std::string buf_;
};

/// Checks that DIR exists (creating it) and accepts files, before any simulation runs, and
/// removes the stale temporaries of dead runs in it (remove_stale_temporaries), each named on
/// `log` (null: silently).
inline void check_output_dir(const std::filesystem::path& dir, std::ostream* log = &std::cerr) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw std::runtime_error("output folder " + dir.string() +
                             " cannot be created: " + (ec ? ec.message() : "not a directory"));
  for (const fs::path& p : remove_stale_temporaries(dir))
    if (log)
      *log << "note: removed " << p.string()
           << ", a temporary left by a run on this host that has ended (killed)\n";
  // A fresh name opened exclusively ("x"): never truncates a file of the user's. One left by a
  // dead process that had this pid is stale (no live process shares the pid): removed, retried.
  const fs::path probe =
      dir / (".aug_write_test." + std::to_string(::getpid()) + "@" + temporary_host());
  std::FILE* f = std::fopen(probe.c_str(), "wbx");
  if (!f && errno == EEXIST && ::unlink(probe.c_str()) == 0) f = std::fopen(probe.c_str(), "wbx");
  if (!f) {
    const int err = errno;
    throw std::runtime_error("output folder " + dir.string() +
                             " is not writable: " + std::strerror(err));
  }
  std::fclose(f);
  fs::remove(probe, ec);
}

}  // namespace aug::apps
