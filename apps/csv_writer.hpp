#pragma once
// Writing traces and metrics: numbers in the shortest form that reads back to the same double,
// files written under a temporary name and renamed when complete (a failure never leaves a
// truncated file that looks finished). Traces are streamed row by row: never held in memory.

#include <charconv>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "aug/sim/columns.hpp"

namespace aug::apps {

inline void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, r.ptr);
}

/// A file written under `path.partial` and renamed to `path` by commit(); destroyed without
/// commit() (an error, an exception) it removes the temporary and leaves `path` untouched.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path)
      : path_(std::move(path)), tmp_(path_.string() + ".partial") {
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw std::runtime_error("cannot write " + tmp_.string());
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (committed_) return;
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }

  std::ofstream& stream() noexcept { return out_; }

  void commit() {
    out_.close();
    std::error_code ec;
    if (!out_) {
      std::filesystem::remove(tmp_, ec);
      committed_ = true;
      throw std::runtime_error("failed writing " + tmp_.string());
    }
    std::filesystem::rename(tmp_, path_, ec);
    committed_ = true;
    if (ec) {
      const std::string why = ec.message();
      std::filesystem::remove(tmp_, ec);
      throw std::runtime_error("cannot rename to " + path_.string() + ": " + why);
    }
  }

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes a file atomically: `write(std::ofstream&)` fills the temporary, renamed when complete.
template <class Write>
void write_file_atomically(const std::filesystem::path& path, Write&& write) {
  AtomicFile f(path);
  write(f.stream());
  f.commit();
}

inline void write_text_atomically(const std::filesystem::path& path, const std::string& content) {
  write_file_atomically(path, [&](std::ofstream& f) {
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
    if (count_++ % thin_ == 0) {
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
  long count_ = 0;
  Row last_{};
  bool pending_ = false;
  std::string buf_;
};

}  // namespace aug::apps
