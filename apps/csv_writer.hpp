#pragma once
// Writing traces and metrics: numbers in the shortest form that reads back to the same double,
// files written under a temporary name and renamed when complete (a failure never leaves a
// truncated file that looks finished).

#include <charconv>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "aug/sim/trace.hpp"

namespace aug::apps {

inline void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, r.ptr);
}

/// Writes a file atomically: `write(std::ofstream&)` fills a temporary file in the same folder,
/// which is renamed to `path` only when complete and flushed without error.
template <class Write>
void write_file_atomically(const std::filesystem::path& path, Write&& write) {
  const std::filesystem::path tmp = path.string() + ".partial";
  std::error_code ec;
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
    write(f);
    f.close();
    if (!f) {
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("failed writing " + tmp.string());
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot rename to " + path.string() + ": " + ec.message());
  }
}

inline void write_text_atomically(const std::filesystem::path& path, const std::string& content) {
  write_file_atomically(path, [&](std::ofstream& f) {
    f.write(content.data(), static_cast<std::streamsize>(content.size()));
  });
}

constexpr const char* kTraceHeader =
    "t,theta,omega2,v1,v3,r_p1,r_p1_dot,m_b,x,z,m_em,alpha,xi,V,theta_ref,m_em_ref,w1,u_b,delta1,"
    "delta2,s1,s2,z1,z2";

/// Streams the trace as CSV into `out` through a reused buffer of about 1 MB (a long trace is
/// never held as one string); every `thin`-th row, the last row always kept.
inline void write_trace_csv(std::ostream& out, const std::vector<sim::TraceRow>& rows,
                            int thin = 1) {
  std::string buf;
  buf.reserve(std::size_t(1) << 20);
  buf += kTraceHeader;
  buf += '\n';
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k % std::size_t(thin) != 0 && k + 1 != rows.size()) continue;
    const sim::TraceRow& r = rows[k];
    const double values[] = {r.t,      r.x[0],   r.x[1],      r.x[2],     r.x[3], r.x[4],
                             r.x[5],   r.x[6],   r.x[7],      r.x[8],     r.m_em, r.alpha,
                             r.xi,     r.V,      r.theta_ref, r.m_em_ref, r.w1,   r.u_b,
                             r.delta1, r.delta2, r.s1,        r.s2,       r.z1,   r.z2};
    bool first = true;
    for (double v : values) {
      if (!first) buf += ',';
      first = false;
      append_number(buf, v);
    }
    buf += '\n';
    if (buf.size() > (std::size_t(1) << 20) - 1024) {
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

}  // namespace aug::apps
