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

/// Writes `content` to `path` atomically (temporary file in the same folder, then rename).
inline void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path tmp = path.string() + ".partial";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
    f.write(content.data(), static_cast<std::streamsize>(content.size()));
    f.close();
    if (!f) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("failed writing " + tmp.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot rename to " + path.string() + ": " + ec.message());
  }
}

constexpr const char* kTraceHeader =
    "t,theta,omega2,v1,v3,r_p1,r_p1_dot,m_b,x,z,m_em,alpha,xi,V,theta_ref,m_em_ref,w1,u_b,delta1,"
    "delta2,s1,s2,z1,z2";

/// The trace as CSV text; every `thin`-th row (the last row is always kept).
inline std::string trace_csv(const std::vector<sim::TraceRow>& rows, int thin = 1) {
  std::string out;
  out.reserve(rows.size() / std::size_t(thin) * 24 * 20 + 256);
  out += kTraceHeader;
  out += '\n';
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k % std::size_t(thin) != 0 && k + 1 != rows.size()) continue;
    const sim::TraceRow& r = rows[k];
    const double values[] = {r.t,      r.x[0],   r.x[1],      r.x[2],     r.x[3], r.x[4],
                             r.x[5],   r.x[6],   r.x[7],      r.x[8],     r.m_em, r.alpha,
                             r.xi,     r.V,      r.theta_ref, r.m_em_ref, r.w1,   r.u_b,
                             r.delta1, r.delta2, r.s1,        r.s2,       r.z1,   r.z2};
    bool first = true;
    for (double v : values) {
      if (!first) out += ',';
      first = false;
      append_number(out, v);
    }
    out += '\n';
  }
  return out;
}

}  // namespace aug::apps
